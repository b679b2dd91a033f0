// The one function that records a frame: the marking pass into an offscreen image, left
// ready to be copied (headless) or blitted (window). Both paths call it.
#pragma once
#include <vulkan/vulkan.h>

#include "renderer.h"
#include "resources.h"

namespace tarmac {

// Writes `uniforms` into the slot (the caller ensures the slot is not in flight) and
// records the pass into `target`, leaving it in TRANSFER_SRC_OPTIMAL. The pass's GPU time
// lands in the slot's two timestamp queries.
void recordFrame(VkCommandBuffer cmd, const Renderer& r, uint32_t slot, const gpu::FrameUniforms& uniforms,
                 const Image& target);

// GPU milliseconds of the pass last recorded in `slot`, waiting for it to finish.
double framePassMilliseconds(const Device& dev, const Renderer& r, uint32_t slot);

} // namespace tarmac
