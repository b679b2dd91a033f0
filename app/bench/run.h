// `tarmac bench`: every method on the same views, frames and device in one run, then
// the scaling runs (synthetic scenes growing in segments, images growing in pixels).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "bench/measure.h"
#include "marking/prepared_scene.h"
#include "reference/reference.h"

namespace tarmac {

struct BenchOptions {
    FrameSettings frames;                 // the views' timed frames
    VkExtent2D errorSize{320, 180};       // the error pass (the reference costs per pixel)
    std::vector<MarkingMethod> methods{std::begin(kAllMarkingMethods), std::end(kAllMarkingMethods)};
    std::vector<double> texels{0.1, 0.2, 0.5}; // one bitmap run per texel size, metres (5 cm needs ~1.7 GiB)
    ReferenceOptions reference;
    // Scaling runs; none when `segmentCounts` and `imageSizes` are empty.
    std::vector<size_t> segmentCounts;
    std::vector<VkExtent2D> imageSizes;
    FrameSettings scalingFrames{{320, 180}, 1, 5};
    size_t bruteUpTo = 10000; // brute force's cost grows with the scene: only this far
    PrepareOptions grid;      // the synthetic scenes' grids
    // The same scene with its pavement as ground triangles instead of filled regions (the
    // built-in airport's, as before 0.3), or none: the methods that paint no fills (seed,
    // bitmap, empty) run on it, so that their frames hold the pavement too, and tarmac
    // runs on it once more ("tarmac triangles"), the frame the fills are measured against.
    const ReadyScene* triangles = nullptr;
};

struct ScalingRun {
    std::string series; // "fixed area", "fixed density", "image size"
    std::string method;
    size_t segments = 0;
    double side = 0; // metres: the synthetic square
    VkExtent2D size{};
    PassFigures passes;
    size_t gpuBytes = 0;
    double preprocessMs = 0; // the preparation alone (PreparedScene::prepareMs)
    double sceneMiB = 0;     // the prepared scene's own CPU memory (hostBytes), beside gpuBytes
};

struct BenchResults {
    std::string device;
    VkExtent2D size{}, errorSize{};
    std::vector<MethodRun> runs;
    std::vector<ScalingRun> scaling;
    std::vector<std::string> notRun; // scaling scenes the device cannot hold, with the reason
    double seconds = 0;
};

// `progress` is told each finished step: (done, total, what).
BenchResults runBench(const Device& dev, const ReadyScene& scene, const BenchOptions& options,
                      const std::function<void(int, int, const std::string&)>& progress);

} // namespace tarmac
