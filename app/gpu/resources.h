// Buffers and images with their memory, created and destroyed explicitly.
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>

#include "gpu/device.h"
#include "gpu/memory_pool.h"

namespace tarmac {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    MemorySlice memory; // suballocated from the device's pool
    VkDeviceSize size = 0;
    void* mapped = nullptr; // host-visible buffers stay mapped
};

struct Image {
    VkImage image = VK_NULL_HANDLE;
    MemorySlice memory;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
};

Buffer createHostBuffer(const Device& dev, VkDeviceSize size, VkBufferUsageFlags usage);
// Device-local buffer filled through a staging copy (empty data still gets 16 bytes:
// Vulkan has no zero-sized buffers).
Buffer createDeviceBuffer(const Device& dev, const void* data, size_t size, VkBufferUsageFlags usage);
void destroyBuffer(const Device& dev, Buffer& b);

Image createColorImage(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                       uint32_t mipLevels = 1, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
// A 2D array image of `layers` layers, viewed as an array (sampler2DArray).
Image createArrayImage(const Device& dev, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                       uint32_t mipLevels, uint32_t layers);
bool hasStencil(VkFormat depthFormat); // a depth format with a stencil aspect
// Points `binding` of `set` at one combined image sampler.
void writeImageDescriptor(const Device& dev, VkDescriptorSet set, uint32_t binding, VkSampler sampler, VkImageView view,
                          VkImageLayout layout);
// Its view holds every aspect of the format (depth, and stencil where it has one).
Image createDepthImage(const Device& dev, VkExtent2D extent, VkFormat format, VkSampleCountFlagBits samples,
                       VkImageUsageFlags extraUsage = 0);
// A view of the image's depth aspect alone, for sampling.
VkImageView createDepthSampleView(const Device& dev, const Image& depth);
void destroyImage(const Device& dev, Image& img);

} // namespace tarmac
