#include "bench/run.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "bench/scaling.h"
#include "api/bridge.h"
#include "gpu/owner.h"

namespace tarmac {

namespace {

double peakRssMiB() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0; // kB
    return 0;
}

double msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// The method runs of one scene: a method appears once per setting (the bitmap per texel).
struct Setup {
    MarkingMethod method;
    SceneOptions options;
};
std::vector<Setup> setups(const BenchOptions& o) {
    std::vector<Setup> s;
    for (MarkingMethod m : o.methods) {
        if (m != MarkingMethod::Bitmap) s.push_back({m, {m}});
        else
            for (double t : o.texels) s.push_back({m, SceneOptions{m, t}});
    }
    return s;
}

// A context of the bench's own device with the scene set up for one method.
std::unique_ptr<Context> methodContext(const Device& dev, const ReadyScene& scene, const SceneOptions& options) {
    std::unique_ptr<Context> ctx = createHostedContext(dev);
    ctx->setScene(scene, options);
    return ctx;
}

std::string texelName(double metres) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g cm", metres * 100);
    return buf;
}

} // namespace

BenchResults runBench(const Device& dev, const ReadyScene& ready, const BenchOptions& o,
                      const std::function<void(int, int, const std::string&)>& progress) {
    const PreparedScene& scene = preparedOf(ready);
    auto start = std::chrono::steady_clock::now();
    BenchResults res;
    res.device = dev.properties.deviceName;
    res.size = o.frames.size;
    res.errorSize = o.errorSize;
    std::vector<BenchView> views = benchViews(scene.scene);
    std::vector<Setup> runs = setups(o);
    size_t scalingSteps = 2 * o.segmentCounts.size() + o.imageSizes.size();
    int total = int(views.size() * (1 + runs.size()) + scalingSteps), done = 0;

    // The reference once per view, shared by every method.
    std::vector<std::vector<double>> references;
    for (const BenchView& v : views) {
        references.push_back(referenceCoverage(scene.segments, scene.scene, v.camera, int(o.errorSize.width),
                                               int(o.errorSize.height), o.reference));
        progress(++done, total, "reference at " + v.name);
    }
    for (const Setup& s : runs) {
        std::unique_ptr<Context> m = methodContext(dev, ready, s.options);
        SceneInfo info = m->sceneInfo();
        for (size_t i = 0; i < views.size(); ++i) {
            MethodRun r;
            r.method = methodName(s.method);
            r.setting = s.method == MarkingMethod::Bitmap ? texelName(s.options.bitmapTexel) : info.setting;
            r.view = views[i].name;
            FrameSettings frames = o.frames;
            if (s.method == MarkingMethod::Brute) frames.warmup = 0, frames.repeats = 1; // seconds a frame: noise is small
            r.passes = timePasses(dev, *m, s.method, views[i].camera, frames);
            r.error = coverageError(renderCoverage(dev, *m, views[i].camera, o.errorSize), references[i]);
            r.gpuBytes = info.gpuBytes;
            r.preprocessMs = scene.prepareMs + info.preprocessMs;
            res.runs.push_back(r);
            progress(++done, total, r.method + " at " + r.view);
        }
    }

    // Scaling: tarmac (and brute force while it is affordable) on synthetic scenes.
    for (const char* series : {"fixed area", "fixed density"}) {
        for (size_t n : o.segmentCounts) {
            double side = std::string(series) == "fixed area" ? kFixedAreaSide : fixedDensitySide(n);
            auto prepStart = std::chrono::steady_clock::now();
            ReadyScene synthetic = prepareScene(wrapScene(syntheticScene(n, side)), o.grid);
            double prepMs = msSince(prepStart);
            for (MarkingMethod method : {MarkingMethod::Tarmac, MarkingMethod::Brute}) {
                if (method == MarkingMethod::Brute && n > o.bruteUpTo) continue;
                std::unique_ptr<Context> m = methodContext(dev, synthetic, {method});
                ScalingRun r;
                r.series = series;
                r.method = methodName(method);
                r.segments = synthetic.segmentCount();
                r.side = side;
                r.size = o.scalingFrames.size;
                FrameSettings frames = o.scalingFrames;
                if (method == MarkingMethod::Brute) frames.warmup = 0, frames.repeats = 1; // seconds a frame
                r.passes = timePasses(dev, *m, method,
                                      std::string(series) == "fixed area" ? scalingCamera() : fixedDensityCamera(), frames);
                r.gpuBytes = m->sceneInfo().gpuBytes;
                r.preprocessMs = prepMs;
                r.peakRssMiB = peakRssMiB();
                res.scaling.push_back(r);
            }
            progress(++done, total, std::string(series) + " " + std::to_string(n) + " segments");
        }
    }
    if (!o.imageSizes.empty()) {
        Camera cam = defaultCamera(scene.scene);
        for (VkExtent2D size : o.imageSizes) {
            for (MarkingMethod method : {MarkingMethod::Tarmac, MarkingMethod::Empty}) {
                std::unique_ptr<Context> m = methodContext(dev, ready, {method});
                ScalingRun r;
                r.series = "image size";
                r.method = methodName(method);
                r.segments = scene.segments.size();
                r.size = size;
                FrameSettings frames = o.scalingFrames;
                frames.size = size;
                r.passes = timePasses(dev, *m, method, cam, frames);
                r.gpuBytes = m->sceneInfo().gpuBytes;
                r.preprocessMs = scene.prepareMs;
                r.peakRssMiB = peakRssMiB();
                res.scaling.push_back(r);
            }
            progress(++done, total, "image " + std::to_string(size.width) + "x" + std::to_string(size.height));
        }
    }
    res.seconds = msSince(start) / 1000.0;
    return res;
}

} // namespace tarmac
