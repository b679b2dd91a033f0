// The one frame loop, for headless rendering and the window alike. It owns
// kFramesInFlight frame slots (command buffer, fence, offscreen target, readback buffer).
// A frame waits for its slot, hands the slot's previous frame to the presenter, records
// recordFrame and the presenter's commands, and submits; so while one frame is on the
// GPU the CPU records the next one, or writes the last one's PNG. Presenters say where a
// frame goes: read back to the host (readback.h) or to the window's swapchain.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>

#include "render/frame.h"
#include "render/renderer.h"

namespace tarmac {

struct FrameLoopSlot {
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkFence finished = VK_NULL_HANDLE; // signalled once the slot's last submission is done
    FrameTarget target;                // bound to the renderer's slot of the same index
    Buffer readback;                   // host copy of the output, when a presenter records one
    bool inFlight = false;             // submitted and not yet handed back to the presenter
    uint64_t frame = 0;                // number of the frame last submitted from this slot
};

struct SubmitSemaphores {
    VkSemaphore wait = VK_NULL_HANDLE; // waited on at waitStage before the frame's commands
    VkPipelineStageFlags2 waitStage = VK_PIPELINE_STAGE_2_NONE;
    VkSemaphore signal = VK_NULL_HANDLE; // signalled at signalStage when they are done
    VkPipelineStageFlags2 signalStage = VK_PIPELINE_STAGE_2_NONE;
};

// Where frames go. The loop calls, per frame: acquire, record, semaphores, presented;
// and finished once the GPU is done with it (oldest frame first).
class Presenter {
public:
    virtual ~Presenter() = default;
    // Before recording into `slot`; false skips the frame (the window's swapchain was out
    // of date). The slot's previous frame has been handed back by then.
    virtual bool acquire(uint32_t /*slot*/) { return true; }
    // Commands after recordFrame (which leaves the output in TRANSFER_SRC_OPTIMAL).
    virtual void record(VkCommandBuffer cmd, uint32_t slot, const FrameLoopSlot& s) = 0;
    virtual SubmitSemaphores semaphores(uint32_t /*slot*/) { return {}; }
    // Right after the submit (the window presents here).
    virtual void submitted(uint32_t /*slot*/) {}
    // The GPU finished the slot's frame: its readback buffer, if recorded, holds it.
    virtual void finished(uint32_t slot, const FrameLoopSlot& s, const PassTimes& times) = 0;
};

struct FrameLoop {
    const Device* dev = nullptr;
    Renderer* renderer = nullptr;
    VkFormat outputFormat = VK_FORMAT_UNDEFINED;
    FrameLoopSlot slots[kFramesInFlight];
    uint32_t next = 0;       // the slot the next frame uses: the oldest one
    uint64_t submitted = 0;  // frames submitted so far
};

// Slots with targets of `extent` whose output has `outputFormat`.
void createFrameLoop(const Device& dev, Renderer& r, VkExtent2D extent, VkFormat outputFormat, FrameLoop& loop);
// The GPU must be idle (Owned waits); frames still in flight are dropped, not presented.
void destroyFrameLoop(const Device& dev, FrameLoop& loop);

// One frame with `uniforms`; false when the presenter skipped it.
bool renderFrame(FrameLoop& loop, Presenter& presenter, const gpu::FrameUniforms& uniforms);
// Waits for every frame in flight and hands each to the presenter, oldest first.
void finishFrames(FrameLoop& loop, Presenter& presenter);
// New targets of `extent`, after finishing the frames in flight.
void resizeFrameLoop(FrameLoop& loop, Presenter& presenter, VkExtent2D extent);

inline VkExtent2D frameExtent(const FrameLoop& loop) { return loop.slots[0].target.extent; }
// The slot of the frame submitted last (its renderer slot holds that frame's PassStats
// once finished).
inline uint32_t lastSlot(const FrameLoop& loop) { return (loop.next + kFramesInFlight - 1) % kFramesInFlight; }

} // namespace tarmac
