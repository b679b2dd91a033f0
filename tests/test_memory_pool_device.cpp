// The pool on the device (gpu/memory_pool.h): a scene's worth of buffers and images costs a
// few vkAllocateMemory calls, host-visible slices are mapped and never overlap (on
// lavapipe device-local and host-visible requests share one memory type: a host buffer
// once landed in an unmapped device-local block), and the blocks go back when the last
// object in them does. Under the validation layer, which checks every binding's
// alignment and size.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gpu/memory_pool.h"
#include "gpu/resources.h"
#include "gpu/session.h"
#include "pinned_driver.h"

using namespace tarmac;

namespace {
const bool kEnvironment = test::pinLavapipeInProcess();
}

TEST(MemoryPoolDevice, ManyObjectsShareFewBlocksAndNeverOverlap) {
    Session session;
    const Device& dev = session.dev;
    ASSERT_TRUE(dev.validationActive) << "the Khronos validation layer is not loaded";
    std::vector<Buffer> host, local;
    std::vector<Image> images;
    for (int i = 0; i < 200; ++i) {
        host.push_back(createHostBuffer(dev, 64 + 97 * VkDeviceSize(i), VK_BUFFER_USAGE_TRANSFER_SRC_BIT));
        std::vector<uint8_t> data(1000 + 13 * size_t(i), uint8_t(i));
        local.push_back(createDeviceBuffer(dev, data.data(), data.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT));
        if (i % 20 == 0)
            images.push_back(createColorImage(dev, {64, 64}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT));
    }
    // 400 buffers and 10 images: one block of host memory, one of device memory, one of images.
    EXPECT_LE(dev.memoryPool->blockCount(), 4u);
    for (size_t i = 0; i < host.size(); ++i) {
        ASSERT_NE(host[i].mapped, nullptr) << "host buffer " << i << " is not mapped";
        std::memset(host[i].mapped, int(i & 0xff), host[i].size);
    }
    for (size_t i = 0; i < host.size(); ++i) { // a neighbour writing over this one would show here
        const auto* p = static_cast<const uint8_t*>(host[i].mapped);
        for (VkDeviceSize k = 0; k < host[i].size; ++k) ASSERT_EQ(p[k], uint8_t(i)) << "buffer " << i << " byte " << k;
    }
    for (Buffer& b : host) destroyBuffer(dev, b);
    for (Buffer& b : local) destroyBuffer(dev, b);
    for (Image& img : images) destroyImage(dev, img);
    EXPECT_EQ(dev.memoryPool->blockCount(), 0u); // every block back with its last object
    EXPECT_EQ(dev.validation->errors.load(), 0);
}

TEST(MemoryPoolDevice, ALargeBufferGetsMemoryOfItsOwn) {
    Session session;
    const Device& dev = session.dev;
    Buffer small = createHostBuffer(dev, 1024, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    Buffer large = createHostBuffer(dev, MemoryPool::kBlockSize, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    EXPECT_NE(small.memory.memory, large.memory.memory);
    EXPECT_EQ(large.memory.offset, 0u);
    EXPECT_EQ(dev.memoryPool->blockCount(), 2u);
    destroyBuffer(dev, large);
    EXPECT_EQ(dev.memoryPool->blockCount(), 1u);
    destroyBuffer(dev, small);
    EXPECT_EQ(dev.validation->errors.load(), 0);
}
