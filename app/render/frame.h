// The one function that records a frame: the ground pass (background, pavement, raised
// geometry; multisampled and resolved), then the marking pass into the target's output,
// left ready to be copied (headless) or blitted (window). Both paths call it.
#pragma once
#include <vulkan/vulkan.h>

#include "render/renderer.h"

namespace tarmac {

// Writes `uniforms` into the slot (the caller ensures the slot is not in flight and that
// `target` is bound to it) and records the frame, leaving the target's output in
// TRANSFER_SRC_OPTIMAL. GPU times land in the slot's timestamp queries.
void recordFrame(VkCommandBuffer cmd, const Renderer& r, uint32_t slot, const gpu::FrameUniforms& uniforms,
                 const FrameTarget& target);

struct PassTimes {
    double groundMs, markingMs;
};
// GPU times of the passes last recorded in `slot`, waiting for them to finish.
PassTimes framePassTimes(const Device& dev, const Renderer& r, uint32_t slot);

} // namespace tarmac
