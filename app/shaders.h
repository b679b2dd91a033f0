// SPIR-V compiled at build time (embedded in the binary) and the marking pipeline.
#pragma once
#include <vulkan/vulkan.h>

#include "device.h"

namespace tarmac {

// One full-screen triangle running the marking pass into a colour attachment of `format`.
VkPipeline createMarkingPipeline(const Device& dev, VkPipelineLayout layout, VkFormat format);

} // namespace tarmac
