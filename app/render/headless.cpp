#include "render/headless.h"

#include <cstring>

#include "gpu/barriers.h"
#include "render/frame.h"
#include "gpu/vk_check.h"

namespace tarmac {

void createHeadless(const Device& dev, Renderer& r, VkExtent2D extent, bool coverage, Headless& h) {
    h.extent = extent;
    h.coverage = coverage;
    h.target = createFrameTarget(dev, r, extent, coverage ? kCoverageFormat : kColorFormat);
    bindFrameTarget(dev, r, 0, h.target);
    h.readback = createHostBuffer(dev, VkDeviceSize(extent.width) * extent.height * (coverage ? 2 : 4),
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void destroyHeadless(const Device& dev, Headless& h) {
    destroyBuffer(dev, h.readback);
    destroyFrameTarget(dev, h.target);
}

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

HeadlessFrame renderHeadless(const Device& dev, const Renderer& r, const Headless& h, const gpu::FrameUniforms& u,
                             int repeats) {
    std::vector<double> passMs, groundMs;
    for (int i = 0; i < repeats; ++i) {
        submitNow(dev, [&](VkCommandBuffer cmd) {
            recordFrame(cmd, r, 0, u, h.target);
            recordReadback(cmd, h.target, h.readback);
        });
        PassTimes times = framePassTimes(dev, r, 0);
        passMs.push_back(times.markingMs);
        groundMs.push_back(times.groundMs);
    }
    HeadlessFrame out = readbackFrame(h.readback, h.extent, h.coverage);
    out.passMs = std::move(passMs);
    out.groundMs = std::move(groundMs);
    return out;
}

} // namespace tarmac
