// Dynamic rendering into one colour attachment, and the dynamic viewport.
#pragma once
#include <vulkan/vulkan.h>

namespace tarmac {

// Viewport and scissor covering `extent`.
void setViewport(VkCommandBuffer cmd, VkExtent2D extent);

// Begins dynamic rendering into one colour attachment (COLOR_ATTACHMENT_OPTIMAL) that is
// stored, and sets the viewport.
void beginColorPass(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent, VkAttachmentLoadOp load);

} // namespace tarmac
