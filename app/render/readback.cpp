#include "render/readback.h"

#include <cstring>
#include <stdexcept>
#include <string>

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

ReadbackLayout readbackLayout(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_R8G8B8A8_UNORM: return {4, 1};
    case VK_FORMAT_R16_UNORM: return {1, 2};
    case VK_FORMAT_R16G16B16A16_UNORM: return {4, 2};
    default: throw std::logic_error("readback: no layout for output format " + std::to_string(int(format)));
    }
}

HeadlessFrame readbackFrame(const Buffer& readback, const Image& output) {
    ReadbackLayout layout = readbackLayout(output.format);
    HeadlessFrame out;
    out.width = output.extent.width;
    out.height = output.extent.height;
    out.channels = layout.channels;
    out.bitDepth = 8 * layout.bytesPerChannel;
    size_t count = size_t(out.width) * out.height * out.channels;
    out.samples.resize(count);
    if (layout.bytesPerChannel == 2) {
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
    onFrame_(s.frame, readbackFrame(s.readback, s.target.output), times);
}

} // namespace tarmac
