#include "gpu/barriers.h"

#include <vector>

namespace tarmac {

void transition(VkCommandBuffer cmd, std::span<const ImageTransition> images) {
    std::vector<VkImageMemoryBarrier2> barriers(images.size(), {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2});
    for (size_t i = 0; i < images.size(); ++i) {
        const ImageTransition& t = images[i];
        VkImageMemoryBarrier2& b = barriers[i];
        b.srcStageMask = t.srcStage;
        b.srcAccessMask = t.srcAccess;
        b.dstStageMask = t.dstStage;
        b.dstAccessMask = t.dstAccess;
        b.oldLayout = t.from;
        b.newLayout = t.to;
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = t.image;
        b.subresourceRange = {t.aspect, t.baseMip, t.mipCount, 0, t.layerCount};
    }
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = uint32_t(barriers.size());
    dep.pImageMemoryBarriers = barriers.data();
    vkCmdPipelineBarrier2(cmd, &dep);
}

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer;
    b.size = VK_WHOLE_SIZE;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.bufferMemoryBarrierCount = 1;
    dep.pBufferMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace tarmac
