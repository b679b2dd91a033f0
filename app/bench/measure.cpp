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

PassFigures timePasses(const Device& dev, MethodRenderer& m, const Camera& cam, const FrameSettings& settings) {
    PassFigures f;
    Owned<FrameLoop, destroyFrameLoop> loop(dev);
    createFrameLoop(dev, m.renderer, settings.size, kColorFormat, *loop);
    std::vector<double> marking, ground;
    int frame = 0;
    ReadbackPresenter keep(false, [&](uint64_t, HeadlessFrame&&, const PassTimes& t) {
        if (frame++ < settings.warmup) return;
        marking.push_back(t.markingMs);
        ground.push_back(t.groundMs);
    });
    gpu::FrameUniforms u = frameUniforms(m.renderer, cam, settings.size, gpu::kOutputColor, m.variant);
    for (int i = 0; i < settings.warmup + settings.repeats; ++i) renderFrame(*loop, keep, u);
    finishFrames(*loop, keep);
    f.marking = summarise(marking);
    f.groundMs = summarise(ground).median;

    f.counted = m.method == Method::Seed || m.method == Method::Tarmac;
    if (f.counted) {
        u.collectStats = 1;
        ReadbackPresenter discard(false, [](uint64_t, HeadlessFrame&&, const PassTimes&) {});
        renderFrame(*loop, discard, u);
        finishFrames(*loop, discard);
        gpu::PassStats st = passStats(m.renderer, lastSlot(*loop));
        f.segmentsMean = st.pixels ? double(st.evaluated) / st.pixels : 0.0;
        f.segmentsMax = st.maxPerPixel;
        f.listedMean = st.pixels ? double(st.listed) / st.pixels : 0.0;
    }
    return f;
}

std::vector<double> renderCoverage(const Device& dev, MethodRenderer& m, const Camera& cam, VkExtent2D size) {
    Owned<FrameLoop, destroyFrameLoop> loop(dev);
    createFrameLoop(dev, m.renderer, size, kCoverageFormat, *loop);
    std::vector<double> coverage;
    ReadbackPresenter keep(true, [&](uint64_t, HeadlessFrame&& f, const PassTimes&) {
        coverage.resize(f.samples.size());
        for (size_t i = 0; i < coverage.size(); ++i) coverage[i] = f.samples[i] / 65535.0;
    });
    renderFrame(*loop, keep, frameUniforms(m.renderer, cam, size, gpu::kOutputCoverage, m.variant));
    finishFrames(*loop, keep);
    return coverage;
}

} // namespace tarmac
