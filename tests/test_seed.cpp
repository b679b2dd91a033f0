// The seed method (shaders/seed.frag): the published method as written renders the
// default airport cleanly, and on a curved segment it is measurably worse than tarmac's
// pass, for the reasons METHOD.md gives (binary edges, width along the chord's
// perpendicular, chord-only cell lists).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "hard_case_support.h"
#include "scene/image_io.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::test;

namespace {

double meanCoverage(const PngImage& img) {
    std::vector<double> c = coverageOf(img);
    return std::accumulate(c.begin(), c.end(), 0.0) / double(c.size());
}

// One segment from (-10, 0) to (10, 0) with its end tangents 45 degrees from the chord:
// a quarter circle of radius 14.1 m bulging 4.1 m to the left, 1 m wide. Where the curve
// is steep the seed's stroke is about 1/cos(45) = 1.4 times too thin, and with 4 m cells
// the bulge leaves the cells the chord crosses.
std::string quarterArc() {
    double r = std::sqrt(0.5);
    return lineGltf(gltfGround({{-10, 0}, {10, 0}}), 1, R"({"width": 1.0, "cap": "butt"})", "", "",
                    gltfNormals({{-r, r}, {r, r}}));
}

const Camera kAbove{{0.3, -4, 26}, {0, 2, 0}, 45};

} // namespace

TEST(Seed, RendersTheDefaultAirportWithoutValidationErrors) {
    std::string dir = outputDir("seed-airport");
    PngImage cov[2];
    const char* methods[2] = {"seed", "tarmac"};
    for (int i = 0; i < 2; ++i) {
        RunResult r = runTarmac({"render", "--method", methods[i], "--size", "320x180", "--coverage", "--time", "--out",
                                 dir + "/" + methods[i] + ".png"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        expectValidated(r);
        std::printf("%s: %s", methods[i], r.out.c_str());
        cov[i] = readPng(dir + "/" + methods[i] + ".png");
    }
    double seed = meanCoverage(cov[0]), tarmac = meanCoverage(cov[1]);
    std::printf("mean coverage of the default view: seed %.4f, tarmac %.4f\n", seed, tarmac);
    // The seed paints the same markings, roughly: not nothing, not everything.
    EXPECT_GT(seed, 0.5 * tarmac);
    EXPECT_LT(seed, 1.5 * tarmac);
}

TEST(Seed, CurvedSegmentIsWorseThanTarmac) {
    std::string g = quarterArc();
    CoverageFigures tarmac = compareWithReference(renderHardCase("seed-arc-tarmac", g, kAbove, 128, 96), "tarmac");
    // The scene's own cells (4 m here), and cells of 64 m that hold the whole arc, so that
    // only the width and edge defects remain.
    CoverageFigures seed =
        compareWithReference(renderHardCase("seed-arc", g, kAbove, 128, 96, "", {"--method", "seed", "--cell-size", "4"}), "seed");
    CoverageFigures wide = compareWithReference(
        renderHardCase("seed-arc-wide", g, kAbove, 128, 96, "", {"--method", "seed", "--cell-size", "64"}), "seed 64 m");
    for (auto [name, f] : {std::pair{"tarmac", tarmac}, std::pair{"seed, 4 m cells", seed}, std::pair{"seed, 64 m cells", wide}})
        std::printf("%-18s mean |error| %.4f  p99 %.4f  ink %.3f  (%zu pixels)\n", name, f.mean, f.p99, f.ink, f.active);
    EXPECT_LT(tarmac.mean, 0.01);
    EXPECT_GT(wide.mean, 3 * tarmac.mean) << "binary edges and the chord-perpendicular width should show";
    EXPECT_LT(wide.ink, 0.97) << "the stroke should thin where the curve is steep";
    EXPECT_GT(seed.mean, wide.mean) << "chord-only cells should cut the bulge off";
    EXPECT_LT(seed.ink, wide.ink);
}

TEST(Seed, NearlyStraightSegmentRendersWithoutNaN) {
    // End normals 1e-9 rad off the chord's (as HardCase.NearlyStraightSegment): s_k is
    // about 1e-9 and the support circles' radius 1e10 m, unguarded on purpose. What
    // matters is that the run is clean and no pixel is NaN (renderHardCase checks both).
    // In float this case happens to come out straight: c_k rounds to 1 and x^2 vanishes
    // under R^2, so the offset is R - R = 0. (The cancellation bites where R is a few
    // thousand half lengths: an error of about 2e-4 half lengths, 0.3 m on a 3 km chord.)
    // 64 m cells hold the whole stroke, so the figures are the binary edges alone.
    double a = 1e-9;
    std::string g = lineGltf(gltfGround({{-10, 0}, {10, 0}}), 1, R"({"width": 0.4})", "", "",
                             gltfNormals({{-std::sin(a), std::cos(a)}, {std::sin(a), std::cos(a)}}));
    CoverageFigures f = compareWithReference(
        renderHardCase("seed-nearly-straight", g, {{0.3, -6, 24}, {0, 0, 0}, 45}, 128, 96, "", {"--method", "seed", "--cell-size", "64"}),
        "seed nearly straight");
    std::printf("seed, nearly straight: mean |error| %.4f  p99 %.4f  ink %.3f\n", f.mean, f.p99, f.ink);
    // Measured 0.168, 0.491 and 1.000 (binary edges, one sample a pixel): bounds at about
    // twice the error, and the stroke's ink within 5% (it renders at all, and straight).
    EXPECT_LE(f.mean, 0.34);
    EXPECT_NEAR(f.ink, 1.0, 0.05);
}
