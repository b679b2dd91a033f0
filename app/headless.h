// Headless frames: the recorded frame copied into a host buffer.
#pragma once
#include <cstdint>
#include <vector>

#include "renderer.h"

namespace tarmac {

struct HeadlessFrame {
    uint32_t width = 0, height = 0;
    std::vector<uint16_t> samples; // RGBA8 (sRGB) or one 16-bit coverage value per pixel
    uint32_t channels = 0;
    std::vector<double> passMs;    // GPU time of the marking pass, one per repeat
    std::vector<double> groundMs;  // GPU time of the ground pass, one per repeat
};

// Renders `repeats` times (the last frame is returned; repeats > 1 are for timing).
HeadlessFrame renderHeadless(const Device& dev, Renderer& r, const gpu::FrameUniforms& uniforms,
                             int repeats = 1);

} // namespace tarmac
