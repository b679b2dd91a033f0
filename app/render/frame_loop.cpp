#include "render/frame_loop.h"

#include <stdexcept>

#include "gpu/barriers.h"
#include "gpu/vk_check.h"
#include "render/readback.h"

namespace tarmac {

namespace {

// A frame that has not finished in this long is a hung GPU, not a slow one.
constexpr uint64_t kFenceTimeoutNs = 120'000'000'000ull;

void waitFence(const Device& dev, VkFence fence) {
    VkResult r = vkWaitForFences(dev.device, 1, &fence, VK_TRUE, kFenceTimeoutNs);
    if (r == VK_TIMEOUT) throw std::runtime_error("a frame did not finish within 120 s (GPU hang)");
    VK_CHECK(r);
}

VkDeviceSize readbackSize(VkExtent2D extent, VkFormat format) {
    ReadbackLayout layout = readbackLayout(format);
    return VkDeviceSize(extent.width) * extent.height * layout.channels * layout.bytesPerChannel;
}

void createTargets(FrameLoop& loop) {
    const FrameLoopSettings& s = loop.settings;
    for (FrameLoopSlot& slot : loop.slots) {
        FrameTarget& t = slot.target;
        t.extent = s.extent;
        t.samples = s.samples;
        if (s.samples != VK_SAMPLE_COUNT_1_BIT)
            t.msaa = createColorImage(*loop.dev, s.extent, s.outputFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 1, s.samples);
        const bool split = splitsGround(s);
        t.depth = createDepthImage(*loop.dev, s.extent, s.depthFormat, s.samples,
                                   s.drape && !split ? VK_IMAGE_USAGE_SAMPLED_BIT : 0);
        if (split) t.groundDepth = createDepthImage(*loop.dev, s.extent, s.depthFormat, VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_USAGE_SAMPLED_BIT);
        if (s.drape) t.depthSampled = createDepthSampleView(*loop.dev, split ? t.groundDepth : t.depth);
        t.output = createColorImage(*loop.dev, s.extent, s.outputFormat,
                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        slot.readback = createHostBuffer(*loop.dev, readbackSize(s.extent, s.outputFormat), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    }
}

void destroyTargets(FrameLoop& loop) {
    for (FrameLoopSlot& s : loop.slots) {
        destroyBuffer(*loop.dev, s.readback);
        destroyImage(*loop.dev, s.target.output);
        vkDestroyImageView(loop.dev->device, s.target.depthSampled, loop.dev->allocator);
        s.target.depthSampled = VK_NULL_HANDLE;
        destroyImage(*loop.dev, s.target.groundDepth);
        destroyImage(*loop.dev, s.target.depth);
        destroyImage(*loop.dev, s.target.msaa);
    }
}

PassTimes passTimes(const FrameLoop& loop, uint32_t slot) {
    uint64_t ticks[kTimestampsPerSlot];
    VK_CHECK(vkGetQueryPoolResults(loop.dev->device, loop.timestamps, kTimestampsPerSlot * slot, kTimestampsPerSlot,
                                   sizeof ticks, ticks, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    double ms = loop.dev->properties.limits.timestampPeriod * 1e-6;
    return {double(ticks[1] - ticks[0]) * ms, double(ticks[2] - ticks[1]) * ms};
}

// Hands the slot's frame to the presenter once; its fence must have been waited on.
void handBack(FrameLoop& loop, Presenter& presenter, uint32_t i) {
    FrameLoopSlot& s = loop.slots[i];
    if (!s.inFlight) return;
    s.inFlight = false; // before the presenter runs: it may throw (an unwritable PNG)
    presenter.finished(i, s, passTimes(loop, i));
}

void recordFrame(VkCommandBuffer cmd, const FrameLoop& loop, uint32_t slot, const FrameRecorder& record) {
    const FrameTarget& t = loop.slots[slot].target;
    const bool msaa = t.msaa.image != VK_NULL_HANDLE;
    const uint32_t q = kTimestampsPerSlot * slot;
    const VkPipelineStageFlags2 attach = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkPipelineStageFlags2 tests =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags2 colorRW = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    const VkAccessFlags2 depthRW =
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    // With stencil (the ground's mark, where the markings drape) both aspects move together.
    const bool stencil = hasStencil(loop.settings.depthFormat);
    const VkImageAspectFlags depthAspect = VK_IMAGE_ASPECT_DEPTH_BIT | (stencil ? VK_IMAGE_ASPECT_STENCIL_BIT : 0);
    const VkImageLayout depthLayout =
        stencil ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    const bool drape = t.depthSampled != VK_NULL_HANDLE;
    // Split (draped, multisampled): the marking rendering reads groundDepth, not the
    // attachment, which stays writable for the raised geometry drawn there.
    const bool split = splitsGround(loop.settings);
    const bool readsAttachment = drape && !split;
    // A depth resolve runs at the end of the rendering: the specification puts it in the
    // colour output stage with colour writes; both stages are named here.
    const VkPipelineStageFlags2 resolveStage = attach | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags2 resolveWrite = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    record(cmd, slot, FramePhase::Begin);
    vkCmdResetQueryPool(cmd, loop.timestamps, q, kTimestampsPerSlot);
    // Last frame's copy or blit read the output; this frame overwrites every image, so
    // only execution order matters.
    const VkImage color = msaa ? t.msaa.image : t.output.image;
    transition(cmd, {{color, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | attach, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                      attach, colorRW, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                     {t.depth.image, tests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                      VK_IMAGE_LAYOUT_UNDEFINED, tests, depthRW, depthLayout, depthAspect}});
    if (msaa)
        transition(cmd, {{t.output.image, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                          attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}});
    if (split) // last frame's marking rendering sampled it
        transition(cmd, {{t.groundDepth.image, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                          VK_IMAGE_LAYOUT_UNDEFINED, resolveStage, resolveWrite, depthLayout, depthAspect}});
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, loop.timestamps, q);

    VkRenderingAttachmentInfo colorInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colorInfo.imageView = msaa ? t.msaa.view : t.output.view;
    colorInfo.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colorInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colorInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    const glm::vec4& c = loop.settings.clearColor;
    colorInfo.clearValue.color = {{c.x, c.y, c.z, c.w}};
    VkRenderingAttachmentInfo depthInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depthInfo.imageView = t.depth.view;
    depthInfo.imageLayout = depthLayout;
    depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depthInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depthInfo.clearValue.depthStencil = {loop.settings.reversedDepth ? 0.0f : 1.0f, 0}; // infinitely far
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, t.extent};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &colorInfo;
    ri.pDepthAttachment = &depthInfo;
    if (stencil) ri.pStencilAttachment = &depthInfo;
    if (split) { // the surface's depth alone, at sample 0 (a resolve every device has)
        depthInfo.resolveMode = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;
        depthInfo.resolveImageView = t.groundDepth.view;
        depthInfo.resolveImageLayout = depthLayout;
    }
    vkCmdBeginRendering(cmd, &ri);
    record(cmd, slot, FramePhase::Ground);
    vkCmdEndRendering(cmd);
    depthInfo.resolveMode = VK_RESOLVE_MODE_NONE;
    depthInfo.resolveImageView = VK_NULL_HANDLE;
    vkCmdWriteTimestamp2(cmd, attach, loop.timestamps, q + 1);

    // The marking rendering blends over the ground's colour and tests against its depth;
    // draped, it also reads that depth in its fragment shader (read-only both ways).
    // Split, the raised geometry drawn there writes it, and the resolved ground is read.
    const VkImageLayout markingDepthLayout = readsAttachment ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL : depthLayout;
    transition(cmd, {{color, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      attach, colorRW, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                     // Split, the resolve read it too, in the colour output stage.
                     {t.depth.image, tests | (split ? attach : VK_PIPELINE_STAGE_2_NONE),
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, depthLayout,
                      tests | (readsAttachment ? VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT : VK_PIPELINE_STAGE_2_NONE),
                      (readsAttachment ? VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT
                                       : depthRW),
                      markingDepthLayout, depthAspect}});
    if (split)
        transition(cmd, {{t.groundDepth.image, resolveStage, resolveWrite, depthLayout, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, depthAspect}});
    depthInfo.imageLayout = markingDepthLayout;
    colorInfo.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    if (msaa) {
        colorInfo.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        colorInfo.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        colorInfo.resolveImageView = t.output.view;
        colorInfo.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    depthInfo.storeOp = readsAttachment ? VK_ATTACHMENT_STORE_OP_NONE : VK_ATTACHMENT_STORE_OP_DONT_CARE; // NONE: no write where it is also read
    vkCmdBeginRendering(cmd, &ri);
    if (split) record(cmd, slot, FramePhase::Raised);
    record(cmd, slot, FramePhase::Markings);
    vkCmdEndRendering(cmd);
    vkCmdWriteTimestamp2(cmd, attach, loop.timestamps, q + 2);
    record(cmd, slot, FramePhase::End);
    transition(cmd, {{t.output.image, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}});
}

} // namespace

VkSampleCountFlagBits multisampleCount(const Device& dev) {
    VkSampleCountFlags both = dev.properties.limits.framebufferColorSampleCounts &
                              dev.properties.limits.framebufferDepthSampleCounts;
    return (both & VK_SAMPLE_COUNT_4_BIT) ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
}

void createFrameLoop(const Device& dev, const FrameLoopSettings& settings, FrameLoop& loop) {
    loop.dev = &dev;
    loop.settings = settings;
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT; // a slot starts out free
    for (FrameLoopSlot& s : loop.slots) {
        VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        ai.commandPool = dev.commandPool;
        ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        ai.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(dev.device, &ai, &s.commands));
        VK_CHECK(vkCreateFence(dev.device, &fi, dev.allocator, &s.finished));
    }
    VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qpi.queryCount = kTimestampsPerSlot * kFramesInFlight;
    VK_CHECK(vkCreateQueryPool(dev.device, &qpi, dev.allocator, &loop.timestamps));
    createTargets(loop);
}

void destroyFrameLoop(const Device& dev, FrameLoop& loop) {
    if (!loop.dev) return; // never created
    if (loop.faulted) vkDeviceWaitIdle(dev.device); // the error path only: see FrameLoop::faulted
    for (FrameLoopSlot& s : loop.slots)
        if (s.inFlight && s.finished) vkWaitForFences(dev.device, 1, &s.finished, VK_TRUE, kFenceTimeoutNs);
    destroyTargets(loop);
    vkDestroyQueryPool(dev.device, loop.timestamps, dev.allocator);
    for (FrameLoopSlot& s : loop.slots) {
        vkDestroyFence(dev.device, s.finished, dev.allocator);
        if (s.commands) vkFreeCommandBuffers(dev.device, dev.commandPool, 1, &s.commands);
        s = FrameLoopSlot{};
    }
    loop.dev = nullptr;
}

bool renderFrame(FrameLoop& loop, Presenter& presenter, const FrameRecorder& record) {
    const Device& dev = *loop.dev;
    const uint32_t i = loop.next;
    FrameLoopSlot& s = loop.slots[i];
    waitFence(dev, s.finished);
    handBack(loop, presenter, i);
    if (!presenter.acquire(i)) return false;

    VK_CHECK(vkResetCommandBuffer(s.commands, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.commands, &bi));
    recordFrame(s.commands, loop, i, record);
    presenter.record(s.commands, i, s);
    VK_CHECK(vkEndCommandBuffer(s.commands));

    SubmitSemaphores sem = presenter.semaphores(i);
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = sem.wait;
    wait.stageMask = sem.waitStage;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = sem.signal;
    signal.stageMask = sem.signalStage;
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = s.commands;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.waitSemaphoreInfoCount = sem.wait ? 1 : 0;
    si.pWaitSemaphoreInfos = &wait;
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    si.signalSemaphoreInfoCount = sem.signal ? 1 : 0;
    si.pSignalSemaphoreInfos = &signal;
    // A failed submit leaves the fence unsignalled; the loop's waits are bounded, so a
    // caller that goes on after the error gets a timeout, not a hang.
    VK_CHECK(vkResetFences(dev.device, 1, &s.finished));
    loop.faulted = true; // until the submit is known to have succeeded
    VK_CHECK(vkQueueSubmit2(dev.queue, 1, &si, s.finished));
    loop.faulted = false;
    s.inFlight = true;
    s.frame = loop.submitted++;
    loop.next = (i + 1) % kFramesInFlight;
    presenter.submitted(i);
    return true;
}

void finishFrames(FrameLoop& loop, Presenter& presenter) {
    for (uint32_t k = 0; k < kFramesInFlight; ++k) {
        uint32_t i = (loop.next + k) % kFramesInFlight; // oldest first
        if (!loop.slots[i].inFlight) continue;
        waitFence(*loop.dev, loop.slots[i].finished);
        handBack(loop, presenter, i);
    }
}

void resizeFrameLoop(FrameLoop& loop, Presenter& presenter, VkExtent2D extent) {
    finishFrames(loop, presenter);
    destroyTargets(loop);
    loop.settings.extent = extent;
    createTargets(loop);
}

} // namespace tarmac
