#include "bench/run.h"

#include <chrono>
#include <cstdio>
#include <string>

#include "bench/scaling.h"
#include "api/bridge.h"
#include "gpu/owner.h"

namespace tarmac {

namespace {

double msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// The method runs of one scene: a method appears once per setting (the bitmap per texel).
// With a triangles scene, the methods without fills run on it, and tarmac on both.
struct Setup {
    MarkingMethod method;
    SceneOptions options;
    bool onTriangles = false;
};
std::vector<Setup> setups(const BenchOptions& o) {
    std::vector<Setup> s;
    for (MarkingMethod m : o.methods) {
        bool paintsFills = m == MarkingMethod::Tarmac || m == MarkingMethod::Brute;
        bool onTriangles = o.triangles && !paintsFills;
        if (m != MarkingMethod::Bitmap) s.push_back({m, {m}, onTriangles});
        else
            for (double t : o.texels) s.push_back({m, SceneOptions{m, t}, onTriangles});
        if (m == MarkingMethod::Tarmac && o.triangles) s.push_back({m, {m}, true});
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
    // Every method's context at once, so that each view's frames interleave the methods.
    std::vector<std::unique_ptr<Context>> contexts;
    std::vector<Context*> ctxs;
    std::vector<MarkingMethod> methods;
    for (const Setup& s : runs) {
        contexts.push_back(methodContext(dev, s.onTriangles ? *o.triangles : ready, s.options));
        ctxs.push_back(contexts.back().get());
        methods.push_back(s.method);
    }
    std::vector<std::vector<MethodRun>> perSetup(runs.size());
    for (size_t i = 0; i < views.size(); ++i) {
        std::vector<PassFigures> passes = timeInterleaved(dev, ctxs, methods, views[i].camera, o.frames);
        for (size_t k = 0; k < runs.size(); ++k) {
            const Setup& s = runs[k];
            SceneInfo info = contexts[k]->sceneInfo();
            MethodRun r;
            r.method = methodName(s.method);
            if (s.method == MarkingMethod::Tarmac && s.onTriangles) r.method += " triangles";
            r.setting = s.method == MarkingMethod::Bitmap ? texelName(s.options.bitmapTexel) : info.setting;
            r.view = views[i].name;
            r.passes = passes[k];
            r.error = coverageError(renderCoverage(dev, *contexts[k], views[i].camera, o.errorSize), references[i]);
            r.gpuBytes = info.gpuBytes;
            r.preprocessMs = (s.onTriangles ? preparedOf(*o.triangles).prepareMs : scene.prepareMs) + info.preprocessMs;
            perSetup[k].push_back(r);
            progress(++done, total, r.method + " at " + r.view);
        }
    }
    for (auto& runsOfSetup : perSetup) res.runs.insert(res.runs.end(), runsOfSetup.begin(), runsOfSetup.end());
    contexts.clear();
    ctxs.clear();

    // Scaling: tarmac (and brute force while it is affordable) on synthetic scenes, timed
    // the same way. Preprocessing is the preparation alone (not the scene's generation),
    // memory the prepared scene's own (CPU) and its GPU buffers.
    for (const char* series : {"fixed area", "fixed density"}) {
        for (size_t n : o.segmentCounts) {
            double side = std::string(series) == "fixed area" ? kFixedAreaSide : fixedDensitySide(n);
            ReadyScene synthetic = prepareScene(wrapScene(syntheticScene(n, side)), o.grid);
            std::vector<MarkingMethod> scaled = {MarkingMethod::Tarmac};
            if (n <= o.bruteUpTo) scaled.push_back(MarkingMethod::Brute);
            std::vector<std::unique_ptr<Context>> owned;
            std::vector<Context*> scaledCtxs;
            try {
                for (MarkingMethod method : scaled) {
                    owned.push_back(methodContext(dev, synthetic, {method}));
                    scaledCtxs.push_back(owned.back().get());
                }
            } catch (const InputError& e) {
                // Over a device limit (maxStorageBufferRange at a million segments on
                // lavapipe): said in the report, and the rest of the bench goes on.
                res.notRun.push_back(std::string(series) + ", " + std::to_string(synthetic.segmentCount()) +
                                     " segments: " + e.what());
                progress(++done, total, std::string(series) + " " + std::to_string(n) + " segments (not run)");
                continue;
            }
            Camera cam = std::string(series) == "fixed area" ? scalingCamera() : fixedDensityCamera();
            std::vector<PassFigures> passes = timeInterleaved(dev, scaledCtxs, scaled, cam, o.scalingFrames);
            for (size_t k = 0; k < scaled.size(); ++k) {
                ScalingRun r;
                r.series = series;
                r.method = methodName(scaled[k]);
                r.segments = synthetic.segmentCount();
                r.side = side;
                r.size = o.scalingFrames.size;
                r.passes = passes[k];
                r.gpuBytes = owned[k]->sceneInfo().gpuBytes;
                r.preprocessMs = synthetic.prepareMs();
                r.sceneMiB = double(hostBytes(preparedOf(synthetic))) / (1024.0 * 1024.0);
                res.scaling.push_back(r);
            }
            progress(++done, total, std::string(series) + " " + std::to_string(n) + " segments");
        }
    }
    if (!o.imageSizes.empty()) {
        Camera cam = defaultCamera(scene.scene);
        std::vector<MarkingMethod> sized = {MarkingMethod::Tarmac, MarkingMethod::Empty};
        std::vector<std::unique_ptr<Context>> owned;
        std::vector<Context*> sizedCtxs;
        for (MarkingMethod method : sized) {
            owned.push_back(methodContext(dev, ready, {method}));
            sizedCtxs.push_back(owned.back().get());
        }
        for (VkExtent2D size : o.imageSizes) {
            FrameSettings frames = o.scalingFrames;
            frames.size = size;
            std::vector<PassFigures> passes = timeInterleaved(dev, sizedCtxs, sized, cam, frames);
            for (size_t k = 0; k < sized.size(); ++k) {
                ScalingRun r;
                r.series = "image size";
                r.method = methodName(sized[k]);
                r.segments = scene.segments.size();
                r.size = size;
                r.passes = passes[k];
                r.gpuBytes = owned[k]->sceneInfo().gpuBytes;
                r.preprocessMs = scene.prepareMs;
                r.sceneMiB = double(hostBytes(scene)) / (1024.0 * 1024.0);
                res.scaling.push_back(r);
            }
            progress(++done, total, "image " + std::to_string(size.width) + "x" + std::to_string(size.height));
        }
    }
    res.seconds = msSince(start) / 1000.0;
    return res;
}

} // namespace tarmac
