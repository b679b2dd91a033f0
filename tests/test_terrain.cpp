// Markings and regions draped on terrain (issue 20): the reference traces each sample ray
// to the terrain's triangles (and to what stands on them), the pass finds its ground in
// the depth the ground pass drew, and the two are measured as the fills are.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>

#include "accuracy/layer_runs.h"
#include "accuracy/metrics.h"
#include "accuracy/reference_runs.h"
#include "accuracy/render.h"
#include "airport/builtin_scene.h"
#include "airport/terrain.h"
#include "camera/camera.h"
#include "camera/camera_path.h"
#include "marking/curve.h"
#include "reference/surface.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_writer.h"
#include "scene/image_io.h"
#include "scene_fixtures.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::accuracy;

namespace {

const int kWidth = 160, kHeight = 90;
using Height = std::function<double(glm::dvec2)>;

// The default airport on the terrain `h` (grass-coloured), covering its markings.
Scene airportOn(const Height& h) {
    Scene s = builtinScene();
    s.materials.push_back({{0.05f, 0.09f, 0.04f, 1}, -1});
    s.ground.push_back(gridTerrain({-2600, -1000}, {2600, 1000}, 20, h, int(s.materials.size() - 1)));
    return s;
}

// The approach cameras at `distances` before the threshold, raised with the ground
// there, and the view from straight above.
std::vector<Shot> shotsOver(const Scene& s, const Height& h, std::vector<double> distances) {
    std::vector<Shot> shots;
    const double dz = h(s.runways.at(0).threshold1);
    for (double d : distances) {
        Camera c = approachCameraAt(s, d, d > 2000 ? 6 : 30);
        c.eye.z += dz, c.target.z += dz;
        shots.push_back({"approach " + std::to_string(int(d)) + " m", c});
    }
    Camera top = topCamera(s);
    top.eye.z += h(glm::dvec2(top.target)), top.target.z += h(glm::dvec2(top.target));
    shots.push_back({"top", top});
    return shots;
}

// The pixels on a depth edge: their rays meet what lies at very different distances (the
// crest of a hill against the ground beyond it, an aircraft against the runway), or not
// all of them meet ground. The pass takes each pixel's ground from the depth at its
// centre, one surface per pixel: there it is right only for the part its centre sees.
std::vector<bool> depthEdges(const Scene& s, const Camera& cam, int width, int height) {
    RaySurface surface(s);
    CameraBasis b = cameraBasis(cam);
    std::vector<bool> edge(size_t(width) * height, false);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            int grounds = 0, misses = 0;
            double tlo = 1e300, thi = 0;
            for (glm::dvec2 c : {glm::dvec2(x, y), glm::dvec2(x + 1, y), glm::dvec2(x, y + 1), glm::dvec2(x + 1, y + 1),
                                 glm::dvec2(x + 0.5, y + 0.5)}) {
                double t;
                bool ground;
                if (!surface.hit(cam.eye, pixelRay(b, width, height, c.x, c.y), t, ground)) {
                    ++misses;
                    continue;
                }
                grounds += ground ? 1 : 0;
                tlo = std::min(tlo, t), thi = std::max(thi, t);
            }
            edge[size_t(y) * width + x] = (grounds > 0 && grounds < 5) || thi > 1.5 * tlo;
        }
    return edge;
}

// Issue 20's targets on every shot: mean colour error <= 0.02, p99 <= 0.2, area within
// 3%; the p99 away from depth edges (reported with the edges' own).
void expectTargets(const Scene& scene, const LayerRun& run, const std::vector<Shot>& shots) {
    ASSERT_TRUE(run.error.empty()) << run.error;
    ASSERT_EQ(run.figures.size(), shots.size());
    for (size_t i = 0; i < shots.size(); ++i) {
        SCOPED_TRACE(shots[i].name);
        const LayerFigures& f = run.figures[i];
        std::vector<bool> edge = depthEdges(scene, shots[i].camera, kWidth, kHeight);
        std::vector<glm::dvec4> g, r, ge, re;
        for (size_t k = 0; k < edge.size(); ++k) (edge[k] ? ge : g).push_back(run.gpu[i][k]), (edge[k] ? re : r).push_back(run.ref[i].premultiplied[k]);
        LayerFigures away = layerFigures(g, r), onEdges = layerFigures(ge, re);
        std::printf("  %s: away from depth edges p99 %.4f (%zu px); on them (%zu px) mean %.4f p99 %.4f max %.3f\n",
                    shots[i].name.c_str(), away.all.p99Error, away.all.pixels, onEdges.all.pixels, onEdges.all.meanError,
                    onEdges.all.p99Error, onEdges.all.maxError);
        EXPECT_GT(f.edgePixels, 10u) << "nothing to measure";
        EXPECT_LE(f.all.meanError, 0.02);
        EXPECT_LE(away.all.p99Error, 0.2);
        EXPECT_NEAR(f.area, 1.0, 0.03);
    }
}

} // namespace

TEST(Terrain, RaysMeetTheTrianglesExactly) {
    Scene s;
    const Height tilt = [](glm::dvec2 p) { return 0.1 * p.x - 0.05 * p.y + 3; };
    s.ground.push_back(gridTerrain({-100, -100}, {100, 100}, 10, tilt, -1));
    RaySurface surface(s);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const glm::dvec3 eye(5, -20, 60);
    int hits = 0;
    for (int k = 0; k < 2000; ++k) {
        glm::dvec3 v(u(rng), u(rng), -0.2 - 0.8 * std::abs(u(rng)));
        double t;
        bool ground;
        // The plane z = 0.1 x - 0.05 y + 3, exactly: n . (eye + t v) = 3.
        const glm::dvec3 n(-0.1, 0.05, 1);
        double expected = (3 - glm::dot(n, eye)) / glm::dot(n, v);
        glm::dvec3 p = eye + expected * v;
        bool inside = std::abs(p.x) <= 100 && std::abs(p.y) <= 100;
        ASSERT_EQ(surface.hit(eye, v, t, ground), inside) << k;
        if (!inside) continue;
        ++hits;
        EXPECT_TRUE(ground);
        EXPECT_NEAR(t, expected, 1e-9 * expected);
    }
    EXPECT_GT(hits, 500);
    // Grazing rays from near the surface walk many cells, most of them passed over.
    for (int k = 0; k < 200; ++k) {
        glm::dvec3 low(-95, -95 + 0.9 * k, tilt({-95, -95 + 0.9 * k}) + 0.5), v(1, 0.3 * u(rng), -0.02);
        const glm::dvec3 n(-0.1, 0.05, 1);
        double expected = (3 - glm::dot(n, low)) / glm::dot(n, v), t;
        glm::dvec3 p = low + expected * v;
        bool ground, inside = expected > 0 && std::abs(p.x) <= 100 && std::abs(p.y) <= 100;
        ASSERT_EQ(surface.hit(low, v, t, ground), inside) << k;
        if (inside) {
            EXPECT_NEAR(t, expected, 1e-9 * expected);
        }
    }
    // A box standing on it hides the ground behind it.
    s.ground.push_back(test::boxMesh({0, 0, 0}, {10, 10, 30}, -1));
    RaySurface withBox(s);
    double t;
    bool ground;
    ASSERT_TRUE(withBox.hit(eye, glm::dvec3(5, 25, 5) - eye, t, ground));
    EXPECT_FALSE(ground);
}

// The heights under a point the cameras are placed by: the terrain triangles' own (the
// hill's mesh within its facets' 2 cm bound of the hill), nothing off the terrain, and
// never what stands on it.
TEST(Terrain, HeightsAreTheTerrainTriangles) {
    Scene s = hillTerrain();
    s.ground.push_back(test::boxMesh({-10, -10, 0}, {10, 10, 80}, 0));
    const TerrainHeights heights(s);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(-11990, 5990), y(-3990, 3990);
    double worst = 0;
    for (int k = 0; k < 5000; ++k) {
        glm::dvec2 p(x(rng), y(rng));
        std::optional<double> h = heights.at(p);
        ASSERT_TRUE(h.has_value()) << p.x << ", " << p.y;
        worst = std::max(worst, std::abs(*h - hillHeight(p)));
    }
    EXPECT_LT(worst, 0.04);
    EXPECT_NEAR(*heights.at({0, 0}), 40, 1e-9) << "a vertex, not the box's top";
    EXPECT_FALSE(heights.at({6100, 0}).has_value());
    EXPECT_TRUE(TerrainHeights(builtinScene()).empty());
}

TEST(Terrain, GltfKeepsTheTerrainFlag) {
    Scene s = airportOn([](glm::dvec2) { return 0.0; });
    std::string path = test::outputDir("terrain-gltf") + "/scene.glb";
    writeGltf(path, s);
    Scene back = loadGltf(path);
    ASSERT_EQ(back.ground.size(), 1u);
    EXPECT_TRUE(back.ground[0].terrain);
    EXPECT_TRUE(hasTerrain(back));
}

// On a level terrain mesh the draped pass paints what the plane's pass does: the same
// footprints, from the depth instead of the ray's algebra. At 10 km too, through a 6 degree
// lens (3 m pixels): what the reversed-Z float depth loses there is what this measures.
TEST(Terrain, LevelTerrainDrapesAsThePlane) {
    Scene plane = builtinScene();
    Scene level = airportOn([](glm::dvec2) { return 0.0; });
    std::vector<Shot> shots = shotsOver(plane, [](glm::dvec2) { return 0.0; }, {10000, 3000, 1000, 300, 30});
    const int w = 320, h = 180;
    std::string dir = test::outputDir("terrain-level");
    writeGltf(dir + "/plane.glb", plane);
    writeGltf(dir + "/level.glb", level);
    LayerRenderResult a = renderPremultiplied(shots, w, h, dir + "/plane", dir + "/plane.glb");
    LayerRenderResult b = renderPremultiplied(shots, w, h, dir + "/level", dir + "/level.glb");
    ASSERT_TRUE(a.ok) << a.error;
    ASSERT_TRUE(b.ok) << b.error;
    for (size_t i = 0; i < shots.size(); ++i) {
        SCOPED_TRACE(shots[i].name);
        double worst = 0, alpha = 0;
        for (size_t k = 0; k < a.images[i].size(); ++k) {
            alpha += a.images[i][k].w;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(a.images[i][k][c] - b.images[i][k][c]));
        }
        std::printf("%s: largest difference %.5f over %.0f pixels of alpha\n", shots[i].name.c_str(), worst, alpha);
        EXPECT_GT(alpha, 200) << "the pavement must show";
        EXPECT_LE(worst, 2.0 / 255);
    }
}

TEST(Terrain, SlopesMatchTheReference) {
    for (double slope : {0.10, 0.02}) {
        SCOPED_TRACE("slope " + std::to_string(slope));
        const Height h = [slope](glm::dvec2 p) { return slope * p.x; };
        Scene s = airportOn(h);
        std::vector<Shot> shots = shotsOver(s, h, {8000, 3000, 1000, 300, 30});
        expectTargets(s, measureLayers(s, shots, "terrain-slope-" + std::to_string(int(slope * 100)), kWidth, kHeight), shots);
    }
}


// A runway over a hill's crest, along a valley's floor, and ending at a cliff's rim: the
// surface bends under the footprints, and hides what lies beyond it.
TEST(Terrain, CrestValleyAndCliffMatchTheReference) {
    const std::pair<const char*, Height> grounds[] = {
        {"crest", [](glm::dvec2 p) { return 40 * std::exp(-p.x * p.x / (2 * 600.0 * 600.0)); }},
        {"valley", [](glm::dvec2 p) { return -30 * std::exp(-p.x * p.x / (2 * 600.0 * 600.0)); }},
        {"cliff", [](glm::dvec2 p) { return -30 * std::clamp((p.x - 1600) / 20, 0.0, 1.0); }}};
    for (const auto& [name, h] : grounds) {
        SCOPED_TRACE(name);
        Scene s = airportOn(h);
        std::vector<Shot> shots = shotsOver(s, h, {1000, 300, 30});
        expectTargets(s, measureLayers(s, shots, std::string("terrain-") + name, kWidth, kHeight), shots);
    }
}

// The built-in hill as the product draws it (its 40 m mesh) against the hill itself, the
// function it was made from: the reference traces the Gaussian, so the figures hold the
// mesh's own error too (its facets stand up to a few centimetres off the hill, which the
// markings follow). The reference on the mesh beside it tells the two apart.
TEST(Terrain, TheHillMatchesItsFunction) {
    Scene s = builtinScene();
    for (GroundMesh& g : hillTerrain().ground) {
        g.material = int(s.materials.size());
        s.ground.push_back(g);
    }
    s.materials.push_back(hillTerrain().materials.at(0));
    // The Gaussian's steepest slope (at one sigma) and a bound on the 40 m grid's
    // interpolation error: its largest second derivative (40 / 900^2) times a facet's
    // circumradius squared (20 sqrt 2 m, squared: 800) over 2, doubled for margin. Were it
    // wrong, the trace would throw.
    HeightField hill{hillHeight, 40.0 / 900.0 * std::exp(-0.5), 40.0 / (900.0 * 900.0) * 800.0};
    std::vector<Shot> shots = shotsOver(s, hillHeight, {8000, 3000, 1000, 300, 30});
    ReferenceOptions opt;
    opt.ground = &hill;
    LayerRun run = measureLayers(s, shots, "terrain-hill", kWidth, kHeight, opt);
    expectTargets(s, run, shots);
    ASSERT_EQ(run.ref.size(), shots.size());
    // The mesh's own reference on three of the shots (far, mid, close: the suite's time).
    const std::vector<size_t> some = {0, 2, 4};
    std::vector<Shot> subset;
    for (size_t i : some) subset.push_back(shots[i]);
    std::vector<ReferenceLayers> mesh = referenceLayerImages(subset, s, buildSegments(s), kWidth, kHeight, {});
    for (size_t m = 0; m < some.size(); ++m) {
        const size_t i = some[m];
        LayerFigures facets = layerFigures(mesh[m].premultiplied, run.ref[i].premultiplied);
        LayerFigures onMesh = layerFigures(run.gpu[i], mesh[m].premultiplied);
        std::printf("  %s: the mesh against the hill (references): mean %.4f p99 %.4f area %.4f | the render against "
                    "the mesh's: mean %.4f p99 %.4f\n",
                    shots[i].name.c_str(), facets.all.meanError, facets.all.p99Error, facets.area, onMesh.all.meanError,
                    onMesh.all.p99Error);
        // The facets' own error, measured so, is a tenth of the targets or less.
        EXPECT_LE(facets.all.meanError, 0.002) << shots[i].name;
        EXPECT_LE(facets.all.p99Error, 0.02) << shots[i].name;
        EXPECT_NEAR(facets.area, 1.0, 0.003) << shots[i].name;
    }
}

// An aircraft-shaped block (fuselage and wings) 3 m over the runway: no marking or region
// paints on it (the ground's stencil bit, per sample), and around it, edges included, the
// markings keep their error.
TEST(Terrain, NothingDrapesOnAnAircraft) {
    const Height h = [](glm::dvec2 p) { return 0.02 * p.x; };
    Scene s = airportOn(h);
    s.materials.push_back({{0.8f, 0.8f, 0.82f, 1}, -1});
    const int white = int(s.materials.size() - 1);
    const double base = h({-1400, 0}) + 3;
    s.ground.push_back(test::boxMesh({-1420, -2, base}, {-1380, 2, base + 4}, white));      // fuselage
    s.ground.push_back(test::boxMesh({-1405, -18, base + 1}, {-1397, 18, base + 1.6}, white)); // wings
    Camera low{{-1470, -25, h({-1470, 0}) + 6}, {-1390, 0, base}, 50};
    Camera behind = approachCameraAt(s, 300, 30);
    behind.eye.z += h(s.runways[0].threshold1), behind.target.z += h(s.runways[0].threshold1);
    std::vector<Shot> shots = {{"low 6 m", low}, {"approach 300 m", behind}};
    LayerRun run = measureLayers(s, shots, "terrain-aircraft", kWidth, kHeight);
    expectTargets(s, run, shots);
    // Its edges too: the frame is multisampled (the scene has raised geometry), the ground
    // drawn and its depth resolved before the aircraft, whose samples then keep the
    // markings off themselves. Single-sampled the p99 was 0.293 at 300 m (0.063 now).
    for (size_t i = 0; i < run.figures.size(); ++i) EXPECT_LE(run.figures[i].all.p99Error, 0.2) << shots[i].name;
    ASSERT_EQ(run.gpu.size(), shots.size());
    // Pixels whose rays all meet the aircraft: nothing at all.
    RaySurface surface(s);
    size_t onAircraft = 0;
    for (size_t i = 0; i < shots.size(); ++i) {
        CameraBasis b = cameraBasis(shots[i].camera);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                bool all = true;
                for (glm::dvec2 c : {glm::dvec2(x, y), glm::dvec2(x + 1, y), glm::dvec2(x, y + 1), glm::dvec2(x + 1, y + 1),
                                     glm::dvec2(x + 0.5, y + 0.5)}) {
                    double t;
                    bool ground;
                    all = all && surface.hit(shots[i].camera.eye, pixelRay(b, kWidth, kHeight, c.x, c.y), t, ground) && !ground;
                }
                if (!all) continue;
                ++onAircraft;
                EXPECT_EQ(run.gpu[i][size_t(y) * kWidth + x].w, 0.0) << shots[i].name << " pixel " << x << ", " << y;
            }
    }
    std::printf("pixels wholly on the aircraft: %zu\n", onAircraft);
    EXPECT_GT(onAircraft, 100u);
}

// Over the plane z = 0 what lies under the ground never shows: a box sunk 1 m looks as
// the same box standing on the ground does. Before, its underground faces were drawn
// over the ground in front of it (in colour: the markings' depth test passed there).
TEST(Terrain, ASunkBoxHidesNothingInFrontOfIt) {
    auto scene = [](double bottom) {
        Scene s;
        s.source = "sunk box";
        s.materials = {{.color = {0.6f, 0.2f, 0.1f, 1}}};
        s.ground.push_back(test::boxMesh({-3, 2, bottom}, {3, 8, 6}, 0));
        s.markings.push_back({.name = "dashes", .points = {{-30, 0}, {30, 0}}, .width = 0.5, .cap = Cap::Butt,
                              .dashOn = 3, .dashOff = 3});
        return s;
    };
    std::string dir = test::outputDir("terrain-sunk-box");
    writeGltf(dir + "/standing.glb", scene(0));
    writeGltf(dir + "/sunk.glb", scene(-1));
    for (const char* eye : {"0,-12,1.5", "-15,-10,4"}) {
        SCOPED_TRACE(eye);
        PngImage images[2];
        for (int k = 0; k < 2; ++k) {
            std::string out = dir + (k ? "/sunk.png" : "/standing.png");
            test::RunResult r = test::runTarmac({"render", dir + (k ? "/sunk.glb" : "/standing.glb"), "--eye", eye, "--target",
                                                 "0,4,0", "--fov", "60", "--size", "320x180", "--out", out});
            ASSERT_EQ(r.exitCode, 0) << r.err;
            ASSERT_NE(r.err.find("validation errors: 0"), std::string::npos) << r.err;
            images[k] = readPng(out);
        }
        ASSERT_EQ(images[0].samples.size(), images[1].samples.size());
        size_t differ = 0, box = 0;
        for (size_t i = 0; i + 3 < images[0].samples.size(); i += 4) {
            differ += images[0].samples[i] != images[1].samples[i] || images[0].samples[i + 1] != images[1].samples[i + 1] ||
                              images[0].samples[i + 2] != images[1].samples[i + 2]
                          ? 1
                          : 0;
            box += images[0].samples[i] > 2 * images[0].samples[i + 2] ? 1 : 0; // the box's red
        }
        std::printf("eye %s: %zu pixels of the box, %zu differ when it is sunk\n", eye, box, differ);
        EXPECT_GT(box, 500u);
        EXPECT_EQ(differ, 0u);
    }
}

// On the 2% slope, 300 m out, 3 m moves: the markings and regions change from frame to
// frame no more than the reference's do.
TEST(Terrain, SlopeDoesNotFlicker) {
    const Height h = [](glm::dvec2 p) { return 0.02 * p.x; };
    Scene s = airportOn(h);
    std::vector<Shot> move = flickerShots(s, 300, 3, 3.0, 30);
    for (Shot& m : move) m.camera.eye.z += h(s.runways[0].threshold1), m.camera.target.z += h(s.runways[0].threshold1);
    std::string dir = test::outputDir("terrain-flicker");
    writeGltf(dir + "/scene.glb", s);
    LayerFlicker run = measureLayerFlicker(s, move, dir, dir + "/scene.glb", kWidth, kHeight);
    ASSERT_TRUE(run.error.empty()) << run.error;
    const Flicker& f = run.figures;
    std::printf("flicker 300 m on the slope: mean |change| ratio %.3f, RMS ratio %.3f (reference RMS %.4g, its noise %.4g)\n",
                f.ratio(), f.rmsRatio(), f.referenceRms, f.referenceNoise);
    EXPECT_GT(f.referenceRms, 2 * f.referenceNoise) << "the reference does not resolve the change: nothing is measured";
    EXPECT_LE(f.ratio(), 1.2);
    EXPECT_LE(f.rmsRatio(), 1.2);
}

// An apt.dat airport placed on a terrain file (--terrain): info counts its draws, render
// drapes the airport on it, and a file that is not triangles alone is refused.
TEST(Terrain, AptDatAirportOnATerrainFile) {
    std::string dir = test::outputDir("terrain-apt");
    Scene t;
    t.materials.push_back({{0.05f, 0.09f, 0.04f, 1}, -1});
    t.ground.push_back(gridTerrain({-4000, -4000}, {4000, 4000}, 100, [](glm::dvec2 p) { return 0.01 * p.x - 5; }, 0));
    t.ground.back().terrain = false; // any triangles: --terrain makes them the ground
    writeGltf(dir + "/terrain.glb", t);
    const std::string apt = test::sourcePath("tests/data/apt/xplane_airports_test_apt.dat");
    test::RunResult info = test::runTarmac({"info", apt, "--airport", "KBJC", "--terrain", dir + "/terrain.glb"});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("1 terrain draws"), std::string::npos) << info.out;
    test::RunResult r = test::runTarmac({"render", apt, "--airport", "KBJC", "--terrain", dir + "/terrain.glb", "--eye",
                                         "-600,-900,120", "--target", "0,0,-5", "--fov", "60", "--size", "320x180",
                                         "--premultiplied", "--out", dir + "/kbjc.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("validation errors: 0"), std::string::npos) << r.err;
    PngImage png = readPng(dir + "/kbjc.png");
    double alpha = 0;
    for (size_t k = 3; k < png.samples.size(); k += 4) alpha += png.samples[k] / 65535.0;
    EXPECT_GT(alpha, 1000) << "the airport's pavement must show on the terrain";
    writeGltf(dir + "/airport.glb", builtinScene());
    test::RunResult refused = test::runTarmac({"info", "--terrain", dir + "/airport.glb"});
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("--terrain takes triangles only"), std::string::npos) << refused.err;
    EXPECT_EQ(test::lines(refused.err).size(), 1u) << refused.err;
}

// The cameras the command line places (the default touchdown view, --approach) keep their
// heights above the terrain under them: over the built-in hill the touchdown view sees
// sky at the top and runway at the bottom, not the terrain's underside.
TEST(Terrain, PlacedCamerasRiseWithTheGround) {
    std::string dir = test::outputDir("terrain-cameras");
    for (std::vector<std::string> camera : {std::vector<std::string>{}, {"--approach", "30"}}) {
        std::vector<std::string> args = {"render", "--terrain", "hill", "--size", "160x90", "--out", dir + "/shot.png"};
        args.insert(args.end(), camera.begin(), camera.end());
        test::RunResult r = test::runTarmac(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        PngImage png = readPng(dir + "/shot.png");
        auto at = [&](int x, int y) {
            size_t i = 4 * (size_t(y) * size_t(png.width) + size_t(x));
            return glm::ivec3(png.samples[i], png.samples[i + 1], png.samples[i + 2]);
        };
        glm::ivec3 top = at(80, 2), bottom = at(80, 87);
        EXPECT_GT(top.z, top.x + 40) << "sky at the top";
        EXPECT_LT(std::abs(bottom.x - bottom.z), 20) << "grey or white runway at the bottom";
        EXPECT_GT(bottom.x, 40);
    }
}
