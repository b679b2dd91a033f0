// The window's presenter for the frame loop: draws the help overlay over the frame's
// output when shown, blits the output to an acquired swapchain image and presents it.
// Screenshots read the same output back. Owns the swapchain and one acquire semaphore
// per frame slot (a slot's semaphore is free again once the slot's fence has signalled).
#pragma once
#include <string>

#include "render/frame_loop.h"
#include "window/overlay.h"
#include "window/swapchain.h"

namespace tarmac {

class SwapchainPresenter : public Presenter {
public:
    // A swapchain for a framebuffer of `framebuffer` pixels (the surface may decide).
    SwapchainPresenter(const Device& dev, const Overlay& overlay, VkExtent2D framebuffer, bool vsync);
    ~SwapchainPresenter() override; // waits for the GPU
    SwapchainPresenter(const SwapchainPresenter&) = delete;
    SwapchainPresenter& operator=(const SwapchainPresenter&) = delete;

    bool acquire(uint32_t slot) override;
    void record(VkCommandBuffer cmd, uint32_t slot, const FrameLoopSlot& s) override;
    SubmitSemaphores semaphores(uint32_t slot) override;
    void submitted(uint32_t slot) override;
    void finished(uint32_t slot, const FrameLoopSlot& s, const PassTimes& times) override;

    // Out of date, suboptimal or resized: re-create (after the frames in flight finished)
    // before the next frame.
    bool needsRecreate() const { return stale_; }
    void markResized() { stale_ = true; }
    void recreate(VkExtent2D framebuffer);
    VkExtent2D extent() const { return swapchain_.extent; }

    bool showOverlay = false;
    std::string screenshot; // the next frame is also written here as PNG
    double markingMs = 0;   // GPU time of the last finished frame's marking pass

private:
    void release();
    const Device& dev_;
    const Overlay& overlay_;
    bool vsync_;
    Swapchain swapchain_;
    VkSemaphore acquired_[kFramesInFlight]{};
    uint32_t image_[kFramesInFlight]{};  // the swapchain image each slot's frame goes to
    std::string shot_[kFramesInFlight];  // where each slot's frame is written, if anywhere
    bool stale_ = false;
};

} // namespace tarmac
