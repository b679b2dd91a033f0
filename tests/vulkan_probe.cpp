// A small Vulkan program for the tests that check the checks. It runs on tarmac's own
// device code (so under the same layer settings as tarmac when runProgram starts it) and
// exits as tarmac does: 1 when the validation layer reported an error.
//   missing-barrier   a buffer filled, then copied from with no barrier between: a
//                     read-after-write hazard that only synchronization validation sees
//   with-barrier      the same with the barrier: clean, so the probe itself is sound
//   six-transitions   six images moved to TRANSFER_DST by one transition() call, then
//                     cleared: clean only when every one of the six barriers is recorded
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "gpu/barriers.h"
#include "gpu/owner.h"
#include "gpu/resources.h"
#include "gpu/session.h"

using namespace tarmac;

namespace {

void copyAfterFill(const Device& dev, bool withBarrier) {
    const VkDeviceSize size = 4096;
    Owned<Buffer, destroyBuffer> source(dev), destination(dev);
    *source = createHostBuffer(dev, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    *destination = createHostBuffer(dev, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    submitNow(dev, [&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, source->buffer, 0, VK_WHOLE_SIZE, 0x5eed5eed);
        if (withBarrier)
            bufferBarrier(cmd, source->buffer, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferCopy region{0, 0, size};
        vkCmdCopyBuffer(cmd, source->buffer, destination->buffer, 1, &region);
    });
}

void clearSixImages(const Device& dev) {
    std::vector<Image> images;
    ScopeExit destroyAll([&] {
        vkDeviceWaitIdle(dev.device);
        for (Image& img : images) destroyImage(dev, img);
    });
    for (int i = 0; i < 6; ++i)
        images.push_back(createColorImage(dev, {4, 4}, VK_FORMAT_R8G8B8A8_UNORM,
                                           VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT)); // views need a view usage
    auto toTransferDst = [&](int i) {
        return ImageTransition{images[size_t(i)].image, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                               VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
    };
    submitNow(dev, [&](VkCommandBuffer cmd) {
        transition(cmd, {toTransferDst(0), toTransferDst(1), toTransferDst(2), toTransferDst(3), toTransferDst(4),
                         toTransferDst(5)});
        VkClearColorValue grey{{0.5f, 0.5f, 0.5f, 1}};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        for (const Image& img : images)
            vkCmdClearColorImage(cmd, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &grey, 1, &range);
    });
}

} // namespace

int main(int argc, char** argv) {
    std::string mode = argc == 2 ? argv[1] : "";
    if (mode != "missing-barrier" && mode != "with-barrier" && mode != "six-transitions") {
        std::fprintf(stderr, "usage: tarmac_vulkan_probe missing-barrier|with-barrier|six-transitions\n");
        return 2;
    }
    try {
        Session session;
        if (mode == "six-transitions") clearSixImages(session.dev);
        else copyAfterFill(session.dev, mode == "with-barrier");
        return session.finish(0);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "probe: internal error: %s\n", e.what());
        return 1;
    }
}
