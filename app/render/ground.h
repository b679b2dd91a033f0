// Ground geometry on the GPU: vertex and index buffers, material textures (mipmapped,
// sampled as the file asks) and one descriptor set per material.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "marking/prepared_scene.h"
#include "gpu/resources.h"

namespace tarmac {

struct GpuTexture {
    Image image;
    VkSampler sampler = VK_NULL_HANDLE;
};

struct GroundResources {
    Buffer vertices, indices;
    std::vector<GpuTexture> textures; // the scene's, then a 1x1 white one last
    VkDescriptorPool pool = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> materialSets; // per scene material, then one for "none"
    std::vector<gpu::GroundPush> materialPush;  // the same order
    size_t textureBytes = 0;
};

void createGround(const Device& dev, const PreparedScene& scene, VkDescriptorSetLayout materialLayout, GroundResources& g);
void destroyGround(const Device& dev, GroundResources& g);

// Index into materialSets / materialPush for a draw's material (-1: untextured white).
inline size_t materialSlot(const GroundResources& g, int material) {
    return material < 0 ? g.materialSets.size() - 1 : size_t(material);
}

} // namespace tarmac
