// Issue 8's targets at a CI size, on the real renderer: frames of the default airport
// along the approach (30 degrees of view, as the issue measures) and the taxi path (its
// own 50 degrees: the only frames that reach the 2-10 m band), 160x90. Every band: mean
// |error| <= 0.02, p99 <= 0.2, ink within 3%, and about twice today's figures; flicker
// on 3 m moves at 300 m, 1 km and 5 km before the threshold <= 1.2 times the
// reference's own. ctest runs it as FarField.Targets; `cmake --build build --target
// far-field-targets` runs it alone.
#include <gtest/gtest.h>

#include <cstdio>

#include "accuracy/frames.h"
#include "accuracy/metrics.h"
#include "accuracy/reference_runs.h"
#include "accuracy/render.h"
#include "airport/builtin_scene.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::accuracy;

namespace {

const int kWidth = 160, kHeight = 90;
const double kMaxMean = 0.02, kMaxP99 = 0.2, kMaxInk = 0.03, kMaxFlicker = 1.2;
// The targets are 10-20 times what tarmac measures, so a tenfold regression
// would pass them: each band is also held to about twice its figures as measured
// (lavapipe, Mesa 22.3.6, 2026-12-22; in brackets), ink to at least 0.2%. The 1-10 km
// band was mean 0.0008, p99 0.0123, ink 1.0237 before a segment's two cuts were added
// instead of multiplied (bars shorter than the footprint counted too much), and mean
// 0.0005, p99 0.0063 before a footprint straddling an end and an edge was cut exactly.
struct BandBound {
    double mean, p99, ink;
};
const BandBound kBandBounds[] = {
    {0.003, 0.085, 0.002}, // 2-10 m:      mean 0.0014, p99 0.0421, ink 1.0010
    {0.005, 0.025, 0.0025}, // 10-100 m:   mean 0.0022, p99 0.0115, ink 1.0011
    {0.003, 0.016, 0.002}, // 100 m-1 km:  mean 0.0012, p99 0.0078, ink 1.0002
    {0.0012, 0.008, 0.007}, // 1-10 km:    mean 0.0004, p99 0.0035, ink 1.0035
};
// Flicker runs: 3 m moves at each distance before the threshold, each through a lens whose
// pixels span about as much ground across the view as 30 degrees do at 300 m, so the
// markings cover enough pixels to flicker at all (at 30 degrees, 5 km out, tarmac's
// change was 7.5e-8 per pixel, below one 16-bit step, and the reference's was its noise).
const double kFlickerAt[] = {300, 1000, 5000};
const double kFlickerFov[] = {30, 9, 1.8};
const int kFlickerFrames = 4;

struct Measured {
    std::string error;
    std::vector<BandFigures> bands;
    Flicker flicker[3];
    double flickerInk[3] = {0, 0, 0}; // tarmac's ink over the reference's in each run
};

Measured measure() {
    Measured m;
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    std::vector<Shot> shots;
    for (double d : {8000.0, 5000.0, 3000.0, 2000.0, 1000.0, 600.0, 300.0, 100.0, 30.0, -200.0, -430.0})
        shots.push_back({"approach", approachCameraAt(scene, d, 30)});
    std::vector<Shot> taxi = taxiShots(scene, 3, 0);
    shots.insert(shots.end(), taxi.begin(), taxi.end());
    size_t banded = shots.size();
    for (const double& d : kFlickerAt) {
        std::vector<Shot> f = flickerShots(scene, kFlickerAt[&d - kFlickerAt], kFlickerFrames, 3.0, kFlickerFov[&d - kFlickerAt]);
        shots.insert(shots.end(), f.begin(), f.end());
    }
    RenderResult gpu = renderCoverage(shots, kWidth, kHeight, test::outputDir("far-field-targets"));
    if (!gpu.ok) return m.error = gpu.error, m;
    std::vector<Shot> single(shots.begin(), shots.begin() + long(banded));
    Frames ref = referenceImages(single, scene, segs, kWidth, kHeight, {});
    BandErrors errors;
    for (size_t i = 0; i < banded; ++i) errors.add(shots[i].camera, kWidth, kHeight, gpu.images[i], ref[i]);
    m.bands = errors.figures();
    for (int r = 0; r < 3; ++r) {
        size_t first = banded + size_t(r) * kFlickerFrames;
        std::vector<Shot> run(shots.begin() + long(first), shots.begin() + long(first) + kFlickerFrames);
        Frames t(gpu.images.begin() + long(first), gpu.images.begin() + long(first) + kFlickerFrames);
        ReferenceOptions a, b;
        a.scale = b.scale = kFlickerScale;
        b.seed = 2;
        Frames ra = referenceImages(run, scene, segs, kWidth, kHeight, a);
        m.flicker[r] = flicker(t, ra, referenceImages(run, scene, segs, kWidth, kHeight, b));
        double inkT = 0, inkR = 0;
        for (int k = 0; k < kFlickerFrames; ++k)
            for (size_t i = 0; i < t[k].size(); ++i) inkT += t[k][i], inkR += ra[k][i];
        m.flickerInk[r] = inkR > 0 ? inkT / inkR : 0;
    }
    return m;
}

const Measured& measured() {
    static const Measured m = measure();
    return m;
}

void checkBand(size_t k) {
    const Measured& m = measured();
    ASSERT_TRUE(m.error.empty()) << m.error;
    const BandFigures& f = m.bands[k];
    std::printf("[targets] %-10s %6zu px  mean |err| %.4f  p99 %.4f  ink %.4f\n", bands()[k].name, f.pixels, f.meanError,
                f.p99Error, f.ink());
    EXPECT_GT(f.pixels, 50u) << "the frames must reach the band";
    EXPECT_LE(f.meanError, kMaxMean);
    EXPECT_LE(f.p99Error, kMaxP99);
    EXPECT_NEAR(f.ink(), 1.0, kMaxInk);
    EXPECT_LE(f.meanError, kBandBounds[k].mean) << "twice today's figure";
    EXPECT_LE(f.p99Error, kBandBounds[k].p99) << "twice today's figure";
    EXPECT_NEAR(f.ink(), 1.0, kBandBounds[k].ink) << "twice today's figure";
}

// Both measures, where the reference resolves the change: its true frame-to-frame change
// (the RMS from two independent runs' cross products) must stand above its own noise.
void checkFlicker(int r) {
    const Measured& m = measured();
    ASSERT_TRUE(m.error.empty()) << m.error;
    const Flicker& f = m.flicker[r];
    std::printf("[targets] flicker %5.0f m (%.1f deg): mean |change| ratio %.3f (tarmac %.4g, reference %.4g); RMS ratio "
                "%.3f (tarmac %.4g, reference %.4g, its noise %.4g)\n",
                kFlickerAt[r], kFlickerFov[r], f.ratio(), f.tarmacChange, f.referenceChange, f.rmsRatio(), f.tarmacRms,
                f.referenceRms, f.referenceNoise);
    EXPECT_GT(f.referenceRms, 2 * f.referenceNoise) << "the reference does not resolve the change: nothing is measured";
    EXPECT_LE(f.ratio(), kMaxFlicker);
    EXPECT_LE(f.rmsRatio(), kMaxFlicker);
    // An image without the markings does not flicker either: the frames must hold the ink.
    std::printf("[targets] flicker %5.0f m: ink %.4f of the reference's\n", kFlickerAt[r], m.flickerInk[r]);
    EXPECT_NEAR(m.flickerInk[r], 1.0, kMaxInk) << "tarmac's ink over the reference's in these frames";
}

} // namespace

TEST(FarFieldTargets, Band2To10m) { checkBand(0); }
TEST(FarFieldTargets, Band10To100m) { checkBand(1); }
TEST(FarFieldTargets, Band100mTo1km) { checkBand(2); }
TEST(FarFieldTargets, Band1To10km) { checkBand(3); }
TEST(FarFieldTargets, Flicker300m) { checkFlicker(0); }
TEST(FarFieldTargets, Flicker1km) { checkFlicker(1); }
TEST(FarFieldTargets, Flicker5km) { checkFlicker(2); }
