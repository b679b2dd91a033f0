// Issue 8's targets at a CI size, on the real renderer: frames of the default airport
// along the approach (30 degrees of view, as the issue measures) and the taxi path (its
// own 50 degrees: the only frames that reach the 2-10 m band), 160x90. Every band: mean
// |error| <= 0.02, p99 <= 0.2, ink within 3%; flicker on 3 m moves at 300 m, 1 km and
// 5 km before the threshold <= 1.2 times the reference's own.
//
// Written against the renderer before the far-field filtering, which failed all but the
// 2-10 m band, so this program is built but registered with ctest only with
// -DTARMAC_FAR_FIELD_TARGETS=ON: run it with `cmake --build build --target
// far-field-targets` or build/tests/tarmac_far_field_targets.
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
const double kFlickerAt[] = {300, 1000, 5000};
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
    for (double d : kFlickerAt) {
        std::vector<Shot> f = flickerShots(scene, d, kFlickerFrames, 3.0, 30);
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
}

// Both measures where the reference's change is resolved (300 m, 1 km); at 5 km the true
// change is below the reference's noise, only the mean absolute one is defined there (and
// reads low: the reference's noise adds to its change).
void checkFlicker(int r) {
    const Measured& m = measured();
    ASSERT_TRUE(m.error.empty()) << m.error;
    const Flicker& f = m.flicker[r];
    std::printf("[targets] flicker %5.0f m: mean |change| ratio %.3f (tarmac %.4g, reference %.4g); RMS ratio %.3f\n",
                kFlickerAt[r], f.ratio(), f.tarmacChange, f.referenceChange, f.rmsRatio());
    EXPECT_LE(f.ratio(), kMaxFlicker);
    // An image without the markings does not flicker either: the frames must hold the ink.
    EXPECT_NEAR(m.flickerInk[r], 1.0, kMaxInk) << "tarmac's ink over the reference's in these frames";
    if (kFlickerAt[r] <= 1000) EXPECT_LE(f.rmsRatio(), kMaxFlicker);
}

} // namespace

TEST(FarFieldTargets, Band2To10m) { checkBand(0); }
TEST(FarFieldTargets, Band10To100m) { checkBand(1); }
TEST(FarFieldTargets, Band100mTo1km) { checkBand(2); }
TEST(FarFieldTargets, Band1To10km) { checkBand(3); }
TEST(FarFieldTargets, Flicker300m) { checkFlicker(0); }
TEST(FarFieldTargets, Flicker1km) { checkFlicker(1); }
TEST(FarFieldTargets, Flicker5km) { checkFlicker(2); }
