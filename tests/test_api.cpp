// The library's public API in process, as a host calls it, on lavapipe under the
// validation layer: what it refuses and how, and the lifetimes a host relies on (scenes
// swapped with frames in flight, a scene prepared off the frame, a context destroyed
// with frames in flight). Every test also fails on any validation error.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "example_device.h"
#include "pinned_driver.h"
#include "tarmac/tarmac.h"

namespace {

const bool kEnvironment = tarmac::test::pinLavapipeInProcess();

constexpr uint32_t kWidth = 160, kHeight = 120;

// A device of the test's own whose validation errors fail the test.
struct ApiHost : ::testing::Test {
    example::Device d;
    void SetUp() override {
        ASSERT_TRUE(kEnvironment);
        example::createDevice(d);
        ASSERT_TRUE(d.validationLoaded) << "the Khronos validation layer is not loaded: install vulkan-validationlayers";
    }
    void TearDown() override {
        EXPECT_EQ(d.validationErrors.load(), 0);
        example::destroyDevice(d);
    }
};

// A 10 m line, 1 m wide, across the view of `camera` below (both moved by `offset`).
tarmac::SceneData lineScene(double offset = 0) {
    tarmac::Polyline line;
    line.points = {{offset - 5, offset + 20}, {offset + 5, offset + 20}};
    line.style.width = 1;
    line.style.cap = tarmac::LineCap::Butt;
    return tarmac::SceneData::fromPolylines({line}, "test line");
}

tarmac::ViewDesc camera(double offset = 0) {
    tarmac::ViewDesc v;
    v.view = tarmac::lookAt({offset, offset, 10}, {offset, offset + 20, 0});
    v.projection = tarmac::perspective(40, double(kWidth) / kHeight, 0.05, true);
    v.viewport = {{0, 0}, {kWidth, kHeight}};
    return v;
}

// Frames in flight as a host runs them: per slot a command buffer, a fence and a colour
// image (premultiplied output: alpha is the markings' coverage).
struct Frames {
    example::Device& d;
    tarmac::Context& ctx;
    tarmac::TargetId target;
    uint32_t slots;
    std::vector<example::Image> images;
    std::vector<VkCommandBuffer> commands;
    std::vector<VkFence> fences;
    uint64_t frame = 0;

    Frames(example::Device& dev, tarmac::Context& c, uint32_t n) : d(dev), ctx(c), slots(n) {
        target = ctx.addTarget({VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_UNDEFINED, VK_SAMPLE_COUNT_1_BIT,
                                tarmac::OutputMode::Premultiplied});
        for (uint32_t i = 0; i < n; ++i) {
            images.push_back(example::createImage(d, kWidth, kHeight, VK_FORMAT_R8G8B8A8_UNORM,
                                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
            VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
            ai.commandPool = d.pool;
            ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
            ai.commandBufferCount = 1;
            commands.emplace_back();
            vkAllocateCommandBuffers(d.device, &ai, &commands.back());
            VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
            fences.emplace_back();
            vkCreateFence(d.device, &fi, nullptr, &fences.back());
        }
    }
    ~Frames() {
        vkWaitForFences(d.device, slots, fences.data(), VK_TRUE, 60'000'000'000ull);
        for (uint32_t i = 0; i < slots; ++i) {
            vkDestroyFence(d.device, fences[i], nullptr);
            vkFreeCommandBuffers(d.device, d.pool, 1, &commands[i]);
            example::destroyImage(d, images[i]);
        }
    }
    // Records and submits one frame; waits only for the slot's frame before it.
    // `midFrame` runs inside the rendering, after the markings were recorded.
    uint32_t render(const tarmac::ViewDesc& view, const std::function<void()>& midFrame = {}) {
        uint32_t s = uint32_t(frame++ % slots);
        vkWaitForFences(d.device, 1, &fences[s], VK_TRUE, 60'000'000'000ull);
        vkResetFences(d.device, 1, &fences[s]);
        VkCommandBuffer cmd = commands[s];
        vkResetCommandBuffer(cmd, 0);
        VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        vkBeginCommandBuffer(cmd, &bi);
        ctx.beginFrame(cmd, s);
        const auto attach = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        example::transition(cmd, images[s], VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            VK_PIPELINE_STAGE_2_COPY_BIT, 0, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        VkRenderingAttachmentInfo c{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        c.imageView = images[s].view;
        c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        c.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        c.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
        ri.renderArea = {{0, 0}, {kWidth, kHeight}};
        ri.layerCount = 1;
        ri.colorAttachmentCount = 1;
        ri.pColorAttachments = &c;
        vkCmdBeginRendering(cmd, &ri);
        ctx.recordMarkings(cmd, target, view);
        if (midFrame) midFrame();
        vkCmdEndRendering(cmd);
        ctx.endFrame(cmd);
        example::transition(cmd, images[s], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                            VK_ACCESS_2_TRANSFER_READ_BIT);
        vkEndCommandBuffer(cmd);
        VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cbi.commandBuffer = cmd;
        VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        si.commandBufferInfoCount = 1;
        si.pCommandBufferInfos = &cbi;
        EXPECT_EQ(vkQueueSubmit2(d.queue, 1, &si, fences[s]), VK_SUCCESS);
        return s;
    }
    // The frame being recorded threw at beginFrame: drop it, leaving its fence signalled.
    void abandon() {
        uint32_t s = uint32_t((frame - 1) % slots);
        vkEndCommandBuffer(commands[s]);
        VkSubmitInfo2 empty{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        vkQueueSubmit2(d.queue, 1, &empty, fences[s]);
    }
    // The slot's last frame, RGBA8.
    std::vector<uint8_t> pixels(uint32_t s) {
        vkWaitForFences(d.device, 1, &fences[s], VK_TRUE, 60'000'000'000ull);
        return example::readPixels(d, images[s]);
    }
    // The summed alpha (coverage) of the slot's last frame, in pixels.
    double ink(uint32_t s) {
        vkWaitForFences(d.device, 1, &fences[s], VK_TRUE, 60'000'000'000ull);
        std::vector<uint8_t> px = example::readPixels(d, images[s]);
        double sum = 0;
        for (size_t i = 3; i < px.size(); i += 4) sum += px[i] / 255.0;
        return sum;
    }
};

template <typename E, typename F> std::string messageOf(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

} // namespace

TEST(Api, DeviceWithoutFragmentStoresIsRefusedByName) {
    ASSERT_TRUE(kEnvironment);
    example::Device d;
    example::createDevice(d, false);
    std::string msg = messageOf<tarmac::UnsupportedError>([&] { tarmac::Context::create(example::hostDevice(d)); });
    EXPECT_NE(msg.find("fragmentStoresAndAtomics"), std::string::npos) << msg;
    tarmac::HostDevice old = example::hostDevice(d);
    old.apiVersion = VK_API_VERSION_1_2;
    msg = messageOf<tarmac::UnsupportedError>([&] { tarmac::Context::create(old); });
    EXPECT_NE(msg.find("Vulkan 1.3"), std::string::npos) << msg;
    tarmac::HostDevice unknown = example::hostDevice(d);
    unknown.enabledFeatures = nullptr;
    msg = messageOf<tarmac::InputError>([&] { tarmac::Context::create(unknown); });
    EXPECT_NE(msg.find("enabledFeatures"), std::string::npos) << msg;
    EXPECT_EQ(d.validationErrors.load(), 0);
    example::destroyDevice(d);
}

TEST_F(ApiHost, UnsupportedTargetsAreRefused) {
    auto ctx = tarmac::Context::create(example::hostDevice(d));
    // Integer formats cannot be blended into; 3 and 16 samples are not 1 to 8.
    EXPECT_THROW(ctx->addTarget({VK_FORMAT_R8G8B8A8_SINT}), tarmac::InputError);
    EXPECT_THROW(ctx->addTarget({VK_FORMAT_UNDEFINED}), tarmac::InputError);
    EXPECT_THROW(ctx->addTarget({VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, VkSampleCountFlagBits(3)}), tarmac::InputError);
    EXPECT_THROW(ctx->addTarget({VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, VK_SAMPLE_COUNT_16_BIT}), tarmac::InputError);
    EXPECT_THROW(ctx->addTarget({VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM}), tarmac::InputError);
    tarmac::TargetDesc stencilless{VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT};
    stencilless.groundStencilBits = 1; // a ground mask needs stencil bits
    EXPECT_THROW(ctx->addTarget(stencilless), tarmac::InputError);
    // What the issue names: UNORM, SRGB and half-float colour, 1 to 8 samples.
    ctx->setScene(tarmac::prepareScene(lineScene()));
    for (VkFormat f : {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R16G16B16A16_SFLOAT})
        for (VkSampleCountFlagBits s : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT})
            EXPECT_NO_THROW(ctx->addTarget({f, VK_FORMAT_D32_SFLOAT, s}));
}

TEST_F(ApiHost, BadViewsAndPolylinesAreRefused) {
    tarmac::Polyline one;
    one.points = {{0, 0}};
    EXPECT_THROW(tarmac::SceneData::fromPolylines({one}), tarmac::InputError);
    tarmac::Polyline thin;
    thin.points = {{0, 0}, {1, 0}};
    thin.style.width = 0;
    EXPECT_THROW(tarmac::SceneData::fromPolylines({thin}), tarmac::InputError);
    EXPECT_THROW(tarmac::frustum(10, -10, -5, 5), tarmac::InputError);
    auto ctx = tarmac::Context::create(example::hostDevice(d));
    ctx->setScene(tarmac::prepareScene(lineScene()));
    Frames frames(d, *ctx, 1);
    EXPECT_THROW(ctx->recordMarkings(VK_NULL_HANDLE, frames.target, camera()), tarmac::InputError); // outside a frame
    tarmac::ViewDesc ortho = camera();
    ortho.projection = {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; // orthographic
    VkCommandBuffer cmd = example::beginCommands(d);
    ctx->beginFrame(cmd, 0);
    std::string msg = messageOf<tarmac::InputError>([&] { ctx->recordMarkings(cmd, frames.target, ortho); });
    EXPECT_NE(msg.find("perspective"), std::string::npos) << msg;
    // Draping needs a target made for it (refused before the view is read).
    tarmac::ViewDesc draped = camera();
    draped.groundDepth = reinterpret_cast<VkImageView>(uintptr_t(1));
    msg = messageOf<tarmac::InputError>([&] { ctx->recordMarkings(cmd, frames.target, draped); });
    EXPECT_NE(msg.find("drape"), std::string::npos) << msg;
    draped.groundDepthPosition = {1.5f, 0.5f}; // outside the pixel
    msg = messageOf<tarmac::InputError>([&] { ctx->recordMarkings(cmd, frames.target, draped); });
    EXPECT_NE(msg.find("groundDepthPosition"), std::string::npos) << msg;
    EXPECT_THROW(tarmac::sampleZeroPosition(VK_SAMPLE_COUNT_16_BIT), tarmac::InputError);
    ctx->endFrame(cmd);
    example::endSubmitWait(d, cmd);
}

// The host's polylines render where they lie: the line across the view covers the
// pixels at its middle, and nothing far from it.
TEST_F(ApiHost, HostPolylinesRenderWhereTheyLie) {
    auto ctx = tarmac::Context::create(example::hostDevice(d));
    ctx->setScene(tarmac::prepareScene(lineScene()));
    Frames frames(d, *ctx, 1);
    uint32_t s = frames.render(camera());
    vkWaitForFences(d.device, 1, &frames.fences[s], VK_TRUE, 60'000'000'000ull);
    std::vector<uint8_t> px = example::readPixels(d, frames.images[s]);
    auto alpha = [&](uint32_t x, uint32_t y) { return px[(size_t(y) * kWidth + x) * 4 + 3]; };
    EXPECT_GT(alpha(kWidth / 2, kHeight / 2), 250); // the target point (0, 20) is on the line
    EXPECT_EQ(alpha(kWidth / 2, 5), 0);
    EXPECT_EQ(alpha(kWidth / 2, kHeight - 5), 0);
    // 1 m x 10 m seen from 22 m: a few hundred pixels of ink.
    EXPECT_GT(frames.ink(s), 100);
    EXPECT_LT(frames.ink(s), 3000);
}

// Every airport of the shared apt.dat test file (copied into tests/data) loads, prepares
// and renders in one context, as a host that switches airports does: one device, the
// pipelines built once, each scene replaced with the frame before still in flight. Seen
// from 2 km straight above the datum (the first runway's or pad's first point), each
// airport with markings shows some of them. `tarmac render` of a few of them is AptCli's.
TEST_F(ApiHost, EverySharedAptDatAirportRendersInOneContext) {
    const std::string path = TARMAC_TEST_APT_DAT;
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::vector<std::string> codes;
    for (std::string line; std::getline(in, line);) {
        std::istringstream row(line);
        std::string code, field;
        // Land airport, seaplane base, heliport: code, elevation, two unused, ICAO.
        if (!(row >> code) || (code != "1" && code != "16" && code != "17")) continue;
        for (int i = 0; i < 4; ++i) row >> field;
        codes.push_back(field);
    }
    ASSERT_EQ(codes.size(), 32u);
    auto ctx = tarmac::Context::create(example::hostDevice(d, 2));
    Frames frames(d, *ctx, 2);
    tarmac::ViewDesc above;
    above.view = tarmac::lookAt({0, 0, 2000}, {0, 0.01, 0});
    above.projection = tarmac::perspective(60, double(kWidth) / kHeight, 1, true);
    above.viewport = {{0, 0}, {kWidth, kHeight}};
    int drawn = 0;
    for (const std::string& code : codes) {
        tarmac::SceneData scene = tarmac::SceneData::load(path, code);
        ctx->setScene(tarmac::prepareScene(scene));
        uint32_t s = frames.render(above);
        // Water runways draw nothing and place no datum.
        if (scene.markingCount() == 0) continue;
        EXPECT_TRUE(scene.datum().known) << code;
        // (A 12 m helipad 2 km below covers a tenth of a pixel: some ink is all it promises.)
        EXPECT_GT(frames.ink(s), 0.0) << code;
        ++drawn;
    }
    // The other 15 have nothing tarmac draws: water, grass and dirt runways, bare pads.
    EXPECT_EQ(drawn, 17) << "airports with markings";
}

// A scene replaced before every frame while the frames before are still on the GPU:
// each replaced scene lives until the frames that used it are done (the validation
// layer reports a destroyed buffer or descriptor set in use), and each frame draws the
// scene that was current when it was recorded.
TEST_F(ApiHost, ScenesSwappedWhileFramesAreInFlight) {
    tarmac::HostDevice host = example::hostDevice(d, 2);
    auto ctx = tarmac::Context::create(host);
    tarmac::ReadyScene line = tarmac::prepareScene(lineScene());
    tarmac::Polyline far;
    far.points = {{-5, 2000}, {5, 2000}}; // beyond the view's ground
    tarmac::ReadyScene empty = tarmac::prepareScene(tarmac::SceneData::fromPolylines({far}));
    Frames frames(d, *ctx, 2);
    std::vector<uint32_t> slots;
    for (int i = 0; i < 12; ++i) {
        ctx->setScene(i % 2 ? line : empty);
        slots.push_back(frames.render(camera()));
    }
    // Frames 10 (empty) and 11 (line) are the last in their slots.
    EXPECT_EQ(frames.ink(slots[10]), 0);
    EXPECT_GT(frames.ink(slots[11]), 100);
    // Swapped in the middle of frames: the scene a frame recorded with outlives it.
    for (int i = 0; i < 8; ++i) frames.render(camera(), [&] { ctx->setScene(i % 2 ? line : empty); });
    uint32_t last = frames.render(camera());
    EXPECT_GT(frames.ink(last), 100); // the last one set mid-frame (line) is drawn from the next frame
}

// A scene made on a worker thread: frames go on meanwhile, drawing the scene before
// (here none); the new one arrives at a later beginFrame, and a worker's failure is
// rethrown there.
TEST_F(ApiHost, SceneMadeOffTheFrameArrivesWhileFramesGoOn) {
    auto ctx = tarmac::Context::create(example::hostDevice(d, 2));
    Frames frames(d, *ctx, 2);
    ctx->setSceneAsync(lineScene());
    EXPECT_TRUE(ctx->scenePending());
    auto start = std::chrono::steady_clock::now();
    uint32_t s = 0;
    int framesBefore = 0;
    while (!ctx->hasScene() && std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        s = frames.render(camera());
        if (!ctx->hasScene()) {
            EXPECT_EQ(frames.ink(s), 0) << "a frame before the scene arrived drew markings";
        }
        ++framesBefore;
    }
    ASSERT_TRUE(ctx->hasScene());
    EXPECT_GT(frames.ink(frames.render(camera())), 100);
    std::printf("%d frames rendered while the scene was prepared\n", framesBefore);

    tarmac::PrepareOptions bad;
    bad.cellSize = 0.001; // refused by the preparation, on the worker
    ctx->setSceneAsync(lineScene(), bad);
    std::string msg;
    for (int i = 0; i < 10000 && msg.empty(); ++i) {
        try {
            frames.render(camera());
        } catch (const tarmac::InputError& e) {
            msg = e.what();
            frames.abandon(); // the host drops the frame it was recording

        }
        if (msg.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_NE(msg.find("cell size"), std::string::npos) << msg;
    EXPECT_GT(frames.ink(frames.render(camera())), 100); // the scene before stays
}

// Destroying the context while its frames are in flight waits for them (at teardown,
// not in a frame): no object is destroyed in use.
TEST_F(ApiHost, ContextDestroyedWithFramesInFlight) {
    auto ctx = tarmac::Context::create(example::hostDevice(d, 2));
    ctx->setScene(tarmac::prepareScene(tarmac::SceneData::defaultAirport()));
    {
        Frames frames(d, *ctx, 2);
        frames.render(camera());
        frames.render(camera());
        ctx.reset(); // both frames may still run
    }
    EXPECT_EQ(d.validationErrors.load(), 0);
}

// The host's world may be large (a simulator's ECEF-like frame): a scene and camera 1e6 m
// from the origin render as they do at it, since tarmac works relative to the eye in
// double before anything reaches float.
TEST_F(ApiHost, WorldCoordinatesOf1e6mStayExact) {
    std::vector<std::vector<uint8_t>> images;
    for (double offset : {0.0, 1e6}) {
        auto ctx = tarmac::Context::create(example::hostDevice(d));
        ctx->setScene(tarmac::prepareScene(lineScene(offset)));
        Frames frames(d, *ctx, 1);
        uint32_t s = frames.render(camera(offset));
        vkWaitForFences(d.device, 1, &frames.fences[s], VK_TRUE, 60'000'000'000ull);
        images.push_back(example::readPixels(d, frames.images[s]));
    }
    int worst = 0;
    size_t ink = 0;
    for (size_t i = 3; i < images[0].size(); i += 4) {
        worst = std::max(worst, std::abs(int(images[0][i]) - int(images[1][i])));
        ink += images[0][i] > 0;
    }
    EXPECT_GT(ink, 100u);
    EXPECT_LE(worst, 1) << "alpha differs by up to " << worst << "/255 at 1e6 m";
}

// A host with a loader of its own: tarmac gets every function through the host's
// vkGetInstanceProcAddr. The host's hook wraps vkCmdDraw to count what tarmac records.
namespace {
std::atomic<int> hookedLookups{0}, hookedDraws{0};
PFN_vkCmdDraw realCmdDraw = nullptr;
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr;
VKAPI_ATTR void VKAPI_CALL countingCmdDraw(VkCommandBuffer cmd, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    ++hookedDraws;
    realCmdDraw(cmd, a, b, c, d);
}
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL hostGetDeviceProcAddr(VkDevice device, const char* name) {
    ++hookedLookups;
    PFN_vkVoidFunction f = realGetDeviceProcAddr(device, name);
    if (std::strcmp(name, "vkCmdDraw") == 0) {
        realCmdDraw = reinterpret_cast<PFN_vkCmdDraw>(f);
        return reinterpret_cast<PFN_vkVoidFunction>(&countingCmdDraw);
    }
    return f;
}
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL hostGetInstanceProcAddr(VkInstance instance, const char* name) {
    ++hookedLookups;
    PFN_vkVoidFunction f = vkGetInstanceProcAddr(instance, name);
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        realGetDeviceProcAddr = reinterpret_cast<PFN_vkGetDeviceProcAddr>(f);
        return reinterpret_cast<PFN_vkVoidFunction>(&hostGetDeviceProcAddr);
    }
    return f;
}
} // namespace

TEST_F(ApiHost, HostsOwnLoaderIsUsedForEveryCall) {
    tarmac::HostDevice host = example::hostDevice(d);
    host.getInstanceProcAddr = &hostGetInstanceProcAddr;
    auto ctx = tarmac::Context::create(host);
    EXPECT_GT(hookedLookups.load(), 50); // every function tarmac uses, looked up through the host
    ctx->setScene(tarmac::prepareScene(lineScene()));
    Frames frames(d, *ctx, 1);
    int before = hookedDraws.load();
    uint32_t s = frames.render(camera());
    // The marking pass's two draws: the screen tiles the line may reach, and the rest (the sky).
    EXPECT_EQ(hookedDraws.load() - before, 2);
    EXPECT_GT(frames.ink(s), 100);
    // Back to the linked loader for the contexts after this one on the same device.
    tarmac::Context::create(example::hostDevice(d));
}

// Without largePoints whole screen tiles are drawn as two triangles (with it, as points,
// which ScreenTiles.* compare on lavapipe): the image is still the whole pass's.
TEST(Api, ScreenTilesAsTrianglesChangeNoPixel) {
    ASSERT_TRUE(kEnvironment);
    example::Device d;
    example::createDevice(d, true, false);
    ASSERT_TRUE(d.validationLoaded);
    {
        auto ctx = tarmac::Context::create(example::hostDevice(d));
        ctx->setScene(tarmac::prepareScene(lineScene()));
        Frames frames(d, *ctx, 1);
        for (tarmac::ViewDesc view : {camera(), [] {
                 tarmac::ViewDesc high = camera();
                 high.view = tarmac::lookAt({0, 0, 40}, {0, 20, 0});
                 return high;
             }()}) {
            uint32_t slot = frames.render(view);
            tarmac::PassStats st = ctx->passStats(slot);
            EXPECT_EQ(st.tiles, 10u * 8u); // 160x120: the last row cut to 8 pixels
            EXPECT_GT(st.tilesReached, 0u);
            EXPECT_LT(st.tilesReached, st.tiles); // some were skipped
            std::vector<uint8_t> skipped = frames.pixels(slot);
            view.skipEmptyTiles = false;
            slot = frames.render(view);
            std::vector<uint8_t> whole = frames.pixels(slot);
            EXPECT_EQ(skipped, whole);
            EXPECT_GT(frames.ink(slot), 100);
        }
    }
    EXPECT_EQ(d.validationErrors.load(), 0);
    example::destroyDevice(d);
}

TEST(Api, VersionMatchesTheHeader) { EXPECT_STREQ(tarmac::version(), TARMAC_VERSION_STRING); }
