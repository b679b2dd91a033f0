// Issue 17: black-bordered lines far away. A bordered line is two markings, its black
// border and its yellow core on it; where coverages add (far away), both were counted, so
// bordered lines thickened and darkened with distance (ink 1.28-1.34 of the union from
// 300 m on). A core that names its rim (Marking::rim) adds only the colour it changes
// there, and the pair counts the border's coverage once; what other markings paint over
// (crossings, lines meeting at a node) each segment leaves out far away by its share
// (marking/overlap.h). Measured against the CPU reference on the approach, with and
// without the rim named: ink against its union, and the markings' premultiplied colour
// (`tarmac render --premultiplied`) against its layers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>

#include "accuracy/metrics.h"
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

// Per shot: ink (summed coverage over the reference union's) and the colour of the
// markings alone against the reference's layers.
struct Figures {
    double ink = 0;
    ColourFigures colour;
    double summedInk = 0; // the sum of every marking's own coverage over the union's (reference)
};

std::vector<Figures> measure(const Scene& scene, const std::vector<Shot>& shots, const std::string& name,
                             double minPixels = 10) {
    std::string dir = test::outputDir(name);
    writeGltf(dir + "/lines.glb", scene);
    RenderResult gpu = renderCoverage(shots, kWidth, kHeight, dir + "/coverage", dir + "/lines.glb");
    EXPECT_TRUE(gpu.ok) << gpu.error;
    LayerRenderResult layers = renderPremultiplied(shots, kWidth, kHeight, dir + "/colour", dir + "/lines.glb");
    EXPECT_TRUE(layers.ok) << layers.error;
    if (!gpu.ok || !layers.ok) return {};
    std::vector<ReferenceLayers> ref = referenceLayerImages(shots, scene, buildSegments(scene), kWidth, kHeight, {});
    std::vector<Figures> out;
    for (size_t i = 0; i < shots.size(); ++i) {
        double t = 0, r = 0, summed = 0;
        for (size_t p = 0; p < ref[i].coverage.size(); ++p)
            t += gpu.images[i][p], r += ref[i].coverage[p], summed += ref[i].summed[p];
        EXPECT_GT(r, minPixels) << shots[i].name << ": the lines must cover pixels";
        out.push_back({r > 0 ? t / r : 0, colourError(layers.images[i], ref[i].premultiplied), r > 0 ? summed / r : 0});
    }
    return out;
}

std::vector<Figures> measure(bool nameTheRim) {
    return measure(borderedLines(nameTheRim), approach(), nameTheRim ? "bordered-far-rim" : "bordered-far-sum");
}

Scene withoutRims(Scene s) {
    for (Marking& m : s.markings) m.rim = glm::vec4(0);
    return s;
}

} // namespace

TEST(BorderedFar, ARimCountsTheBorderOnce) {
    std::vector<Figures> sum = measure(false), rim = measure(true);
    ASSERT_EQ(sum.size(), 4u);
    ASSERT_EQ(rim.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        std::printf("[bordered] %5.0f m: ink %.4f with the rim named, %.4f as two markings; colour error mean %.4f "
                    "p99 %.4f (%zu pixels) with the rim, mean %.4f p99 %.4f without\n",
                    kDistances[i], rim[i].ink, sum[i].ink, rim[i].colour.meanError, rim[i].colour.p99Error,
                    rim[i].colour.pixels, sum[i].colour.meanError, sum[i].colour.p99Error);
        EXPECT_NEAR(rim[i].ink, 1.0, 0.01) << kDistances[i] << " m: issue 17's target, ink within 1% of the union";
        EXPECT_LE(rim[i].colour.meanError, 0.01) << kDistances[i] << " m: issue 17's colour target";
        EXPECT_LE(rim[i].colour.p99Error, 0.1) << kDistances[i] << " m: issue 17's colour target";
    }
    // Without the rim named the core is a marking over the border: far away the border
    // adds only the ring the core leaves showing (marking/overlap.h), but where the pass
    // blends in its layers (50 m), independent layers count the core's area twice, and the
    // colour is worse at every distance (the test can fail: the rim must win).
    EXPECT_GT(sum[0].ink, 1.03);
    for (size_t i = 0; i < 4; ++i) EXPECT_GT(sum[i].colour.meanError, rim[i].colour.meanError) << kDistances[i] << " m";
}

// Real airports' approaches, as the far-field harness frames them (30 degrees), with the
// rims their import names and without: FMEE (bordered taxi lines everywhere), the
// shared file's three with the most bordered line nodes (LELL 486 of 919, KBIX 172 of
// 244, KBJC 113 of 940) and Sochi (281 of 1726).
struct RealAirport {
    const char* file;
    const char* icao;
    double inkBound[5]; // |ink - 1| per distance
};

// gtest names the instance by its airport, not by its bytes.
void PrintTo(const RealAirport& a, std::ostream* os) { *os << a.icao; }

const double kApproach[] = {30, 300, 1000, 3000, 8000};

class BorderedAirport : public ::testing::TestWithParam<RealAirport> {};

TEST_P(BorderedAirport, ApproachInkAndColour) {
    const RealAirport& a = GetParam();
    Scene scene = importAptDat(test::sourcePath(std::string("tests/data/apt/") + a.file), a.icao).scene;
    // The lines alone: the pavement's own figures are Fills.AptDatAirportsMatchTheReference's.
    scene.regions.clear();
    std::vector<Shot> shots;
    for (double d : kApproach) shots.push_back({"approach " + std::to_string(int(d)) + " m", approachCameraAt(scene, d, 30)});
    std::string name = std::string("bordered-far-") + a.icao;
    std::vector<Figures> rim = measure(scene, shots, name, 0.1), sum = measure(withoutRims(scene), shots, name + "-sum", 0.1);
    ASSERT_EQ(rim.size(), 5u);
    ASSERT_EQ(sum.size(), 5u);
    for (size_t i = 0; i < 5; ++i) {
        std::printf("[bordered] %s %5.0f m: ink %.4f with rims (coverages summed %.4f), %.4f as two markings (summed "
                    "%.4f); colour error mean %.4f p99 %.4f (%zu pixels) with rims, mean %.4f p99 %.4f without\n",
                    a.icao, kApproach[i], rim[i].ink, rim[i].summedInk, sum[i].ink, sum[i].summedInk,
                    rim[i].colour.meanError, rim[i].colour.p99Error, rim[i].colour.pixels, sum[i].colour.meanError,
                    sum[i].colour.p99Error);
        EXPECT_NEAR(rim[i].ink, 1.0, a.inkBound[i]) << kApproach[i] << " m";
        EXPECT_LE(rim[i].colour.meanError, 0.01) << kApproach[i] << " m: issue 17's colour target";
        EXPECT_LE(rim[i].colour.p99Error, 0.1) << kApproach[i] << " m: issue 17's colour target";
        EXPECT_LE(std::abs(rim[i].ink - 1), std::abs(sum[i].ink - 1) + 2e-3) << kApproach[i] << " m: a rim never costs accuracy";
    }
}

// Measured on 2026-12-22 (lavapipe, 160x90; the README's table has every figure): ink
// with rims at 30 m, 300 m, 1 km, 3 km, 8 km
//   FMEE 0.9997 1.0011 1.0009 1.0007 1.0046   LELL 1.0002 1.0031 1.0008 1.0054 0.9926
//   KBIX 1.0002 1.0002 0.9997 1.0034 0.9956   KBJC 1.0001 0.9966 1.0012 1.0009 0.9969
//   URSS 1.0002 0.9990 1.0029 0.9964 0.9954
// since each segment adds, far away, only the share of its ink later markings leave
// showing (marking/overlap.h). Before, the excess followed the reference's summed coverage
// (LELL 1.0175-1.0298 from 300 m on, KBIX 1.0175 at 3 km): lines crossing lines and
// runway markings, lines meeting at nodes, touching strokes, all counted twice. The bound
// is issue 17's target, 1% at every band.
INSTANTIATE_TEST_SUITE_P(
    Real, BorderedAirport,
    ::testing::Values(RealAirport{"fmee_apt.dat", "FMEE", {0.01, 0.01, 0.01, 0.01, 0.01}},
                      RealAirport{"xplane_airports_test_apt.dat", "LELL", {0.01, 0.01, 0.01, 0.01, 0.01}},
                      RealAirport{"xplane_airports_test_apt.dat", "KBIX", {0.01, 0.01, 0.01, 0.01, 0.01}},
                      RealAirport{"xplane_airports_test_apt.dat", "KBJC", {0.01, 0.01, 0.01, 0.01, 0.01}},
                      RealAirport{"urss_apt.dat", "URSS", {0.01, 0.01, 0.01, 0.01, 0.01}}),
    [](const auto& p) { return std::string(p.param.icao); });


// Far away a threshold's stripes are small rectangles under footprints larger than they
// are (46 x 1024 m pixels at 8 km, in 8 slices). Each slice's covered part is the
// footprint cut by the stripe's edges and ends, exactly, on the slice's own outline: the
// product of the fractions along and across counted 0.56-1.43 times the ink at 30-60
// degrees from the view (URSS's crossing runway), and the slice's parallelogram,
// overlapping its neighbours', 1.10 times a stripe on the seam between two pixels.
TEST(FarBars, ThresholdStripesKeepTheirInkAtAnyHeading) {
    for (double deg : {0.0, 30.0, 60.0, 90.0}) {
        double a = deg * M_PI / 180;
        glm::dvec2 along{std::sin(a), std::cos(a)}, across{along.y, -along.x};
        Scene s;
        s.source = "<threshold stripes>";
        for (int k = 0; k < 16; ++k) {
            glm::dvec2 at = (k - 7.5) * 3.5 * across; // the 0 degree stripes straddle pixel seams
            s.markings.push_back(Marking{.name = "stripe", .points = {at, at + 45.7 * along}, .smooth = false,
                                         .width = 1.75, .cap = Cap::Butt});
        }
        std::vector<Shot> shots;
        for (double d : {3000.0, 8000.0})
            shots.push_back({std::to_string(int(d)) + " m", Camera{{0, -d, d * std::tan(3 * M_PI / 180)}, {0, 0, 0}, 30}});
        std::vector<Figures> f = measure(s, shots, "far-bars-" + std::to_string(int(deg)), 0.02);
        ASSERT_EQ(f.size(), 2u);
        for (size_t i = 0; i < 2; ++i) {
            std::printf("[far bars] %2.0f degrees, %s: ink %.4f\n", deg, shots[i].name.c_str(), f[i].ink);
            EXPECT_NEAR(f[i].ink, 1.0, 0.03) << deg << " degrees, " << shots[i].name;
        }
    }
}

// Dashed lines far away, along the view and at 45 degrees to it, with periods from a
// hold line's 0.3 m to a centre line's 7.6 m: each footprint's dashes are the duty cycle
// of the dash pattern over its extent (tm_dashCoverage). Measured on 2026-12-22 at 300 m,
// 1 km and 3 km: ink 0.990-1.009 of the reference's; bounded at 2%.
TEST(FarDashes, DashedLinesKeepTheirInkAtAnyHeadingAndPeriod) {
    for (double deg : {0.0, 45.0})
        for (double period : {0.3, 1.0, 7.6}) {
            double a = deg * M_PI / 180;
            glm::dvec2 along{std::sin(a), std::cos(a)}, across{along.y, -along.x};
            Scene s;
            s.source = "<dashed lines>";
            for (int k = 0; k < 12; ++k) {
                glm::dvec2 at = (k - 5.5) * 1.5 * across;
                s.markings.push_back(Marking{.name = "dashed", .points = {at - 200.0 * along, at + 200.0 * along},
                                             .smooth = false, .width = 0.15, .cap = Cap::Butt, .dashOn = period,
                                             .dashOff = period});
            }
            std::vector<Shot> shots;
            for (double d : {300.0, 1000.0, 3000.0})
                shots.push_back({std::to_string(int(d)) + " m",
                                 Camera{{0, -d, d * std::tan(3 * M_PI / 180)}, {0, 0, 0}, 30 * std::min(1.0, 300 / d)}});
            std::string name = "far-dashes-" + std::to_string(int(deg)) + "-" + std::to_string(int(10 * period));
            std::vector<Figures> f = measure(s, shots, name, 0.02);
            ASSERT_EQ(f.size(), shots.size());
            for (size_t i = 0; i < f.size(); ++i) {
                std::printf("[far dashes] %2.0f degrees, period %.1f m, %s: ink %.4f\n", deg, period, shots[i].name.c_str(), f[i].ink);
                EXPECT_NEAR(f[i].ink, 1.0, 0.02) << deg << " degrees, period " << period << ", " << shots[i].name;
            }
        }
}
