// Ground scenes: pavement lying on z = 0 never hides (or fights with) the markings, and
// raised geometry hides exactly the markings behind it.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <numeric>

#include "camera/camera.h"
#include "scene/image_io.h"
#include "scene_fixtures.h"
#include "test_support.h"

using namespace tarmac;

namespace {

PngImage coverage(const std::string& name, const Scene& scene, const std::string& dir) {
    std::string out = dir + "/" + name + ".png";
    test::RunResult r = test::runTarmac({"render", test::sceneFile(name, scene), "--coverage", "--eye", "0,-30,12",
                                         "--target", "0,5,0", "--size", "256x160", "--out", out});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    return readPng(out);
}

double ink(const PngImage& img) {
    std::vector<double> c = coverageOf(img);
    return std::accumulate(c.begin(), c.end(), 0.0);
}

// A 20 m quad (glTF Y-up) textured over its whole area with the image at `imageUri`,
// sampled NEAREST and CLAMP.
std::string texturedQuadGltf(const std::string& imageUri) {
    std::vector<float> quad = {-10, 0, 10, 10, 0, 10, 10, 0, -10, -10, 0, -10}; // glTF Y-up
    std::vector<float> uv = {0, 0, 1, 0, 1, 1, 0, 1};
    std::vector<uint16_t> idx = {0, 1, 2, 0, 2, 3};
    std::vector<unsigned char> bytes(quad.size() * 4 + uv.size() * 4 + idx.size() * 2);
    std::memcpy(bytes.data(), quad.data(), quad.size() * 4);
    std::memcpy(bytes.data() + 48, uv.data(), uv.size() * 4);
    std::memcpy(bytes.data() + 80, idx.data(), idx.size() * 2);
    std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
      "textures": [{"source": 0, "sampler": 0}], "images": [{"uri": ")" + imageUri + R"("}],
      "samplers": [{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33071}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 4,
                     "min": [-10, 0, -10], "max": [10, 0, 10]},
                    {"bufferView": 1, "componentType": 5126, "type": "VEC2", "count": 4},
                    {"bufferView": 2, "componentType": 5123, "type": "SCALAR", "count": 6}],
      "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                      {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
      "buffers": [{"byteLength": 92, "uri": "data:application/octet-stream;base64,)" + test::base64(bytes) + R"("}]})";
    return json;
}

} // namespace

TEST(Ground, PavementNeverHidesMarkings) {
    std::string dir = test::outputDir("ground-flat");
    Scene bare = test::buildingScene();
    bare.ground.clear();
    Scene paved = test::buildingScene();
    paved.ground.pop_back(); // grass and pad, no building
    // Bit-identical: the pavement's depth plays no part in the markings' visibility.
    EXPECT_EQ(coverage("bare", bare, dir).samples, coverage("paved", paved, dir).samples);
}

TEST(Ground, BuildingHidesTheMarkingBehindIt) {
    std::string dir = test::outputDir("ground-building");
    Scene paved = test::buildingScene();
    paved.ground.pop_back();
    PngImage open = coverage("open", paved, dir), hidden = coverage("hidden", test::buildingScene(), dir);
    double lost = ink(open) - ink(hidden);
    // The block (x -5..5) stands across the 36 m yellow line; from this camera it hides
    // roughly 10 m of it, a quarter of the line and less than half of all ink.
    EXPECT_GT(lost, 0.12 * ink(open));
    EXPECT_LT(lost, 0.45 * ink(open));
    // Only pixels in the block's screen columns (its corners projected, plus a few pixels
    // for edge filtering) change, and only towards less ink.
    CameraBasis b = cameraBasis({{0, -30, 12}, {0, 5, 0}, 45});
    double left = 1e9, right = -1e9;
    for (double x : {-5.0, 5.0})
        for (double y : {2.0, 12.0})
            for (double z : {0.0, 6.0}) {
                glm::dvec3 d = glm::dvec3(x, y, z) - glm::dvec3(0, -30, 12);
                double px = 0.5 * open.width + glm::dot(d, b.right) / (glm::dot(d, b.forward) * b.tanHalfFov) * 0.5 * open.height;
                left = std::min(left, px), right = std::max(right, px);
            }
    int changedOutside = 0, gained = 0;
    for (int y = 0; y < open.height; ++y)
        for (int x = 0; x < open.width; ++x) {
            size_t i = size_t(y) * open.width + x;
            int d = int(open.samples[i]) - int(hidden.samples[i]);
            if (d < -1) ++gained;
            if (d > 1 && (x < left - 4 || x > right + 4)) ++changedOutside;
        }
    EXPECT_EQ(gained, 0);
    EXPECT_EQ(changedOutside, 0);
}

TEST(Ground, BaseColorTextureWithItsSampler) {
    // A 2 x 1 texture (red | blue), NEAREST and CLAMP, on a 20 m quad seen from above: the
    // west half of the quad must come out red and the east half blue.
    std::string dir = test::outputDir("ground-texture");
    PngImage tex{2, 1, 4, 8, {255, 0, 0, 255, 0, 0, 255, 255}};
    writePng(dir + "/tex.png", tex);
    std::string json = texturedQuadGltf("tex.png");
    std::ofstream(dir + "/textured.gltf") << json;
    test::RunResult r = test::runTarmac({"render", dir + "/textured.gltf", "--eye", "0,0,30", "--target", "0,0,0",
                                         "--size", "64x64", "--out", dir + "/out.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    PngImage img = readPng(dir + "/out.png");
    auto px = [&](int x, int y, int c) { return int(img.samples[(size_t(y) * 64 + x) * 4 + c]); };
    EXPECT_GT(px(22, 32, 0), 200); // west: red
    EXPECT_LT(px(22, 32, 2), 30);
    EXPECT_GT(px(42, 32, 2), 200); // east: blue
    EXPECT_LT(px(42, 32, 0), 30);
}

TEST(Ground, TextureLargerThanTheDeviceAllowsIsDownscaled) {
    // 20000 x 1 (red | blue) is beyond lavapipe's maxImageDimension2D (16384): it is
    // downscaled to fit, keeping its aspect, with one warning line, and renders validated.
    std::string dir = test::outputDir("ground-texture-wide");
    PngImage tex{20000, 1, 4, 8, {}};
    for (int x = 0; x < tex.width; ++x)
        tex.samples.insert(tex.samples.end(), {uint16_t(x < 10000 ? 255 : 0), 0, uint16_t(x < 10000 ? 0 : 255), 255});
    writePng(dir + "/wide.png", tex);
    std::ifstream in(dir + "/wide.png", std::ios::binary);
    std::vector<unsigned char> png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir + "/wide.gltf") << texturedQuadGltf("data:image/png;base64," + test::base64(png));
    test::RunResult r = test::runTarmac({"render", dir + "/wide.gltf", "--eye", "0,0,30", "--target", "0,0,0",
                                         "--size", "64x64", "--out", dir + "/out.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    size_t warnings = 0;
    for (const std::string& l : test::lines(r.err))
        if (l.rfind("warning:", 0) == 0) {
            ++warnings;
            EXPECT_NE(l.find("20000 x 1"), std::string::npos) << l;
            EXPECT_NE(l.find("16384 x 1"), std::string::npos) << l;
        }
    EXPECT_EQ(warnings, 1u) << r.err;
    PngImage img = readPng(dir + "/out.png");
    auto px = [&](int x, int y, int c) { return int(img.samples[(size_t(y) * 64 + x) * 4 + c]); };
    EXPECT_GT(px(22, 32, 0), 200); // west: red
    EXPECT_GT(px(42, 32, 2), 200); // east: blue
}
