// The accuracy harness of issue 8: renders the built-in default airport with the real
// renderer (build/tarmac render --coverage) along the approach path (10 km to touchdown)
// and the taxi path, compares every frame with the CPU reference, and prints per distance
// band the mean and 99th-percentile coverage error and the ink ratio, then flicker on
// slow moves at 300 m, 1 km and 5 km before the threshold. Writes the figures as CSV.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "accuracy/frames.h"
#include "accuracy/metrics.h"
#include "accuracy/reference_runs.h"
#include "accuracy/render.h"
#include "airport/builtin_scene.h"
#include "reference/reference.h"

using namespace tarmac;
using namespace tarmac::accuracy;

namespace {

const char* kUsage = R"(usage: tarmac_accuracy [--quick] [--size WxH] [--fov DEG] [--csv FILE] [--out-dir DIR]
                       [--approach-frames N] [--taxi-frames N] [--flicker-frames N] [--step M]
                       [--reference-scale S] [--flicker-scale S]

  --size WxH            image size (default 320x180)
  --fov DEG             vertical field of view for every frame (default: 30 on the
                        approach, as issue 8 measures; the taxi path's own 50, the only
                        way a 4 m eye sees the 2-10 m band)
  --quick               fewer frames (6 approach, 2 taxi, 3 per flicker run)
  --approach-frames N   frames from 10 km to touchdown, log-spaced (default 24)
  --taxi-frames N       frames along the taxi path (default 8)
  --flicker-frames N    frames per slow move (default 6), --step M apart (default 3)
  --reference-scale S   the reference's sample density per axis (default 1)
  --flicker-scale S     and its extra density in flicker runs, two seeds each (default 2)
  --csv FILE            figures as CSV (default tarmac-accuracy.csv)
  --out-dir DIR         where tarmac's images go (default build/test-output/accuracy-harness)
)";

struct Options {
    int width = 320, height = 180;
    double fov = 0; // 0: per path as above
    int approachFrames = 24, taxiFrames = 8, flickerFrames = 6;
    double step = 3;
    double referenceScale = 1;
    double flickerScale = kFlickerScale;
    std::string csv = "tarmac-accuracy.csv";
    std::string outDir = std::string(TARMAC_TEST_OUTPUT) + "/accuracy-harness";
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        const char* v = nullptr;
        if (a == "--quick") o.approachFrames = 6, o.taxiFrames = 2, o.flickerFrames = 3;
        else if (a == "--size" && (v = next())) {
            if (std::sscanf(v, "%dx%d", &o.width, &o.height) != 2 || o.width < 1 || o.height < 1) return false;
        } else if (a == "--fov" && (v = next())) o.fov = std::atof(v);
        else if (a == "--approach-frames" && (v = next())) o.approachFrames = std::atoi(v);
        else if (a == "--taxi-frames" && (v = next())) o.taxiFrames = std::atoi(v);
        else if (a == "--flicker-frames" && (v = next())) o.flickerFrames = std::atoi(v);
        else if (a == "--step" && (v = next())) o.step = std::atof(v);
        else if (a == "--reference-scale" && (v = next())) o.referenceScale = std::atof(v);
        else if (a == "--flicker-scale" && (v = next())) o.flickerScale = std::atof(v);
        else if (a == "--csv" && (v = next())) o.csv = v;
        else if (a == "--out-dir" && (v = next())) o.outDir = v;
        else return false;
    }
    return o.approachFrames >= 0 && o.taxiFrames >= 0 && (o.flickerFrames == 0 || o.flickerFrames >= 2) && o.referenceScale > 0 && o.flickerScale > 0;
}

void progress(const std::vector<Shot>& shots, const std::vector<ReferenceStats>& stats, const char* what) {
    for (size_t i = 0; i < shots.size(); ++i)
        std::fprintf(stderr, "reference %-24s %-7s %6.2f s  %7lld px sampled  %11lld samples  max %d x %d per pixel\n",
                     shots[i].name.c_str(), what, stats[i].seconds, stats[i].sampledPixels, stats[i].samples,
                     stats[i].maxAcross, stats[i].maxAlong);
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) return std::fprintf(stderr, "%s", kUsage), 2;
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    double approachFov = o.fov > 0 ? o.fov : 30;
    std::vector<Shot> shots = approachShots(scene, o.approachFrames, approachFov);
    std::vector<Shot> taxi = taxiShots(scene, o.taxiFrames, o.fov);
    shots.insert(shots.end(), taxi.begin(), taxi.end());
    const double flickerAt[] = {300, 1000, 5000};
    size_t banded = shots.size();
    for (double d : flickerAt) {
        std::vector<Shot> f = flickerShots(scene, d, o.flickerFrames, o.step, approachFov);
        shots.insert(shots.end(), f.begin(), f.end());
    }
    std::fprintf(stderr, "rendering %zu frames at %dx%d with build/tarmac ...\n", shots.size(), o.width, o.height);
    RenderResult gpu = renderCoverage(shots, o.width, o.height, o.outDir);
    if (!gpu.ok) return std::fprintf(stderr, "%s\n", gpu.error.c_str()), 1;
    ReferenceOptions ro;
    ro.scale = o.referenceScale;
    std::vector<ReferenceStats> stats;
    std::vector<Shot> single(shots.begin(), shots.begin() + long(banded));
    std::vector<Coverage> ref = referenceImages(single, scene, segs, o.width, o.height, ro, &stats);
    progress(single, stats, "");

    std::ofstream csv(o.csv);
    csv << "section,name,pixels,mean_abs_error,p99_abs_error,max_abs_error,ink_ratio,tarmac_change,reference_change,"
           "flicker_ratio,tarmac_rms_change,reference_rms_change,rms_flicker_ratio\n";
    std::printf("tarmac accuracy: default airport, %dx%d, fov %s; %d approach + %d taxi frames\n\n", o.width, o.height,
                o.fov > 0 ? (std::to_string(o.fov) + " deg").c_str() : "30 deg approach / 50 deg taxi",
                o.approachFrames, o.taxiFrames);
    std::printf("%-24s %8s %10s %8s %8s %8s\n", "frame", "pixels", "mean|err|", "p99", "max", "ink");
    BandErrors all;
    for (size_t i = 0; i < banded; ++i) {
        BandErrors one;
        one.add(shots[i].camera, o.width, o.height, gpu.images[i], ref[i]);
        all.add(shots[i].camera, o.width, o.height, gpu.images[i], ref[i]);
        // The frame's own figures over every band together.
        BandFigures f;
        double sum = 0;
        for (const BandFigures& b : one.figures()) {
            sum += b.meanError * double(b.pixels);
            f.pixels += b.pixels, f.inkTarmac += b.inkTarmac, f.inkReference += b.inkReference;
            f.p99Error = std::max(f.p99Error, b.p99Error), f.maxError = std::max(f.maxError, b.maxError);
        }
        f.meanError = f.pixels ? sum / double(f.pixels) : 0;
        std::printf("%-24s %8zu %10.4f %8.4f %8.4f %8.3f\n", shots[i].name.c_str(), f.pixels, f.meanError, f.p99Error,
                    f.maxError, f.ink());
        csv << "frame," << shots[i].name << "," << f.pixels << "," << f.meanError << "," << f.p99Error << ","
            << f.maxError << "," << f.ink() << ",,,,,,\n";
    }
    std::printf("(per frame, p99 is the worst band's)\n\n%-12s %8s %10s %8s %8s %8s   targets: mean <= 0.02, p99 <= 0.2, "
                "ink within 3%%\n", "band", "pixels", "mean|err|", "p99", "max", "ink");
    std::vector<BandFigures> figs = all.figures();
    for (size_t k = 0; k < figs.size(); ++k) {
        const BandFigures& f = figs[k];
        std::printf("%-12s %8zu %10.4f %8.4f %8.4f %8.3f\n", bands()[k].name, f.pixels, f.meanError, f.p99Error,
                    f.maxError, f.ink());
        csv << "band," << bands()[k].name << "," << f.pixels << "," << f.meanError << "," << f.p99Error << ","
            << f.maxError << "," << f.ink() << ",,,,,,\n";
    }
    std::printf("\nflicker: %d frames %.0f m apart; target ratio <= 1.2; reference at %gx the samples per axis\n%-12s %14s "
                "%14s %8s %14s %14s %8s\n", o.flickerFrames, o.step, o.referenceScale * o.flickerScale, "before thr.",
                "tarmac |chg|", "ref. |chg|", "ratio", "tarmac RMS", "ref. RMS", "ratio");
    for (size_t r = 0; r < 3 && o.flickerFrames > 0; ++r) {
        size_t first = banded + r * o.flickerFrames;
        std::vector<Shot> run(shots.begin() + long(first), shots.begin() + long(first + o.flickerFrames));
        Frames t(gpu.images.begin() + long(first), gpu.images.begin() + long(first + o.flickerFrames));
        ReferenceOptions a = ro, b = ro;
        a.scale = b.scale = o.referenceScale * o.flickerScale;
        b.seed = a.seed + 1;
        std::vector<ReferenceStats> sa, sb;
        Frames ra = referenceImages(run, scene, segs, o.width, o.height, a, &sa);
        Frames rb = referenceImages(run, scene, segs, o.width, o.height, b, &sb);
        progress(run, sa, "seed 1"), progress(run, sb, "seed 2");
        Flicker fl = flicker(t, ra, rb);
        std::string name = std::to_string(int(flickerAt[r])) + " m";
        std::printf("%-12s %14.4g %14.4g %8.3f %14.4g %14.4g %8.3f\n", name.c_str(), fl.tarmacChange, fl.referenceChange,
                    fl.ratio(), fl.tarmacRms, fl.referenceRms, fl.rmsRatio());
        csv << "flicker," << name << ",,,,,," << fl.tarmacChange << "," << fl.referenceChange << "," << fl.ratio() << ","
            << fl.tarmacRms << "," << fl.referenceRms << "," << fl.rmsRatio() << "\n";
    }
    std::printf("(mean |change|: issue 8's measure; the reference's keeps some sampling noise, which inflates it where\n"
                " the true change is tiny (5 km), so that ratio reads low there. RMS: the reference's from two seeds,\n"
                " unbiased; inf where its estimate is not positive, i.e. below the noise)\n");
    std::printf("\nCSV: %s; tarmac's images: %s\n", o.csv.c_str(), o.outDir.c_str());
    return 0;
}
