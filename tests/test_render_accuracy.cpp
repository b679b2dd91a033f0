// Lavapipe's --coverage output against the CPU reference (double precision, stratified
// jittered samples per pixel, at least 32 x 32 and more along long footprints:
// reference/reference.h; exact distance to the curve), for top-down, oblique and low views
// of straight, curved, round-capped and butt-capped markings, on the default grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "marking/curve.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "reference/coverage_error.h"
#include "reference/reference.h"
#include "scene_fixtures.h"
#include "test_support.h"

using namespace tarmac;

namespace {

struct View {
    const char* name;
    Camera cam;
    double maxMeanError, maxP99Error;
};

const int kWidth = 192, kHeight = 128;

const View kViews[] = {
    // Bounds from measurement with ~20-50% headroom. The low view is 5 degrees above the
    // ground with 1-2 m footprints on 0.15-1.8 m strokes: the straight-edge model is
    // weakest there (butt corners under skewed footprints, tight curves), so those
    // footprints are sliced along their long axis (p99 0.08-0.17 before slicing, 0.02-0.08
    // with it).
    {"top", {{0.3, 0.2, 42}, {0.3, 0.2, 0}, 45}, 0.008, 0.06},
    {"oblique", {{-20, -28, 18}, {0, 0, 0}, 45}, 0.010, 0.08},
    {"low", {{2, -17, 1.6}, {0, 0, 0}, 45}, 0.011, 0.11},
};

// `looser` scales the view's error bounds for scenes with many more edges per stroke (dash
// corners take the separable width-times-along model at its weakest).
void checkScene(const std::string& name, const Scene& scene, double looser = 1.0) {
    std::string file = test::sceneFile(name, scene);
    Scene loaded = loadGltf(file);
    std::vector<CurveSegment> segs = buildSegments(loaded);
    std::string dir = test::outputDir("accuracy-" + name);
    for (const View& v : kViews) {
        SCOPED_TRACE(name + "/" + v.name);
        std::string out = dir + "/" + v.name + ".png";
        char eye[128], target[128];
        std::snprintf(eye, sizeof eye, "%.17g,%.17g,%.17g", v.cam.eye.x, v.cam.eye.y, v.cam.eye.z);
        std::snprintf(target, sizeof target, "%.17g,%.17g,%.17g", v.cam.target.x, v.cam.target.y, v.cam.target.z);
        test::RunResult r = test::runTarmac({"render", file, "--coverage", "--eye", eye, "--target", target,
                                             "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight),
                                             "--out", out});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        test::expectValidated(r);
        PngImage gpu = readPng(out);
        ASSERT_EQ(gpu.bitDepth, 16);
        ASSERT_EQ(gpu.channels, 1);
        ASSERT_EQ(gpu.width, kWidth);
        std::vector<double> truth = referenceCoverage(segs, loaded, v.cam, kWidth, kHeight);
        CoverageError m = coverageError(coverageOf(gpu), truth);
        std::printf("[accuracy] %-8s %-8s active %5zu px  mean |err| %.4f  p99 %.4f  max %.4f  ink %.4f\n",
                    name.c_str(), v.name, m.active, m.mean, m.p99, m.max, m.ink());
        std::ofstream(dir + "/" + v.name + ".metrics.txt")
            << "active " << m.active << "\nmean " << m.mean << "\np99 " << m.p99 << "\nmax "
            << m.max << "\nink " << m.ink() << "\n";
        EXPECT_GT(m.active, 200u) << "the view must show the markings";
        EXPECT_NEAR(m.ink(), 1.0, 0.02);
        EXPECT_LT(m.mean, v.maxMeanError * looser);
        EXPECT_LT(m.p99, v.maxP99Error * looser);
    }
}

} // namespace

TEST(Accuracy, Straight) { checkScene("straight", test::straightScene()); }
TEST(Accuracy, Curved) { checkScene("curved", test::curvedScene()); }
TEST(Accuracy, RoundCaps) { checkScene("roundcap", test::roundCapScene()); }
TEST(Accuracy, ButtCaps) { checkScene("buttcap", test::buttCapScene()); }
TEST(Accuracy, DashesAndParallelLines) { checkScene("styled", test::styledScene(), 1.6); }

TEST(Accuracy, BruteForceMatchesGrid) {
    // The grid is an acceleration only: the image must be identical without it.
    std::string file = test::sceneFile("bruteforce", test::curvedScene());
    std::string dir = test::outputDir("bruteforce");
    std::vector<std::string> common = {"render", file, "--coverage", "--eye", "-20,-28,18", "--target", "0,0,0",
                                       "--size", "192x128"};
    std::vector<std::string> a = common, b = common;
    a.insert(a.end(), {"--out", dir + "/grid.png"});
    b.insert(b.end(), {"--brute-force", "--out", dir + "/brute.png"});
    for (const auto& args : {a, b}) {
        test::RunResult r = test::runTarmac(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        test::expectValidated(r);
    }
    PngImage grid = readPng(dir + "/grid.png");
    EXPECT_EQ(grid.samples, readPng(dir + "/brute.png").samples);
    EXPECT_GT(std::count_if(grid.samples.begin(), grid.samples.end(), [](uint16_t v) { return v > 0; }), 500)
        << "the view shows the curves (two empty images would be identical too)";
}
