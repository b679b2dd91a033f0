#include "gpu/resources.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "gpu/barriers.h"
#include "gpu/owner.h"
#include "gpu/vk_check.h"

namespace tarmac {

namespace {

MemoryPool& poolOf(const Device& dev) {
    if (!dev.memoryPool) throw std::logic_error("a device without a memory pool");
    return *dev.memoryPool;
}

Buffer makeBuffer(const Device& dev, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags props) {
    Buffer b;
    try {
        b.size = std::max<VkDeviceSize>(size, 16);
        VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bi.size = b.size;
        bi.usage = usage;
        bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        VK_CHECK(vkCreateBuffer(dev.device, &bi, dev.allocator, &b.buffer));
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(dev.device, b.buffer, &req);
        b.memory = poolOf(dev).allocate(req, props, false);
        VK_CHECK(vkBindBufferMemory(dev.device, b.buffer, b.memory.memory, b.memory.offset));
        b.mapped = b.memory.mapped; // host-visible blocks stay mapped
    } catch (...) {
        destroyBuffer(dev, b); // what was made before the failure
        throw;
    }
    return b;
}

} // namespace

Buffer createHostBuffer(const Device& dev, VkDeviceSize size, VkBufferUsageFlags usage) {
    return makeBuffer(dev, size, usage, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
}

Buffer createDeviceBuffer(const Device& dev, const void* data, size_t size, VkBufferUsageFlags usage) {
    Buffer b = makeBuffer(dev, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    Buffer staging;
    ScopeExit dropStaging([&] { destroyBuffer(dev, staging); }); // submitNow waits, also when it throws
    try {
        staging = createHostBuffer(dev, b.size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
        std::memset(staging.mapped, 0, staging.size);
        if (size) std::memcpy(staging.mapped, data, size);
        submitNow(dev, [&](VkCommandBuffer cmd) {
            VkBufferCopy region{0, 0, b.size};
            vkCmdCopyBuffer(cmd, staging.buffer, b.buffer, 1, &region);
            // The copy must land before the stages that read the buffer as its usage says.
            VkPipelineStageFlags2 stages = 0;
            VkAccessFlags2 access = 0;
            if (usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT)
                stages |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, access |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
            if (usage & VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT)
                stages |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, access |= VK_ACCESS_2_UNIFORM_READ_BIT;
            if (usage & VK_BUFFER_USAGE_VERTEX_BUFFER_BIT)
                stages |= VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, access |= VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
            if (usage & VK_BUFFER_USAGE_INDEX_BUFFER_BIT)
                stages |= VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, access |= VK_ACCESS_2_INDEX_READ_BIT;
            bufferBarrier(cmd, b.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, stages, access);
        });
        keepStaging(dev, staging);
    } catch (...) {
        destroyBuffer(dev, b); // the caller never sees it
        throw;
    }
    return b;
}

void destroyBuffer(const Device& dev, Buffer& b) {
    vkDestroyBuffer(dev.device, b.buffer, dev.allocator);
    if (dev.memoryPool) dev.memoryPool->release(b.memory);
    b = Buffer{};
}

namespace {
Image makeImage(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage, uint32_t mipLevels,
                VkSampleCountFlagBits samples, VkImageAspectFlags aspect, uint32_t layers = 1,
                VkImageViewType viewType = VK_IMAGE_VIEW_TYPE_2D) {
    Image img;
    try {
        img.format = format;
        img.extent = extent;
        VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        ii.imageType = VK_IMAGE_TYPE_2D;
        ii.format = format;
        ii.extent = {extent.width, extent.height, 1};
        ii.mipLevels = mipLevels;
        ii.arrayLayers = layers;
        ii.samples = samples;
        ii.tiling = VK_IMAGE_TILING_OPTIMAL;
        ii.usage = usage;
        ii.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        VK_CHECK(vkCreateImage(dev.device, &ii, dev.allocator, &img.image));
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(dev.device, img.image, &req);
        img.memory = poolOf(dev).allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, true);
        VK_CHECK(vkBindImageMemory(dev.device, img.image, img.memory.memory, img.memory.offset));
        VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vi.image = img.image;
        vi.viewType = viewType;
        vi.format = format;
        vi.subresourceRange = {aspect, 0, mipLevels, 0, layers};
        VK_CHECK(vkCreateImageView(dev.device, &vi, dev.allocator, &img.view));
    } catch (...) {
        destroyImage(dev, img); // what was made before the failure
        throw;
    }
    return img;
}
} // namespace

Image createColorImage(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                       uint32_t mipLevels, VkSampleCountFlagBits samples) {
    return makeImage(dev, extent, format, usage, mipLevels, samples, VK_IMAGE_ASPECT_COLOR_BIT);
}

Image createArrayImage(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                       uint32_t mipLevels, uint32_t layers) {
    return makeImage(dev, extent, format, usage, mipLevels, VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, layers,
                     VK_IMAGE_VIEW_TYPE_2D_ARRAY);
}

void writeImageDescriptor(const Device& dev, VkDescriptorSet set, uint32_t binding, VkSampler sampler, VkImageView view,
                          VkImageLayout layout) {
    VkDescriptorImageInfo image{sampler, view, layout};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &image;
    vkUpdateDescriptorSets(dev.device, 1, &w, 0, nullptr);
}

bool hasStencil(VkFormat f) {
    return f == VK_FORMAT_D32_SFLOAT_S8_UINT || f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D16_UNORM_S8_UINT;
}

Image createDepthImage(const Device& dev, VkExtent2D extent, VkFormat format, VkSampleCountFlagBits samples,
                       VkImageUsageFlags extraUsage) {
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_DEPTH_BIT | (hasStencil(format) ? VK_IMAGE_ASPECT_STENCIL_BIT : 0);
    return makeImage(dev, extent, format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | extraUsage, 1, samples, aspect);
}

VkImageView createDepthSampleView(const Device& dev, const Image& depth) {
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = depth.image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = depth.format;
    vi.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    VkImageView view;
    VK_CHECK(vkCreateImageView(dev.device, &vi, dev.allocator, &view));
    return view;
}

void destroyImage(const Device& dev, Image& img) {
    vkDestroyImageView(dev.device, img.view, dev.allocator);
    vkDestroyImage(dev.device, img.image, dev.allocator);
    if (dev.memoryPool) dev.memoryPool->release(img.memory);
    img = Image{};
}

} // namespace tarmac
