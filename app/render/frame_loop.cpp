#include "render/frame_loop.h"

#include "gpu/vk_check.h"

namespace tarmac {

namespace {

VkDeviceSize readbackSize(VkExtent2D extent, VkFormat format) {
    return VkDeviceSize(extent.width) * extent.height * (format == kCoverageFormat ? 2 : 4);
}

void createTargets(FrameLoop& loop, VkExtent2D extent) {
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        FrameLoopSlot& s = loop.slots[i];
        s.target = createFrameTarget(*loop.dev, *loop.renderer, extent, loop.outputFormat);
        bindFrameTarget(*loop.dev, *loop.renderer, i, s.target);
        s.readback = createHostBuffer(*loop.dev, readbackSize(extent, loop.outputFormat), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    }
}

void destroyTargets(FrameLoop& loop) {
    for (FrameLoopSlot& s : loop.slots) {
        destroyBuffer(*loop.dev, s.readback);
        destroyFrameTarget(*loop.dev, s.target);
    }
}

// Hands the slot's frame to the presenter once; its fence must have been waited on.
void handBack(FrameLoop& loop, Presenter& presenter, uint32_t i) {
    FrameLoopSlot& s = loop.slots[i];
    if (!s.inFlight) return;
    s.inFlight = false; // before the presenter runs: it may throw (an unwritable PNG)
    presenter.finished(i, s, framePassTimes(*loop.dev, *loop.renderer, i));
}

} // namespace

void createFrameLoop(const Device& dev, Renderer& r, VkExtent2D extent, VkFormat outputFormat, FrameLoop& loop) {
    loop.dev = &dev;
    loop.renderer = &r;
    loop.outputFormat = outputFormat;
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT; // a slot starts out free
    for (FrameLoopSlot& s : loop.slots) {
        VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        ai.commandPool = dev.commandPool;
        ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        ai.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(dev.device, &ai, &s.commands));
        VK_CHECK(vkCreateFence(dev.device, &fi, nullptr, &s.finished));
    }
    createTargets(loop, extent);
}

void destroyFrameLoop(const Device& dev, FrameLoop& loop) {
    if (!loop.dev) return; // never created
    destroyTargets(loop);
    for (FrameLoopSlot& s : loop.slots) {
        vkDestroyFence(dev.device, s.finished, nullptr);
        if (s.commands) vkFreeCommandBuffers(dev.device, dev.commandPool, 1, &s.commands);
        s = FrameLoopSlot{};
    }
}

bool renderFrame(FrameLoop& loop, Presenter& presenter, const gpu::FrameUniforms& uniforms) {
    const Device& dev = *loop.dev;
    const uint32_t i = loop.next;
    FrameLoopSlot& s = loop.slots[i];
    VK_CHECK(vkWaitForFences(dev.device, 1, &s.finished, VK_TRUE, UINT64_MAX));
    handBack(loop, presenter, i);
    if (!presenter.acquire(i)) return false;

    VK_CHECK(vkResetCommandBuffer(s.commands, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.commands, &bi));
    recordFrame(s.commands, *loop.renderer, i, uniforms, s.target);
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
    // Reset only now: a failure above leaves the fence signalled, so nothing waits forever.
    VK_CHECK(vkResetFences(dev.device, 1, &s.finished));
    VK_CHECK(vkQueueSubmit2(dev.queue, 1, &si, s.finished));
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
        VK_CHECK(vkWaitForFences(loop.dev->device, 1, &loop.slots[i].finished, VK_TRUE, UINT64_MAX));
        handBack(loop, presenter, i);
    }
}

void resizeFrameLoop(FrameLoop& loop, Presenter& presenter, VkExtent2D extent) {
    finishFrames(loop, presenter);
    destroyTargets(loop);
    createTargets(loop, extent);
}

} // namespace tarmac
