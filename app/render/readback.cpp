#include "render/readback.h"

#include <cstring>

#include "gpu/barriers.h"

namespace tarmac {

void recordReadback(VkCommandBuffer cmd, const FrameTarget& target, const Buffer& readback) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {target.extent.width, target.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, target.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
    bufferBarrier(cmd, readback.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

HeadlessFrame readbackFrame(const Buffer& readback, VkExtent2D extent, bool coverage) {
    HeadlessFrame out;
    out.width = extent.width;
    out.height = extent.height;
    out.channels = coverage ? 1 : 4;
    size_t count = size_t(extent.width) * extent.height * out.channels;
    out.samples.resize(count);
    if (coverage) {
        std::memcpy(out.samples.data(), readback.mapped, count * 2);
    } else {
        const auto* bytes = static_cast<const uint8_t*>(readback.mapped);
        for (size_t i = 0; i < count; ++i) out.samples[i] = bytes[i];
    }
    return out;
}

void ReadbackPresenter::record(VkCommandBuffer cmd, uint32_t, const FrameLoopSlot& s) {
    recordReadback(cmd, s.target, s.readback);
}

void ReadbackPresenter::finished(uint32_t, const FrameLoopSlot& s, const PassTimes& times) {
    onFrame_(s.frame, readbackFrame(s.readback, s.target.extent, coverage_), times);
}

} // namespace tarmac
