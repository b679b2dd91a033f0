#include "bench/run.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "bench/scaling.h"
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
    Method method;
    MethodOptions options;
};
std::vector<Setup> setups(const BenchOptions& o) {
    std::vector<Setup> s;
    for (Method m : o.methods) {
        if (m != Method::Bitmap) s.push_back({m, {}});
        else
            for (double t : o.texels) s.push_back({m, MethodOptions{t}});
    }
    return s;
}

std::string texelName(double metres) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g cm", metres * 100);
    return buf;
}

} // namespace

BenchResults runBench(const Device& dev, const PreparedScene& scene, const BenchOptions& o,
                      const std::function<void(int, int, const std::string&)>& progress) {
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
        Owned<MethodRenderer, destroyMethodRenderer> m(dev);
        createMethodRenderer(dev, scene, s.method, s.options, *m);
        for (size_t i = 0; i < views.size(); ++i) {
            MethodRun r;
            r.method = methodName(s.method);
            r.setting = s.method == Method::Bitmap ? texelName(s.options.texelSize) : m->setting;
            r.view = views[i].name;
            FrameSettings frames = o.frames;
            if (s.method == Method::Brute) frames.warmup = 0, frames.repeats = 1; // seconds a frame: noise is small
            r.passes = timePasses(dev, *m, views[i].camera, frames);
            r.error = coverageError(renderCoverage(dev, *m, views[i].camera, o.errorSize), references[i]);
            r.gpuBytes = m->gpuBytes;
            r.preprocessMs = scene.prepareMs + m->preprocessMs;
            res.runs.push_back(r);
            progress(++done, total, r.method + " at " + r.view);
        }
    }

    // Scaling: tarmac (and brute force while it is affordable) on synthetic scenes.
    for (const char* series : {"fixed area", "fixed density"}) {
        for (size_t n : o.segmentCounts) {
            double side = std::string(series) == "fixed area" ? kFixedAreaSide : fixedDensitySide(n);
            auto prepStart = std::chrono::steady_clock::now();
            PreparedScene synthetic = prepareScene(syntheticScene(n, side), o.grid);
            double prepMs = msSince(prepStart);
            for (Method method : {Method::Tarmac, Method::Brute}) {
                if (method == Method::Brute && n > o.bruteUpTo) continue;
                Owned<MethodRenderer, destroyMethodRenderer> m(dev);
                createMethodRenderer(dev, synthetic, method, {}, *m);
                ScalingRun r;
                r.series = series;
                r.method = methodName(method);
                r.segments = synthetic.segments.size();
                r.side = side;
                r.size = o.scalingFrames.size;
                FrameSettings frames = o.scalingFrames;
                if (method == Method::Brute) frames.warmup = 0, frames.repeats = 1; // seconds a frame
                r.passes = timePasses(dev, *m, std::string(series) == "fixed area" ? scalingCamera() : fixedDensityCamera(), frames);
                r.gpuBytes = m->gpuBytes;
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
            for (Method method : {Method::Tarmac, Method::Empty}) {
                Owned<MethodRenderer, destroyMethodRenderer> m(dev);
                createMethodRenderer(dev, scene, method, {}, *m);
                ScalingRun r;
                r.series = "image size";
                r.method = methodName(method);
                r.segments = scene.segments.size();
                r.size = size;
                FrameSettings frames = o.scalingFrames;
                frames.size = size;
                r.passes = timePasses(dev, *m, cam, frames);
                r.gpuBytes = m->gpuBytes;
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
