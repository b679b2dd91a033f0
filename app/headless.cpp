#include "headless.h"

#include <cstring>

#include "frame.h"
#include "vk_check.h"

namespace tarmac {

HeadlessFrame renderHeadless(const Device& dev, Renderer& r, const gpu::FrameUniforms& u, int repeats) {
    bool coverage = u.outputKind == gpu::kOutputCoverage;
    VkExtent2D extent{u.imageSize.x, u.imageSize.y};
    FrameTarget target = createFrameTarget(dev, r, extent, coverage ? kCoverageFormat : kColorFormat);
    bindFrameTarget(dev, r, 0, target);
    uint32_t texel = coverage ? 2 : 4;
    Buffer readback = createHostBuffer(dev, VkDeviceSize(extent.width) * extent.height * texel,
                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    HeadlessFrame out;
    out.width = extent.width;
    out.height = extent.height;
    out.channels = coverage ? 1 : 4;
    for (int i = 0; i < repeats; ++i) {
        submitNow(dev, [&](VkCommandBuffer cmd) {
            recordFrame(cmd, r, 0, u, target);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {extent.width, extent.height, 1};
            vkCmdCopyImageToBuffer(cmd, target.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
            VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
            b.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
            b.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            b.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
            b.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
            b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            b.buffer = readback.buffer;
            b.size = VK_WHOLE_SIZE;
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.bufferMemoryBarrierCount = 1;
            dep.pBufferMemoryBarriers = &b;
            vkCmdPipelineBarrier2(cmd, &dep);
        });
        PassTimes times = framePassTimes(dev, r, 0);
        out.passMs.push_back(times.markingMs);
        out.groundMs.push_back(times.groundMs);
    }
    size_t count = size_t(extent.width) * extent.height * out.channels;
    out.samples.resize(count);
    if (coverage) {
        std::memcpy(out.samples.data(), readback.mapped, count * 2);
    } else {
        const auto* bytes = static_cast<const uint8_t*>(readback.mapped);
        for (size_t i = 0; i < count; ++i) out.samples[i] = bytes[i];
    }
    destroyBuffer(dev, readback);
    destroyFrameTarget(dev, target);
    return out;
}

} // namespace tarmac
