#include "render/ground.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "gpu/barriers.h"
#include "gpu/vk_check.h"
#include "scene/texture_fit.h"

namespace tarmac {

namespace {

VkFilter filterOf(int code) {
    return code == gl::kNearest || code == gl::kNearestMipmapNearest || code == gl::kNearestMipmapLinear ? VK_FILTER_NEAREST
                                                                                                        : VK_FILTER_LINEAR;
}

VkSamplerAddressMode wrapOf(int code) {
    switch (code) {
    case gl::kClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case gl::kMirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

// Uploads RGBA8 sRGB pixels and builds the mip chain by blits, leaving every level ready
// for sampling.
GpuTexture uploadTexture(const Device& dev, const Texture& t, bool mipmapped) {
    GpuTexture out;
    uint32_t levels = mipmapped ? uint32_t(std::floor(std::log2(std::max(t.width, t.height)))) + 1 : 1;
    VkExtent2D extent{uint32_t(t.width), uint32_t(t.height)};
    out.image = createColorImage(dev, extent, VK_FORMAT_R8G8B8A8_SRGB,
                                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 levels);
    Buffer staging = createHostBuffer(dev, t.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(staging.mapped, t.rgba.data(), t.rgba.size());
    submitNow(dev, [&](VkCommandBuffer cmd) {
        auto barrier = [&](uint32_t level, uint32_t count, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                           VkImageLayout from, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, VkImageLayout to) {
            transition(cmd, {{out.image.image, srcStage, srcAccess, from, dstStage, dstAccess, to, VK_IMAGE_ASPECT_COLOR_BIT,
                              level, count}});
        };
        barrier(0, levels, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyBufferToImage(cmd, staging.buffer, out.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        int32_t w = int32_t(extent.width), h = int32_t(extent.height);
        for (uint32_t level = 1; level < levels; ++level) {
            barrier(level - 1, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
            VkImageBlit blit{};
            blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
            blit.srcOffsets[1] = {w, h, 1};
            w = std::max(1, w / 2), h = std::max(1, h / 2);
            blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
            blit.dstOffsets[1] = {w, h, 1};
            vkCmdBlitImage(cmd, out.image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, out.image.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
            barrier(level - 1, 1, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        }
        barrier(levels - 1, 1, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    });
    keepStaging(dev, staging); // deferred uploads own it until the host's frame ran them
    destroyBuffer(dev, staging);

    bool mipFilter = t.minFilter == gl::kLinearMipmapLinear || t.minFilter == gl::kNearestMipmapLinear;
    bool usesMips = t.minFilter >= gl::kNearestMipmapNearest && t.minFilter <= gl::kLinearMipmapLinear;
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = filterOf(t.magFilter);
    si.minFilter = filterOf(t.minFilter);
    si.mipmapMode = mipFilter ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = wrapOf(t.wrapS);
    si.addressModeV = wrapOf(t.wrapT);
    si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    si.maxLod = usesMips ? float(levels) : 0.25f;
    VK_CHECK(vkCreateSampler(dev.device, &si, dev.allocator, &out.sampler));
    return out;
}

} // namespace

void createGround(const Device& dev, const PreparedScene& scene, VkDescriptorSetLayout materialLayout, GroundResources& g) {
    g.vertices = createDeviceBuffer(dev, scene.groundVertices.data(), scene.groundVertices.size() * sizeof(gpu::GroundVertex),
                                    VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    g.indices = createDeviceBuffer(dev, scene.groundIndices.data(), scene.groundIndices.size() * sizeof(uint32_t),
                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    // Past maxImageDimension2D vkCreateImage fails: shrink such a texture to fit instead.
    int maxSide = int(std::min<uint32_t>(dev.properties.limits.maxImageDimension2D, 1u << 30));
    for (size_t i = 0; i < scene.scene.textures.size(); ++i) {
        const Texture& original = scene.scene.textures[i];
        Texture fitted;
        if (original.width > maxSide || original.height > maxSide) {
            fitted = fitTexture(original, maxSide);
            std::fprintf(stderr, "warning: %s: texture %zu is %d x %d, beyond this device's %d pixel limit; downscaled to %d x %d\n",
                         scene.scene.source.c_str(), i, original.width, original.height, maxSide, fitted.width, fitted.height);
        }
        const Texture& t = fitted.rgba.empty() ? original : fitted;
        g.textures.push_back(uploadTexture(dev, t, true));
        g.textureBytes += t.rgba.size() * 4 / 3;
    }
    Texture white;
    white.width = white.height = 1;
    white.rgba = {255, 255, 255, 255};
    g.textures.push_back(uploadTexture(dev, white, false));

    const std::vector<GroundMaterial>& materials = scene.scene.materials;
    uint32_t sets = uint32_t(materials.size() + 1);
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sets};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.maxSets = sets;
    pi.poolSizeCount = 1;
    pi.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(dev.device, &pi, dev.allocator, &g.pool));
    for (uint32_t i = 0; i < sets; ++i) {
        bool none = i == materials.size();
        int texture = none ? -1 : materials[i].texture;
        const GpuTexture& tex = g.textures[texture < 0 ? g.textures.size() - 1 : size_t(texture)];
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = g.pool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &materialLayout;
        VkDescriptorSet set;
        VK_CHECK(vkAllocateDescriptorSets(dev.device, &ai, &set));
        writeImageDescriptor(dev, set, gpu::kBindingMaterialTexture, tex.sampler, tex.image.view,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        g.materialSets.push_back(set);
        gpu::GroundPush push{};
        push.baseColor = none ? glm::vec4(1) : materials[i].color;
        push.textured = texture >= 0 ? 1u : 0u;
        g.materialPush.push_back(push);
    }
}

void destroyGround(const Device& dev, GroundResources& g) {
    vkDestroyDescriptorPool(dev.device, g.pool, dev.allocator);
    for (GpuTexture& t : g.textures) {
        vkDestroySampler(dev.device, t.sampler, dev.allocator);
        destroyImage(dev, t.image);
    }
    g.textures.clear();
    g.materialSets.clear();
    g.materialPush.clear();
    destroyBuffer(dev, g.indices);
    destroyBuffer(dev, g.vertices);
}

} // namespace tarmac
