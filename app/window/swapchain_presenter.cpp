#include "window/swapchain_presenter.h"

#include <cstdio>

#include "gpu/barriers.h"
#include "gpu/vk_check.h"
#include "render/readback.h"
#include "scene/image_io.h"

namespace tarmac {

SwapchainPresenter::SwapchainPresenter(const Device& dev, const Overlay& overlay, VkExtent2D framebuffer, bool vsync)
    : dev_(dev), overlay_(overlay), vsync_(vsync) {
    try {
        createSwapchain(dev_, framebuffer, vsync_, swapchain_);
        VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        for (VkSemaphore& s : acquired_) VK_CHECK(vkCreateSemaphore(dev_.device, &si, nullptr, &s));
    } catch (...) {
        release(); // no destructor runs for a constructor that throws
        throw;
    }
}

SwapchainPresenter::~SwapchainPresenter() { release(); }

void SwapchainPresenter::release() {
    vkDeviceWaitIdle(dev_.device);
    for (VkSemaphore& s : acquired_) vkDestroySemaphore(dev_.device, s, nullptr), s = VK_NULL_HANDLE;
    destroySwapchain(dev_, swapchain_);
}

void SwapchainPresenter::recreate(VkExtent2D framebuffer) {
    VK_CHECK(vkDeviceWaitIdle(dev_.device));
    createSwapchain(dev_, framebuffer, vsync_, swapchain_);
    stale_ = false;
}

bool SwapchainPresenter::acquire(uint32_t slot) {
    VkResult r = vkAcquireNextImageKHR(dev_.device, swapchain_.swapchain, UINT64_MAX, acquired_[slot], VK_NULL_HANDLE,
                                       &image_[slot]);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        stale_ = true; // nothing was signalled: the semaphore stays free
        return false;
    }
    if (r == VK_SUBOPTIMAL_KHR) stale_ = true; // still usable: this frame goes out, then re-create
    else VK_CHECK(r);
    return true;
}

void SwapchainPresenter::record(VkCommandBuffer cmd, uint32_t slot, const FrameLoopSlot& s) {
    const FrameTarget& target = s.target;
    if (showOverlay) recordOverlay(cmd, overlay_, slot, target);
    shot_[slot] = screenshot;
    screenshot.clear();
    if (!shot_[slot].empty()) recordReadback(cmd, target, s.readback);
    VkImage image = swapchain_.images[image_[slot]];
    // The acquire semaphore is waited on at the transfer stage, before this transition.
    transition(cmd, {{image, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL}});
    VkImageBlit blit{};
    blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[1] = {int32_t(target.extent.width), int32_t(target.extent.height), 1};
    blit.dstOffsets[1] = {int32_t(swapchain_.extent.width), int32_t(swapchain_.extent.height), 1};
    vkCmdBlitImage(cmd, target.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
    // The transition to PRESENT_SRC must happen before the present semaphore is signalled:
    // its destination stage is the signal's stage, so the two chain.
    transition(cmd, {{image, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE,
                      VK_IMAGE_LAYOUT_PRESENT_SRC_KHR}});
}

SubmitSemaphores SwapchainPresenter::semaphores(uint32_t slot) {
    return {acquired_[slot], VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, swapchain_.presentReady[image_[slot]],
            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT};
}

void SwapchainPresenter::submitted(uint32_t slot) {
    VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    pi.waitSemaphoreCount = 1;
    pi.pWaitSemaphores = &swapchain_.presentReady[image_[slot]];
    pi.swapchainCount = 1;
    pi.pSwapchains = &swapchain_.swapchain;
    pi.pImageIndices = &image_[slot];
    VkResult r = vkQueuePresentKHR(dev_.queue, &pi);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) stale_ = true;
    else VK_CHECK(r);
}

void SwapchainPresenter::finished(uint32_t slot, const FrameLoopSlot& s, const PassTimes& times) {
    markingMs = times.markingMs;
    if (shot_[slot].empty()) return;
    std::string path = std::move(shot_[slot]);
    shot_[slot].clear();
    HeadlessFrame f = readbackFrame(s.readback, s.target.output);
    writePng(path, PngImage{int(f.width), int(f.height), int(f.channels), int(f.bitDepth), std::move(f.samples)});
    std::printf("screenshot: %s\n", path.c_str());
    std::fflush(stdout); // a script driving the window waits for this line
}

} // namespace tarmac
