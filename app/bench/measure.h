// One method on one view, as the benchmark measures it: the marking pass's GPU time from
// timestamp queries (after warm-up frames; median and quartiles of the repeats), the
// ground pass's, the segments it evaluated per pixel (a cost no machine changes), and its
// coverage error against the CPU reference at the error pass's size.
#pragma once
#include <string>
#include <vector>

#include "bench/views.h"
#include "reference/coverage_error.h"
#include "gpu/device.h"
#include "host/hosting.h"

namespace tarmac {

struct Timing {
    double median = 0, q1 = 0, q3 = 0, min = 0; // milliseconds
    int frames = 0;
};
Timing summarise(std::vector<double> ms);
// The median: the middle value, or the mean of the two middle ones (0 for none). Every
// median tarmac prints (bench, render --time, the timing tools) is this one.
double median(std::vector<double> v);

struct FrameSettings {
    VkExtent2D size{1280, 720};
    int warmup = 2, repeats = 9;
};

struct PassFigures {
    Timing marking;
    double groundMs = 0; // median
    // The shader's segment evaluations were counted (seed, tarmac; brute force evaluates
    // every segment by definition, and a second frame of it would double its cost).
    bool counted = false;
    double segmentsMean = 0; // per pixel that looked any up
    uint32_t segmentsMax = 0;
    double listedMean = 0;   // list entries read per such pixel (each a segment load)
};

// One method's frames of one view, rendered one at a time when asked, so that the bench
// can interleave methods frame by frame (the machine's load then falls on all of them
// alike). Frames go through the public API, as any host's.
class PassTimer {
public:
    PassTimer(const Device& dev, Context& ctx, MarkingMethod method, const Camera& cam, VkExtent2D size);
    ~PassTimer();
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;
    // One frame; a warm-up frame's times are not kept.
    void frame(bool timed);
    // Waits for the frames, summarises the timed ones, then counts the evaluations in a
    // frame of their own (the counters' atomics would slow the timed ones).
    PassFigures finish();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Brute force's frames take seconds: after the same warm-up as every method, it is timed
// over at most this many frames (its noise is small against its time).
constexpr int kBruteTimedFrames = 3;

// Every method of `contexts` on one view: `settings.warmup` frames each, then
// `settings.repeats` timed frames each (brute force at most kBruteTimedFrames), method
// after method within each round and the order rotated by one each round.
std::vector<PassFigures> timeInterleaved(const Device& dev, const std::vector<Context*>& contexts,
                                         const std::vector<MarkingMethod>& methods, const Camera& cam,
                                         const FrameSettings& settings);

// The context's coverage of `cam` at `size`, row-major, row 0 at the top, in [0, 1].
std::vector<double> renderCoverage(const Device& dev, Context& ctx, const Camera& cam, VkExtent2D size);

struct MethodRun {
    std::string method, setting, view;
    PassFigures passes;
    CoverageError error;
    size_t gpuBytes = 0;
    double preprocessMs = 0; // the scene's preparation plus the method's own
};

} // namespace tarmac
