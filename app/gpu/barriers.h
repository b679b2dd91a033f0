// synchronization2 barriers, written once for every pass.
#pragma once
#include <vulkan/vulkan.h>

#include <initializer_list>
#include <span>

namespace tarmac {

struct ImageTransition {
    VkImage image;
    VkPipelineStageFlags2 srcStage;
    VkAccessFlags2 srcAccess;
    VkImageLayout from;
    VkPipelineStageFlags2 dstStage;
    VkAccessFlags2 dstAccess;
    VkImageLayout to;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint32_t baseMip = 0, mipCount = 1;
    uint32_t layerCount = 1; // array layers from 0 (VK_REMAINING_ARRAY_LAYERS: all)
};

// One vkCmdPipelineBarrier2 for all the image transitions, however many.
void transition(VkCommandBuffer cmd, std::span<const ImageTransition> images);
inline void transition(VkCommandBuffer cmd, std::initializer_list<ImageTransition> images) {
    transition(cmd, std::span<const ImageTransition>(images.begin(), images.size()));
}

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

} // namespace tarmac
