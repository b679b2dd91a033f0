#include "bench/measure.h"

#include <algorithm>

#include "gpu/owner.h"
#include "render/frame_loop.h"
#include "render/readback.h"

namespace tarmac {

Timing summarise(std::vector<double> ms) {
    Timing t;
    if (ms.empty()) return t;
    std::sort(ms.begin(), ms.end());
    auto at = [&](double f) { return ms[std::min(ms.size() - 1, size_t(f * double(ms.size() - 1) + 0.5))]; };
    t.median = at(0.5), t.q1 = at(0.25), t.q3 = at(0.75), t.min = ms.front();
    t.frames = int(ms.size());
    return t;
}

PassFigures timePasses(const Device& dev, Context& ctx, MarkingMethod method, const Camera& cam,
                       const FrameSettings& settings) {
    PassFigures f;
    FrameLoopSettings ls = hostedLoopSettings(dev, ctx, settings.size, false, false);
    TargetId target = ctx.addTarget(hostedTarget(ls, false));
    Owned<FrameLoop, destroyFrameLoop> loop(dev);
    createFrameLoop(dev, ls, *loop);
    std::vector<double> marking, ground;
    int frame = 0;
    ReadbackPresenter keep(false, [&](uint64_t, HeadlessFrame&&, const PassTimes& t) {
        if (frame++ < settings.warmup) return;
        marking.push_back(t.markingMs);
        ground.push_back(t.groundMs);
    });
    ViewDesc view = cameraViewDesc(cam, settings.size, {});
    for (int i = 0; i < settings.warmup + settings.repeats; ++i) renderFrame(*loop, keep, recordViews(ctx, target, {view}));
    finishFrames(*loop, keep);
    f.marking = summarise(marking);
    f.groundMs = summarise(ground).median;

    f.counted = method == MarkingMethod::Seed || method == MarkingMethod::Tarmac;
    if (f.counted) {
        view.collectStats = true;
        ReadbackPresenter discard(false, [](uint64_t, HeadlessFrame&&, const PassTimes&) {});
        renderFrame(*loop, discard, recordViews(ctx, target, {view}));
        finishFrames(*loop, discard);
        PassStats st = ctx.passStats(lastSlot(*loop));
        f.segmentsMean = st.pixels ? double(st.evaluated) / double(st.pixels) : 0.0;
        f.segmentsMax = st.maxEvaluatedPerPixel;
        f.listedMean = st.pixels ? double(st.listed) / double(st.pixels) : 0.0;
    }
    return f;
}

std::vector<double> renderCoverage(const Device& dev, Context& ctx, const Camera& cam, VkExtent2D size) {
    FrameLoopSettings ls = hostedLoopSettings(dev, ctx, size, true, false);
    TargetId target = ctx.addTarget(hostedTarget(ls, true));
    Owned<FrameLoop, destroyFrameLoop> loop(dev);
    createFrameLoop(dev, ls, *loop);
    std::vector<double> coverage;
    ReadbackPresenter keep(true, [&](uint64_t, HeadlessFrame&& f, const PassTimes&) {
        coverage.resize(f.samples.size());
        for (size_t i = 0; i < coverage.size(); ++i) coverage[i] = f.samples[i] / 65535.0;
    });
    renderFrame(*loop, keep, recordViews(ctx, target, {cameraViewDesc(cam, size, {}, false)}));
    finishFrames(*loop, keep);
    return coverage;
}

} // namespace tarmac
