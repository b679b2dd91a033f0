#include "bench/measure.h"

#include <algorithm>
#include <deque>
#include <memory>

#include "gpu/owner.h"
#include "render/frame_loop.h"
#include "render/readback.h"
#include "scene/image_io.h"

namespace tarmac {

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Timing summarise(std::vector<double> ms) {
    Timing t;
    if (ms.empty()) return t;
    std::sort(ms.begin(), ms.end());
    // Quartiles by nearest rank; the median is the true one (the two middle values' mean).
    auto at = [&](double f) { return ms[std::min(ms.size() - 1, size_t(f * double(ms.size() - 1) + 0.5))]; };
    t.median = median(ms), t.q1 = at(0.25), t.q3 = at(0.75), t.min = ms.front();
    t.frames = int(ms.size());
    return t;
}

struct PassTimer::Impl {
    const Device& dev;
    Context& ctx;
    MarkingMethod method;
    ViewDesc view;
    TargetId target = 0;
    Owned<FrameLoop, destroyFrameLoop> loop;
    std::deque<bool> timedInFlight; // frames are read back in the order they were rendered
    std::vector<double> marking, ground;
    ReadbackPresenter keep;

    Impl(const Device& d, Context& c, MarkingMethod m, const Camera& cam, VkExtent2D size)
        : dev(d), ctx(c), method(m), view(cameraViewDesc(cam, size, {})), loop(d),
          keep([this](uint64_t, HeadlessFrame&&, const PassTimes& t) {
              bool timed = timedInFlight.front();
              timedInFlight.pop_front();
              if (!timed) return;
              marking.push_back(t.markingMs);
              ground.push_back(t.groundMs);
          }) {
        FrameLoopSettings ls = hostedLoopSettings(dev, ctx, size, HostedOutput::Colour, false);
        target = ctx.addTarget(hostedTarget(ls, HostedOutput::Colour));
        createFrameLoop(dev, ls, *loop);
    }
};

PassTimer::PassTimer(const Device& dev, Context& ctx, MarkingMethod method, const Camera& cam, VkExtent2D size)
    : impl_(std::make_unique<Impl>(dev, ctx, method, cam, size)) {}
PassTimer::~PassTimer() = default;

void PassTimer::frame(bool timed) {
    Impl& m = *impl_;
    m.timedInFlight.push_back(timed);
    renderFrame(*m.loop, m.keep, recordViews(m.ctx, m.target, *m.loop, {m.view}));
}

PassFigures PassTimer::finish() {
    Impl& m = *impl_;
    finishFrames(*m.loop, m.keep);
    PassFigures f;
    f.marking = summarise(m.marking);
    f.groundMs = summarise(m.ground).median;
    f.counted = m.method == MarkingMethod::Seed || m.method == MarkingMethod::Tarmac;
    if (f.counted) {
        ViewDesc view = m.view;
        view.collectStats = true;
        ReadbackPresenter discard([](uint64_t, HeadlessFrame&&, const PassTimes&) {});
        renderFrame(*m.loop, discard, recordViews(m.ctx, m.target, *m.loop, {view}));
        finishFrames(*m.loop, discard);
        PassStats st = m.ctx.passStats(lastSlot(*m.loop));
        f.segmentsMean = st.pixels ? double(st.evaluated) / double(st.pixels) : 0.0;
        f.segmentsMax = st.maxEvaluatedPerPixel;
        f.listedMean = st.pixels ? double(st.listed) / double(st.pixels) : 0.0;
    }
    return f;
}

std::vector<PassFigures> timeInterleaved(const Device& dev, const std::vector<Context*>& contexts,
                                         const std::vector<MarkingMethod>& methods, const Camera& cam,
                                         const FrameSettings& settings) {
    std::vector<std::unique_ptr<PassTimer>> timers;
    for (size_t i = 0; i < contexts.size(); ++i)
        timers.push_back(std::make_unique<PassTimer>(dev, *contexts[i], methods[i], cam, settings.size));
    for (int w = 0; w < settings.warmup; ++w)
        for (auto& t : timers) t->frame(false);
    for (int round = 0; round < settings.repeats; ++round)
        for (size_t k = 0; k < timers.size(); ++k) {
            size_t i = (k + size_t(round)) % timers.size();
            if (methods[i] == MarkingMethod::Brute && round >= kBruteTimedFrames) continue;
            timers[i]->frame(true);
        }
    std::vector<PassFigures> out;
    for (auto& t : timers) out.push_back(t->finish());
    return out;
}

std::vector<double> renderCoverage(const Device& dev, Context& ctx, const Camera& cam, VkExtent2D size) {
    FrameLoopSettings ls = hostedLoopSettings(dev, ctx, size, HostedOutput::Coverage, false);
    TargetId target = ctx.addTarget(hostedTarget(ls, HostedOutput::Coverage));
    Owned<FrameLoop, destroyFrameLoop> loop(dev);
    createFrameLoop(dev, ls, *loop);
    std::vector<double> coverage;
    ReadbackPresenter keep([&](uint64_t, HeadlessFrame&& f, const PassTimes&) {
        coverage = coverageOf(f.samples);
    });
    renderFrame(*loop, keep, recordViews(ctx, target, *loop, {cameraViewDesc(cam, size, {}, false)}));
    finishFrames(*loop, keep);
    return coverage;
}

} // namespace tarmac
