// Issue 8's hard cameras, image sizes and crowded cells, each its own test: no NaN or Inf
// pixel (renderHardCase) and the reference's answer where the view has one.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "airport/synthetic_scene.h"
#include "hard_case_support.h"
#include "scene/gltf_writer.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::test;

namespace {

const int kW = 128, kH = 96;

// Lines across the view at several angles and widths, within `extent` metres of (0, y0).
std::string crossings(double y0 = 0, double extent = 8) {
    std::vector<glm::dvec2> pts;
    for (int i = 0; i < 5; ++i) {
        double y = y0 - extent / 2 + extent * i / 4;
        pts.insert(pts.end(), {{-extent, y - 0.3 * i}, {extent, y + 0.3 * i}});
    }
    pts.insert(pts.end(), {{-1, y0 - extent}, {1.5, y0 + extent}});
    return lineGltf(gltfGround(pts), 1, R"({"width": 0.4})");
}

int maxSample(const PngImage& img) { return *std::max_element(img.samples.begin(), img.samples.end()); }

} // namespace

// Before the footprint slicing of 4e4bd5f this failed (mean 0.048, p99 0.20, ink 0.96,
// the same with --filter-margin 16): 2 to 6 degrees above the ground the footprints are
// up to 2 m long and skewed on 0.4 m strokes, the grazing case of issue 8. Now mean 0.013,
// p99 0.10.
TEST(HardCamera, EyeAt30cm) {
    // Grazing: the eye 0.3 m up, markings 3 to 9 m ahead (footprints up to ~2 m long).
    Rendered r = renderHardCase("eye-0.3m", crossings(0, 3), {{0, -6, 0.3}, {0, 10, 0}, 45}, kW, kH);
    // The bounds of the low (5 degree) accuracy view: the straight-edge model's worst case.
    expectMatchesReference(r, "eye-0.3m", 547, 0.016, 0.18);
}

// 120 m footprints. Before the far-field pyramid (05761f5) the ink was 0.13 (footprints
// shrunk to the 2 m margin); after it 1.069 (mean 0.001, p99 0.006), until a segment's two
// end cuts were added instead of multiplied: every bar shorter than a footprint counted a
// quarter of it at least. Measured on 2026-12-20: 85 pixels, mean 0.0002, p99 0.0014, ink
// 0.9937; bounded at about twice that.
TEST(HardCamera, EyeAt20km) {
    // Straight down on the default airport from 20 km: every marking far below a pixel.
    std::ifstream in(sourcePath("assets/default_airport.gltf"));
    std::stringstream airport;
    airport << in.rdbuf();
    Rendered r = renderHardCase("eye-20km", airport.str(), {{0, 0, 20000}, {0, 0, 0}, 30}, 160, 90);
    expectMatchesReference(r, "eye-20km", 76, 0.0005, 0.003, 0.013);
}

TEST(HardCamera, EyeBelowTheGround) {
    Rendered r = renderHardCase("below-ground", crossings(), {{0, -6, -2}, {0, 0, 0}, 45}, kW, kH);
    expectMatchesReference(r, "below-ground", 0);
    EXPECT_EQ(maxSample(r.coverage), 0) << "markings seen from below the ground";
}

TEST(HardCamera, LookingStraightDown) {
    expectMatchesReference(renderHardCase("straight-down", crossings(), {{0, 0, 20}, {0, 0, 0}, 45}, kW, kH),
                           "straight-down", 1676);
}

TEST(HardCamera, LookingStraightUp) {
    Rendered r = renderHardCase("straight-up", crossings(), {{0, 0, 5}, {0, 0, 50}, 45}, kW, kH);
    expectMatchesReference(r, "straight-up", 0);
    EXPECT_EQ(maxSample(r.coverage), 0) << "markings in the sky";
}

TEST(HardCamera, LookingExactlyAlongTheHorizon) {
    // The view axis is level: the horizon is the image's middle row boundary, where the
    // ground distance goes to infinity.
    Rendered r = renderHardCase("horizon", crossings(4, 5), {{0, -8, 1.5}, {0, 1000, 1.5}, 45}, kW, kH);
    expectMatchesReference(r, "horizon", 784, 0.016, 0.18);
}

TEST(HardCamera, FieldOfView1Degree) {
    expectMatchesReference(renderHardCase("fov-1", crossings(0, 3), {{0, -300, 300}, {0, 0, 0}, 1}, kW, kH), "fov-1", 2029);
}

TEST(HardCamera, FieldOfView170Degrees) {
    // Straight down, so the ground maps linearly to the image: 0.48 m pixels at 2 m.
    expectMatchesReference(renderHardCase("fov-170", crossings(0, 20), {{0, 0, 2}, {0, 0, 0}, 170}, kW, kH), "fov-170", 872);
}

TEST(HardCamera, ImageOnePixel) {
    // One pixel over 1.7 m of ground: its coverage is the line's share of it, about 0.24.
    std::string g = lineGltf(gltfGround({{-3, 0.2}, {3, -0.1}}), 3, R"({"width": 0.4})");
    Rendered r = renderHardCase("one-pixel", g, {{0, 0, 2}, {0, 0, 0}, 45}, 1, 1);
    ASSERT_EQ(r.reference.size(), 1u);
    EXPECT_GT(r.reference[0], 0.2);
    EXPECT_NEAR(r.coverage.samples[0] / 65535.0, r.reference[0], 0.02);
}

TEST(HardCamera, Image16384PixelsWide) {
    // 16384 x 1 looking straight down: a strip of ground 14 m long and 0.9 mm wide,
    // crossed by lines.
    std::vector<glm::dvec2> pts = {{-5, -1}, {-5, 1}, {0.2, -1}, {0.6, 1}, {4, -1}, {4, 1}};
    std::string g = lineGltf(gltfGround(pts), 1, R"({"width": 0.4})");
    Rendered r = renderHardCase("16384-wide", g, {{0, 0, 10}, {0, 0, 0}, 0.01}, 16384, 1);
    expectMatchesReference(r, "16384-wide", 625);
}

namespace {

// 3000 separate 0.3 m lines in a 2 m square: the grid's finest cells still hold hundreds
// of segments.
const Rendered& crowdedCell() {
    static const Rendered r = [] {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> at(-1, 1), angle(0, 2 * M_PI);
        std::vector<glm::dvec2> pts;
        for (int i = 0; i < 3000; ++i) {
            glm::dvec2 c{at(rng), at(rng)}, d{std::cos(angle(rng)), std::sin(angle(rng))};
            pts.insert(pts.end(), {c - 0.15 * d, c + 0.15 * d});
        }
        std::string g = lineGltf(gltfGround(pts), 1, R"({"width": 0.01})");
        return renderHardCase("crowded-cell", g, {{0.05, -0.5, 3}, {0, 0, 0}, 45}, 96, 96, "timeout 300");
    }();
    return r;
}

} // namespace

// The documented fallback: a cell listing more than 128 strokes is drawn as the coverage
// of its strokes' ink (1 - exp(-ink / area) over the extent they lie in), not stroke by
// stroke, so the pixels do not match the reference one by one where the 0.01 m strokes
// are resolved, but the ink does. Before the fallback every stroke was evaluated: mean
// 0.039, ink 1.000, unbounded work. Bounded time is the `timeout 300` the render runs
// under (a hang or a lost device fails it); timing itself belongs in the bench. Bounds
// about 1.2x today's figures (mean 0.206, p99 0.843, ink 1.079), for this is the
// fallback's error, not the method's: twice would bound nothing.
TEST(HardCamera, ThousandsOfSegmentsInOneCellKeepTheirInk) {
    CoverageFigures f = compareWithReference(crowdedCell(), "crowded-cell");
    EXPECT_GE(f.referencePixels, 6300u);
    EXPECT_LE(f.mean, 0.25);
    EXPECT_LE(f.p99, 0.9);
    EXPECT_NEAR(f.ink, 1.0, 0.10);
}

// Dense cells split into children on the GPU too (marking/cell_split.h): the shader's
// child lookup must find the lists the CPU built, so a dense scene renders as it does
// with whole cells (a wrong child would drop strokes). The children only leave out
// strokes that cannot reach the pixel, so the images agree to the last bit or nearly.
TEST(HardCamera, SplitCellsRenderAsWholeCells) {
    std::string path = outputDir("split-cells-scene") + "/scene.gltf";
    writeGltf(path, syntheticScene(6000, 200));
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    Camera cam{{-60, -70, 45}, {10, 5, 0}, 45};
    Rendered split = renderHardCase("split-cells", text.str(), cam, 160, 90, "timeout 300");
    Rendered whole = renderHardCase("whole-cells", text.str(), cam, 160, 90, "timeout 300", {"--no-cell-split"});
    ASSERT_EQ(split.coverage.samples.size(), whole.coverage.samples.size());
    int maxDiff = 0;
    double inkSplit = 0, inkWhole = 0;
    for (size_t i = 0; i < split.coverage.samples.size(); ++i) {
        maxDiff = std::max(maxDiff, std::abs(int(split.coverage.samples[i]) - int(whole.coverage.samples[i])));
        inkSplit += split.coverage.samples[i], inkWhole += whole.coverage.samples[i];
    }
    EXPECT_GT(inkWhole, 0.05 * 65535 * double(split.coverage.samples.size())); // the view is full of markings
    EXPECT_LE(maxDiff, 2) << "of 65535";
    EXPECT_NEAR(inkSplit / inkWhole, 1.0, 1e-4);
}

// Lists are walked from the last-painted marking down, each going under those met
// (front to back), and a slice close up stops under an opaque layer: 20 opaque markings
// stacked on one another cost about one evaluation, not 20, and look the same.
TEST(HardCamera, StackedOpaqueMarkingsStopAtTheTopOne) {
    std::vector<glm::dvec2> pts;
    for (int i = 0; i < 20; ++i) pts.insert(pts.end(), {{-30, 0}, {30, 0}});
    std::string dir = outputDir("stacked-markings");
    {
        std::ofstream out(dir + "/stacked.gltf");
        out << lineGltf(gltfGround(pts), 1, R"({"width": 10})");
    }
    RunResult r = runTarmac({"render", dir + "/stacked.gltf", "--eye", "0,-0.5,3", "--target", "0,0,0", "--size",
                             "64x48", "--coverage", "--time", "--repeat", "1", "--out", dir + "/stacked.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectValidated(r);
    size_t at = r.out.find("segments evaluated per pixel: mean ");
    ASSERT_NE(at, std::string::npos) << r.out;
    double mean = std::stod(r.out.substr(at + 35));
    EXPECT_LT(mean, 2.0) << r.out;
    PngImage img = readPng(dir + "/stacked.png");
    EXPECT_EQ(*std::min_element(img.samples.begin(), img.samples.end()), 65535) << "the band fills the view";
}
