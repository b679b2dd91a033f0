// The bitmap method as a user runs it: `tarmac render --method bitmap` on the default
// airport, validated, close to the CPU reference in the touchdown view and, being a
// texture magnified there, blurrier than tarmac's analytic pass.
#include <gtest/gtest.h>

#include <cmath>

#include "airport/builtin_scene.h"
#include "marking/curve.h"
#include "reference/coverage_error.h"
#include "reference/reference.h"
#include "scene/image_io.h"
#include "test_support.h"

using namespace tarmac;

namespace {

constexpr int kWidth = 256, kHeight = 144;

PngImage renderCoverage(const std::string& method, const std::string& out) {
    std::vector<std::string> args = {"render", "--method", method, "--coverage", "--size",
                                     std::to_string(kWidth) + "x" + std::to_string(kHeight), "--out", out};
    if (method == "bitmap") args.insert(args.end(), {"--texel", "0.2"});
    test::RunResult r = test::runTarmac(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    return readPng(out);
}

} // namespace

TEST(Bitmap, TouchdownViewIsCloseToTheReferenceAndBlurrierThanTarmac) {
    std::string dir = test::outputDir("bitmap-touchdown");
    PngImage bitmap = renderCoverage("bitmap", dir + "/bitmap.png");
    PngImage tarmac = renderCoverage("tarmac", dir + "/tarmac.png");
    ASSERT_EQ(bitmap.width, kWidth);
    ASSERT_EQ(tarmac.width, kWidth);
    Scene scene = builtinScene();
    std::vector<double> truth = referenceCoverage(buildSegments(scene), scene, defaultCamera(scene), kWidth, kHeight);
    CoverageError eb = coverageError(coverageOf(bitmap), truth), et = coverageError(coverageOf(tarmac), truth);
    std::printf("touchdown, 20 cm texels: bitmap mean error %.4f, ink %.3f; tarmac %.4f, ink %.3f\n", eb.mean, eb.ink(),
                et.mean, et.ink());
    // Close: the same markings, in the right places, with their ink.
    EXPECT_LT(eb.mean, 0.08);
    EXPECT_NEAR(eb.ink(), 1.0, 0.05);
    // Blurrier: texels of 20 cm magnified to a few centimetres per pixel.
    EXPECT_GT(eb.mean, 1.5 * et.mean);
}

TEST(Bitmap, TexelsFinerThanTheMemoryCapAreRefused) {
    test::RunResult r = test::runTarmac({"render", "--method", "bitmap", "--texel", "0.01", "--out",
                                         test::outputDir("bitmap-refused") + "/x.png"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    std::vector<std::string> lines = test::messageLines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find("cap"), std::string::npos) << lines[0];
}
