// Headless frames: the recorded frame copied into a host buffer. A Headless holds the
// target and the readback buffer so a sequence of frames reuses them.
#pragma once
#include <cstdint>
#include <vector>

#include "render/renderer.h"

namespace tarmac {

struct HeadlessFrame {
    uint32_t width = 0, height = 0;
    std::vector<uint16_t> samples; // RGBA8 (sRGB) or one 16-bit coverage value per pixel
    uint32_t channels = 0;
    std::vector<double> passMs;    // GPU time of the marking pass, one per repeat
    std::vector<double> groundMs;  // GPU time of the ground pass, one per repeat
};

struct Headless {
    VkExtent2D extent{};
    bool coverage = false;
    FrameTarget target;
    Buffer readback;
};

void createHeadless(const Device& dev, Renderer& r, VkExtent2D extent, bool coverage, Headless& h);
void destroyHeadless(const Device& dev, Headless& h);

// Renders `repeats` times (the last frame is returned; repeats > 1 are for timing).
HeadlessFrame renderHeadless(const Device& dev, const Renderer& r, const Headless& h, const gpu::FrameUniforms& uniforms,
                             int repeats = 1);

// Copies the target's output (TRANSFER_SRC_OPTIMAL, as recordFrame leaves it) into
// `readback`, made visible to the host.
void recordReadback(VkCommandBuffer cmd, const FrameTarget& target, const Buffer& readback);
HeadlessFrame readbackFrame(const Buffer& readback, VkExtent2D extent, bool coverage);

} // namespace tarmac
