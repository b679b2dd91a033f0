// The marking pass on buffers that lie: a prepared scene corrupted after the CPU's check
// (list counts of 2^31, ids past every buffer, split heads and probe limits out of
// range) still renders in bounded time, under the validation layer, with nothing drawn
// from what is not there. The shaders bound every index they read themselves; without
// that, these frames loop for hours or read past their buffers.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>

#include "airport/default_airport.h"
#include "api/bridge.h"
#include "gpu/owner.h"
#include "gpu/session.h"
#include "host/hosting.h"
#include "pinned_driver.h"
#include "render/readback.h"

using namespace tarmac;

namespace {

const bool kEnvironment = test::pinLavapipeInProcess();

constexpr uint32_t kWidth = 160, kHeight = 90;

struct Frame {
    std::vector<uint16_t> coverage; // one 16-bit value per pixel
    double seconds = 0;
};

// The scene as the CPU prepared it, changed by `corrupt`, rendered once as coverage
// from the default camera, in process, on the command line's own device.
Frame render(MarkingMethod method, const std::function<void(PreparedScene&)>& corrupt) {
    static const ReadyScene clean = prepareScene(wrapScene(defaultAirport()));
    auto impl = std::make_shared<ReadyScene::Impl>(*clean.impl);
    if (corrupt) corrupt(impl->prepared);
    ReadyScene ready;
    ready.impl = impl;
    Frame out;
    Session session;
    EXPECT_TRUE(session.dev.validationActive) << "the Khronos validation layer is not loaded";
    std::unique_ptr<Context> ctx = createHostedContext(session.dev);
    SceneOptions options;
    options.method = method;
    ctx->setScene(ready, options);
    VkExtent2D extent{kWidth, kHeight};
    FrameLoopSettings settings = hostedLoopSettings(session.dev, *ctx, extent, HostedOutput::Coverage, false);
    TargetId target = ctx->addTarget(hostedTarget(settings, HostedOutput::Coverage));
    {
        Owned<FrameLoop, destroyFrameLoop> loop(session.dev);
        createFrameLoop(session.dev, settings, *loop);
        ReadbackPresenter keep([&](uint64_t, HeadlessFrame&& f, const PassTimes&) { out.coverage = f.samples; });
        Camera cam = defaultCamera(impl->prepared.scene);
        ViewDesc view = cameraViewDesc(cam, extent, {}, false);
        // The CPU's screen-tile listing reads the changed buffers too, and must come
        // through; but it drops ids past the buffers itself, so what is measured is a
        // frame without it: the shader's own guards on every pixel.
        renderFrame(*loop, keep, recordViews(*ctx, target, *loop, {view}));
        finishFrames(*loop, keep);
        view.skipEmptyTiles = false;
        auto start = std::chrono::steady_clock::now();
        renderFrame(*loop, keep, recordViews(*ctx, target, *loop, {view}));
        finishFrames(*loop, keep);
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    ctx.reset();
    EXPECT_EQ(session.dev.validation->errors.load(), 0);
    return out;
}

size_t inked(const Frame& f) {
    size_t n = 0;
    for (uint16_t v : f.coverage) n += v > 0;
    return n;
}

// Every cell list head of every level (leaves and split children alike), with `change`.
void everyList(PreparedScene& p, const std::function<void(std::vector<uint32_t>&, size_t at)>& change) {
    for (const gpu::GridLevel& l : p.gpuLevels)
        for (size_t slot = 0; slot <= l.hashMask; ++slot) {
            glm::uvec2 e = p.grid.table[l.tableOffset + slot];
            if (e.x == gpu::kEmptyCellKey) continue;
            uint32_t head = p.grid.lists[e.y];
            if (head < gpu::kCellSplit) {
                change(p.grid.lists, e.y);
                continue;
            }
            size_t n = size_t(1) << (head & 0xFu);
            for (size_t c = 0; c < n * n; ++c) change(p.grid.lists, e.y + p.grid.lists[e.y + 1 + c]);
        }
    change(p.grid.lists, p.grid.coarsestList);
    change(p.grid.lists, p.grid.sceneList);
}

} // namespace

TEST(HostileBuffers, TheCleanSceneDrawsMarkings) {
    ASSERT_TRUE(kEnvironment);
    Frame f = render(MarkingMethod::Tarmac, nullptr);
    EXPECT_GT(inked(f), 300u); // 574 at 160x90: what the corrupted frames below are compared with
}

TEST(HostileBuffers, CountsOf2To31AreBoundedByTheLongestList) {
    Frame clean = render(MarkingMethod::Tarmac, nullptr);
    Frame f = render(MarkingMethod::Tarmac, [](PreparedScene& p) {
        everyList(p, [](std::vector<uint32_t>& lists, size_t at) { lists[at] = 0x7FFFFFFFu; });
    });
    // Bounded: each lookup reads at most the longest real list (the clean frame's worst
    // pixel), not 2^31 entries; well inside the frame loop's fence timeout.
    EXPECT_LT(f.seconds, 20 * clean.seconds + 10) << "clean frame " << clean.seconds << " s";
    EXPECT_EQ(f.coverage.size(), clean.coverage.size());
}

TEST(HostileBuffers, IdsPastTheSegmentsDrawNothing) {
    Frame f = render(MarkingMethod::Tarmac, [](PreparedScene& p) {
        uint32_t past = uint32_t(p.gpuSegments.size());
        everyList(p, [past](std::vector<uint32_t>& lists, size_t at) {
            for (uint32_t i = 0; i < lists[at]; ++i) lists[at + 1 + i] = past + i;
        });
    });
    EXPECT_EQ(inked(f), 0u);
}

TEST(HostileBuffers, MarkingIdsPastTheMarkingsDrawNothing) {
    Frame f = render(MarkingMethod::Tarmac, [](PreparedScene& p) {
        for (gpu::Segment& s : p.gpuSegments) s.marking = 0xFFFFFFF0u;
    });
    EXPECT_EQ(inked(f), 0u);
}

TEST(HostileBuffers, TablesAndSplitsOutOfRangeDrawNothing) {
    // Every list head past the lists, probe limits past the tables.
    Frame heads = render(MarkingMethod::Tarmac, [](PreparedScene& p) {
        for (glm::uvec2& e : p.grid.table)
            if (e.x != gpu::kEmptyCellKey) e.y = 0xFFFFFFF0u;
        for (gpu::GridLevel& l : p.gpuLevels) l.maxProbe = 0xFFFFFFFFu;
        p.grid.coarsestList = 0xFFFFFFF0u;
    });
    EXPECT_EQ(inked(heads), 0u);
    // Every cell split into 2^15 x 2^15 children (past kMaxSplitLog2).
    Frame splits = render(MarkingMethod::Tarmac, [](PreparedScene& p) {
        for (const gpu::GridLevel& l : p.gpuLevels)
            for (size_t slot = 0; slot <= l.hashMask; ++slot) {
                glm::uvec2 e = p.grid.table[l.tableOffset + slot];
                if (e.x != gpu::kEmptyCellKey) p.grid.lists[e.y] = gpu::kCellSplit | 0xFu;
            }
        p.grid.coarsestList = 0xFFFFFFF0u;
    });
    EXPECT_EQ(inked(splits), 0u);
    // Every level's table past the cell table.
    Frame tables = render(MarkingMethod::Tarmac, [](PreparedScene& p) {
        for (gpu::GridLevel& l : p.gpuLevels) l.tableOffset = 0xFFFFFF00u;
        p.grid.coarsestList = 0xFFFFFFF0u;
    });
    EXPECT_EQ(inked(tables), 0u);
}

TEST(HostileBuffers, BruteForceCountIsBoundedByTheSegments) {
    Frame clean = render(MarkingMethod::Brute, nullptr);
    Frame f = render(MarkingMethod::Brute, [](PreparedScene& p) { p.grid.lists[p.grid.sceneList] = 0x7FFFFFFFu; });
    EXPECT_GT(inked(clean), 300u);
    EXPECT_LT(f.seconds, 20 * clean.seconds + 10) << "clean frame " << clean.seconds << " s";
}
