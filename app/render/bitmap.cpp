#include "render/bitmap.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>

#include "gpu/barriers.h"
#include "gpu/owner.h"
#include "gpu/vk_check.h"
#include "render/bitmap_bake.h"
#include "render/bitmap_mips.h"
#include "scene/scene.h"

namespace tarmac {

namespace {

constexpr VkFormat kBitmapFormat = VK_FORMAT_R8_UNORM; // coverage only
constexpr size_t kStagingBytes = size_t(64) << 20;     // uploads go in batches of this much

// Uploads one mip chain per layer (packed as mipChain packs them) into `img`, batching
// layers through one staging buffer, and leaves the image ready for the fragment shader.
void uploadChains(const Device& dev, const Image& img, uint32_t levels, uint32_t layers,
                  const std::function<std::vector<uint8_t>(uint32_t)>& chain) {
    const uint32_t w = img.extent.width, h = img.extent.height;
    const size_t chainBytes = mipChainBytes(w, h, levels);
    Buffer staging;
    ScopeExit dropStaging([&] { destroyBuffer(dev, staging); }); // submitNow waits, also when it throws
    staging = createHostBuffer(dev, std::max(chainBytes, std::min(kStagingBytes, chainBytes * layers)),
                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    const uint32_t perBatch = uint32_t(staging.size / chainBytes);
    submitNow(dev, [&](VkCommandBuffer cmd) {
        transition(cmd, {{img.image, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, layers}});
    });
    for (uint32_t first = 0; first < layers; first += perBatch) {
        uint32_t count = std::min(perBatch, layers - first);
        std::vector<VkBufferImageCopy> regions;
        for (uint32_t i = 0; i < count; ++i) {
            std::vector<uint8_t> data = chain(first + i);
            std::memcpy(static_cast<uint8_t*>(staging.mapped) + i * chainBytes, data.data(), chainBytes);
            size_t offset = i * chainBytes;
            for (uint32_t l = 0; l < levels; ++l) {
                VkBufferImageCopy r{};
                r.bufferOffset = offset;
                r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, first + i, 1};
                r.imageExtent = {std::max(1u, w >> l), std::max(1u, h >> l), 1};
                regions.push_back(r);
                offset += size_t(r.imageExtent.width) * r.imageExtent.height;
            }
        }
        submitNow(dev, [&](VkCommandBuffer cmd) {
            vkCmdCopyBufferToImage(cmd, staging.buffer, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   uint32_t(regions.size()), regions.data());
        });
        if (dev.deferred) { // the copy runs later: the next batch needs a staging buffer of its own
            VkDeviceSize bytes = staging.size;
            keepStaging(dev, staging);
            staging = createHostBuffer(dev, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
        }
    }
    submitNow(dev, [&](VkCommandBuffer cmd) {
        transition(cmd, {{img.image, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                          VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, layers}});
    });
}

// Refuses (InputError, one line) a texel size the device or the memory cap cannot hold.
void checkPlan(const Device& dev, const BitmapPlan& p) {
    const VkPhysicalDeviceLimits& lim = dev.properties.limits;
    char msg[256];
    size_t planned = plannedBytes(p);
    if (planned > kBitmapMemoryCap) {
        std::snprintf(msg, sizeof msg,
                      "--texel %g: the bitmap could take %.0f MiB (%zu tiles), over its %zu MiB cap; use a larger texel",
                      p.texel, double(planned) / (1 << 20), p.candidates.size(), kBitmapMemoryCap >> 20);
        throw InputError(msg);
    }
    if (p.coarseSize.x > lim.maxImageDimension2D || p.coarseSize.y > lim.maxImageDimension2D || p.coarseShift > 7 ||
        p.candidates.size() > lim.maxImageArrayLayers) {
        std::snprintf(msg, sizeof msg, "--texel %g: the scene needs %zu tiles and a %ux%u coarse texture, more than "
                      "the device holds (%u layers, %u texels a side); use a larger texel", p.texel,
                      p.candidates.size(), p.coarseSize.x, p.coarseSize.y, lim.maxImageArrayLayers,
                      lim.maxImageDimension2D);
        throw InputError(msg);
    }
}

void createDescriptors(const Device& dev, Bitmap& b) {
    const VkShaderStageFlags frag = VK_SHADER_STAGE_FRAGMENT_BIT;
    VkDescriptorSetLayoutBinding bindings[4] = {
        {gpu::kBindingBitmapInfo, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, frag, nullptr},
        {gpu::kBindingBitmapTiles, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, frag, nullptr},
        {gpu::kBindingBitmapCoarse, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, frag, nullptr},
        {gpu::kBindingBitmapTable, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, frag, nullptr}};
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = 4;
    li.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, dev.allocator, &b.layout));
    VkDescriptorPoolSize sizes[3] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                     {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2},
                                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = 1;
    dpi.poolSizeCount = 3;
    dpi.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(dev.device, &dpi, dev.allocator, &b.pool));
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = b.pool;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &b.layout;
    VK_CHECK(vkAllocateDescriptorSets(dev.device, &ai, &b.set));
    VkDescriptorBufferInfo info{b.info.buffer, 0, VK_WHOLE_SIZE}, table{b.table.buffer, 0, VK_WHOLE_SIZE};
    VkDescriptorImageInfo tiles{b.sampler, b.tiles.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo coarse{b.sampler, b.coarse.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet w[4];
    for (uint32_t i = 0; i < 4; ++i) {
        w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w[i].dstSet = b.set;
        w[i].dstBinding = bindings[i].binding;
        w[i].descriptorCount = 1;
        w[i].descriptorType = bindings[i].descriptorType;
    }
    w[0].pBufferInfo = &info;
    w[1].pImageInfo = &tiles;
    w[2].pImageInfo = &coarse;
    w[3].pBufferInfo = &table;
    vkUpdateDescriptorSets(dev.device, 4, w, 0, nullptr);
}

} // namespace

void createBitmap(const Device& dev, const PreparedScene& scene, double texel, Bitmap& b) {
    auto start = std::chrono::steady_clock::now();
    b.plan = planBitmap(scene, texel, dev.properties.limits.maxImageDimension2D);
    const BitmapPlan& p = b.plan;
    checkPlan(dev, p);
    BakedBitmap baked = bakeBitmap(dev, scene, p);
    // Vulkan has no empty images: a scene without ink still gets one (blank) layer.
    b.layers = std::max<uint32_t>(1, uint32_t(baked.layers.size()));
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    b.tiles = createArrayImage(dev, {p.layerTexels, p.layerTexels}, kBitmapFormat, usage, p.layerMips, b.layers);
    uploadChains(dev, b.tiles, p.layerMips, b.layers, [&](uint32_t layer) {
        if (baked.layers.empty()) return std::vector<uint8_t>(layerBytes(p), 0);
        return mipChain(baked.layers[layer], p.layerTexels, p.layerTexels, p.layerMips);
    });
    b.coarse = createColorImage(dev, {p.coarseSize.x, p.coarseSize.y}, kBitmapFormat, usage, p.coarseMips);
    uploadChains(dev, b.coarse, p.coarseMips, 1,
                 [&](uint32_t) { return mipChain(baked.coarse, p.coarseSize.x, p.coarseSize.y, p.coarseMips); });
    gpu::BitmapInfo info = bitmapInfo(p, scene.localOrigin);
    b.info = createDeviceBuffer(dev, &info, sizeof info, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    b.table = createDeviceBuffer(dev, baked.tileLayer.data(), baked.tileLayer.size() * sizeof(uint32_t),
                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = VK_FILTER_LINEAR;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    // Beyond the coarse texture is no ink; the fine tiles are never read past their gutter.
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    si.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    si.anisotropyEnable = VK_FALSE; // bitmap.frag filters anisotropically itself (16 probes)
    si.maxLod = VK_LOD_CLAMP_NONE;
    VK_CHECK(vkCreateSampler(dev.device, &si, dev.allocator, &b.sampler));
    createDescriptors(dev, b);

    b.bytes = size_t(b.layers) * layerBytes(p) + coarseBytes(p) + baked.tileLayer.size() * sizeof(uint32_t);
    b.bakeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void destroyBitmap(const Device& dev, Bitmap& b) {
    vkDestroyDescriptorPool(dev.device, b.pool, dev.allocator);
    vkDestroyDescriptorSetLayout(dev.device, b.layout, dev.allocator);
    vkDestroySampler(dev.device, b.sampler, dev.allocator);
    destroyBuffer(dev, b.table);
    destroyBuffer(dev, b.info);
    destroyImage(dev, b.coarse);
    destroyImage(dev, b.tiles);
    b = Bitmap{};
}

} // namespace tarmac
