// SPIR-V compiled at build time (embedded in the binary) and the pipelines built from it.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu/device.h"

namespace tarmac {

enum class GroundKind { Flat, Raised };

// The fragment shaders a marking pass can run: tarmac's own, the published method as
// written (seed.frag), the baked bitmap's lookup and a constant (the floor any marking
// pass pays). All read the frame's set 0; a shader may also read set 2 (the bitmap's
// textures).
enum class MarkingShader { Tarmac, Seed, Bitmap, Empty };

// The marking pass: a full-screen triangle into one colour attachment.
VkPipeline createMarkingPipeline(const Device& dev, VkPipelineLayout layout, VkFormat format,
                                 MarkingShader shader = MarkingShader::Tarmac);
// Ground triangles: flat ones paint in order without depth; raised ones test and write
// reversed-Z depth.
VkPipeline createGroundPipeline(const Device& dev, VkPipelineLayout layout, GroundKind kind, VkFormat format,
                                VkSampleCountFlagBits samples, VkFormat depthFormat);

// Text quads in pixels, alpha-blended over a colour attachment.
VkPipeline createOverlayPipeline(const Device& dev, VkPipelineLayout layout, VkFormat format);

} // namespace tarmac
