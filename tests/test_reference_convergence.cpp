// The CPU reference must itself be right far away (issue 8): doubling its sample counts
// along both screen axes (4x the samples) must change its images far less than the
// accuracy targets it judges tarmac by (band mean 0.02, p99 0.2, ink 3%, flicker 1.2x).
// Frames of the default airport along the approach and taxi paths at the CI size of the
// far-field target tests; figures printed as [convergence] lines.
#include <gtest/gtest.h>

#include <cstdio>

#include "accuracy/frames.h"
#include "accuracy/metrics.h"
#include "accuracy/reference_runs.h"
#include "airport/builtin_scene.h"
#include "reference/reference.h"

using namespace tarmac;
using namespace tarmac::accuracy;

namespace {

const int kWidth = 160, kHeight = 90;

// A fifth of each target: "far less" with room for the reference's own noise.
const double kMaxMean = 0.004, kMaxP99 = 0.04, kMaxInk = 0.006, kMaxChange = 0.05;

struct Pair {
    std::vector<double> base, doubled;
};

Pair renderBoth(const Scene& scene, const std::vector<CurveSegment>& segs, const Camera& cam) {
    ReferenceOptions base, doubled;
    doubled.scale = 2;
    doubled.seed = 2; // independent jitter as well as finer strata
    ReferenceStats a, b;
    Pair p{referenceCoverage(segs, scene, cam, kWidth, kHeight, base, &a),
           referenceCoverage(segs, scene, cam, kWidth, kHeight, doubled, &b)};
    std::printf("[convergence] reference %.2f s (%lld samples, up to %d x %d), doubled %.2f s (%lld, up to %d x %d)\n",
                a.seconds, a.samples, a.maxAcross, a.maxAlong, b.seconds, b.samples, b.maxAcross, b.maxAlong);
    return p;
}

} // namespace

TEST(ReferenceConvergence, DoublingTheSamplesChangesEveryBandFarLessThanTheTargets) {
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    std::vector<Shot> shots;
    for (double d : {8000.0, 3000.0, 1000.0, 300.0, -430.0}) shots.push_back({"approach", approachCameraAt(scene, d, 30)});
    std::vector<Shot> taxi = taxiShots(scene, 2, 0);
    shots.insert(shots.end(), taxi.begin(), taxi.end());
    BandErrors change;
    for (const Shot& s : shots) {
        Pair p = renderBoth(scene, segs, s.camera);
        change.add(s.camera, kWidth, kHeight, p.base, p.doubled);
    }
    std::vector<BandFigures> f = change.figures();
    for (size_t k = 0; k < f.size(); ++k) {
        SCOPED_TRACE(bands()[k].name);
        std::printf("[convergence] %-10s %6zu px  mean |change| %.5f  p99 %.5f  max %.5f  ink %.5f\n", bands()[k].name,
                    f[k].pixels, f[k].meanError, f[k].p99Error, f[k].maxError, f[k].ink());
        EXPECT_GT(f[k].pixels, 50u) << "the frames must reach every band";
        EXPECT_LT(f[k].meanError, kMaxMean);
        EXPECT_LT(f[k].p99Error, kMaxP99);
        EXPECT_NEAR(f[k].ink(), 1.0, kMaxInk);
    }
}

TEST(ReferenceConvergence, DoublingTheSamplesKeepsTheReferencesOwnFrameToFrameChange) {
    // Flicker divides tarmac's change by the reference's, which must be the image's change
    // and not sampling noise. Flicker runs sample at kFlickerScale (4x the samples of
    // single frames); its unbiased RMS estimate (two seeds) must agree with that of twice
    // the density at 300 m and 1 km. At 5 km the true change of 3 m moves is below the
    // noise of either density (printed, not asserted), and the mean absolute change of
    // noisy runs is an upper bound of the true one.
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    for (double d : {300.0, 1000.0, 5000.0}) {
        SCOPED_TRACE(d);
        std::vector<Shot> shots = flickerShots(scene, d, 2, 3.0, 30);
        Flicker f[2];
        for (int k = 0; k < (d > 1000 ? 1 : 2); ++k) {
            ReferenceOptions a, b;
            a.scale = b.scale = kFlickerScale * (k + 1);
            a.seed = 1 + 2 * k, b.seed = 2 + 2 * k;
            Frames ra = referenceImages(shots, scene, segs, kWidth, kHeight, a);
            Frames rb = referenceImages(shots, scene, segs, kWidth, kHeight, b);
            f[k] = flicker(ra, ra, rb);
        }
        if (d > 1000) {
            std::printf("[convergence] flicker %5.0f m: reference mean |change| %.4g, unbiased RMS change %.4g\n", d,
                        f[0].referenceChange, f[0].referenceRms);
            continue;
        }
        std::printf("[convergence] flicker %5.0f m: reference mean |change| %.4g, doubled %.4g (ratio %.3f); "
                    "unbiased RMS change %.4g, doubled %.4g (ratio %.3f)\n", d, f[0].referenceChange, f[1].referenceChange,
                    f[0].referenceChange / f[1].referenceChange, f[0].referenceRms, f[1].referenceRms,
                    f[0].referenceRms / f[1].referenceRms);
        ASSERT_GT(f[1].referenceRms, 0);
        EXPECT_NEAR(f[0].referenceRms / f[1].referenceRms, 1.0, kMaxChange);
    }
}
