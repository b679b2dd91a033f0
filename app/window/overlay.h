// The window's text overlay (help and status), drawn over the offscreen output after the
// frame so screenshots and headless renders stay comparable with it hidden.
#pragma once
#include <vulkan/vulkan.h>

#include <string>

#include "render/frame_loop.h"
#include "gpu/resources.h"

namespace tarmac {

struct Overlay {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    Buffer vertices[kFramesInFlight]; // host-visible, rewritten per frame
    uint32_t vertexCount[kFramesInFlight] = {};
};

void createOverlay(const Device& dev, Overlay& o);
void destroyOverlay(const Device& dev, Overlay& o);

// Lays out `text` (lines split by '\n') at the top left, scaled 2x, for `slot`.
void setOverlayText(Overlay& o, uint32_t slot, const std::string& text);

// Draws the slot's text into `target`'s output, which recordFrame left in
// TRANSFER_SRC_OPTIMAL and which is left there again.
void recordOverlay(VkCommandBuffer cmd, const Overlay& o, uint32_t slot, const FrameTarget& target);

} // namespace tarmac
