// Issue 17's first case: black-bordered lines far away. A bordered line is two markings,
// its black border and its yellow core on it; where coverages add (far away), both were
// counted, so bordered lines thickened and darkened with distance (ink 1.28-1.34 of the
// union from 300 m on). A core that names its rim (Marking::rim) adds only the colour it
// changes there, and the pair counts the border's coverage once. Measured against the CPU
// reference's union, on the approach at 50 m to 3 km, with and without the rim named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "accuracy/reference_runs.h"
#include "accuracy/render.h"
#include "airport/apt_scene.h"
#include "marking/curve.h"
#include "scene/gltf_writer.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::accuracy;

namespace {

const int kWidth = 160, kHeight = 90;
const double kDistances[] = {50, 300, 1000, 3000};

// 12 yellow 15 cm lines on 45 cm black borders, 1.5 m apart, 1.5 km long, running away
// from the camera as a runway's lines do.
Scene borderedLines(bool nameTheRim) {
    Scene s;
    s.source = "<bordered lines>";
    const glm::vec4 black{0.01f, 0.01f, 0.01f, 1}, yellow{0.80f, 0.55f, 0.05f, 1};
    for (int pass = 0; pass < 2; ++pass)
        for (int k = 0; k < 12; ++k) {
            double x = (k - 5.5) * 1.5;
            Marking m{.name = (pass ? "core " : "border ") + std::to_string(k), .points = {{x, 0}, {x, 1500}},
                      .smooth = false, .width = pass ? 0.15 : 0.45, .cap = Cap::Butt, .color = pass ? yellow : black};
            if (pass && nameTheRim) m.rim = black;
            s.markings.push_back(m);
        }
    return s;
}

std::vector<Shot> approach() {
    std::vector<Shot> shots;
    // On a 3 degree slope, looking at the lines' near end, through 30 degrees out to 300 m
    // and narrower lenses beyond (9 at 1 km, 3 at 3 km), so that the lines cover pixels:
    // the footprints there are still metres long, where coverages add.
    for (double d : kDistances)
        shots.push_back({"approach " + std::to_string(int(d)) + " m",
                         Camera{{0, -d, d * std::tan(3 * M_PI / 180)}, {0, 100, 0}, 30 * std::min(1.0, 300 / d)}});
    return shots;
}

// Ink (summed coverage over the reference's) per shot.
std::vector<double> inkOf(const Scene& scene, const std::vector<Shot>& shots, const std::string& name,
                          double minPixels = 10) {
    std::string dir = test::outputDir(name);
    writeGltf(dir + "/lines.glb", scene);
    RenderResult gpu = renderCoverage(shots, kWidth, kHeight, dir, dir + "/lines.glb");
    EXPECT_TRUE(gpu.ok) << gpu.error;
    if (!gpu.ok) return {};
    std::vector<std::vector<double>> ref = referenceImages(shots, scene, buildSegments(scene), kWidth, kHeight, {});
    std::vector<double> ink;
    for (size_t i = 0; i < shots.size(); ++i) {
        double t = 0, r = 0;
        for (size_t p = 0; p < ref[i].size(); ++p) t += gpu.images[i][p], r += ref[i][p];
        EXPECT_GT(r, minPixels) << shots[i].name << ": the lines must cover pixels";
        ink.push_back(r > 0 ? t / r : 0);
    }
    return ink;
}

std::vector<double> inkOf(bool nameTheRim) {
    return inkOf(borderedLines(nameTheRim), approach(), nameTheRim ? "bordered-far-rim" : "bordered-far-sum");
}

Scene withoutRims(Scene s) {
    for (Marking& m : s.markings) m.rim = glm::vec4(0);
    return s;
}

} // namespace

TEST(BorderedFar, ARimCountsTheBorderOnce) {
    std::vector<double> sum = inkOf(false), rim = inkOf(true);
    ASSERT_EQ(sum.size(), 4u);
    ASSERT_EQ(rim.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        std::printf("[bordered] %5.0f m: ink %.4f with the rim named, %.4f as two markings\n", kDistances[i], rim[i],
                    sum[i]);
        EXPECT_NEAR(rim[i], 1.0, 0.01) << kDistances[i] << " m: issue 17's target, ink within 1% of the union";
    }
    // The defect the rim removes is there without it, far away (the test can fail).
    EXPECT_GT(sum[1], 1.1);
    EXPECT_GT(sum[2], 1.1);
    EXPECT_GT(sum[3], 1.1);
}

// A real airport's approach (FMEE, many bordered lines), as the far-field harness frames
// it (30 degrees), with the rims its import names and without.
TEST(BorderedFar, RealAirportApproach) {
    Scene scene = importAptDat(test::sourcePath("tests/data/apt/fmee_apt.dat"), "FMEE").scene;
    std::vector<Shot> shots;
    const double at[] = {30, 300, 1000, 3000, 8000};
    for (double d : at) shots.push_back({"approach " + std::to_string(int(d)) + " m", approachCameraAt(scene, d, 30)});
    std::vector<double> rim = inkOf(scene, shots, "bordered-far-fmee", 0.2),
                        sum = inkOf(withoutRims(scene), shots, "bordered-far-fmee-sum", 0.2);
    ASSERT_EQ(rim.size(), 5u);
    ASSERT_EQ(sum.size(), 5u);
    // Measured on 2026-12-20 (lavapipe, 160x90): with rims 1.0005, 1.0049, 1.0094, 1.0302,
    // 1.1320; as two markings 1.0080, 1.0852, 1.1094, 1.1535, 1.2423. Out to 1 km within
    // issue 17's 1%; beyond, what is left is overlap the rim does not describe (crossing
    // lines, bordered pieces too small for a level, boxed with others by colour), each
    // bound about twice today's excess.
    const double bound[] = {0.01, 0.01, 0.015, 0.06, 0.26};
    for (size_t i = 0; i < 5; ++i) {
        std::printf("[bordered] FMEE %5.0f m: ink %.4f with rims, %.4f as two markings\n", at[i], rim[i], sum[i]);
        EXPECT_NEAR(rim[i], 1.0, bound[i]) << at[i] << " m";
        if (i > 0) EXPECT_LT(rim[i], sum[i] - 0.05) << at[i] << " m: the rims must pay";
    }
}
