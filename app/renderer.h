// Everything the marking pass needs on the GPU: scene buffers, descriptor sets (one per
// frame in flight), the colour and coverage pipelines and a timestamp query pool.
#pragma once
#include <vulkan/vulkan.h>

#include "camera.h"
#include "gpu_scene.h"
#include "layout.h"
#include "resources.h"

namespace tarmac {

constexpr uint32_t kFramesInFlight = 2;
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB; // linear shader output, sRGB stored
constexpr VkFormat kCoverageFormat = VK_FORMAT_R16_UNORM;

struct FrameSlot {
    Buffer uniforms;
    VkDescriptorSet set = VK_NULL_HANDLE;
};

struct Renderer {
    Buffer segments, markings, cellTable, cellLists;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkPipeline colorPipeline = VK_NULL_HANDLE;
    VkPipeline coveragePipeline = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
    FrameSlot slots[kFramesInFlight];
    VkQueryPool timestamps = VK_NULL_HANDLE; // two per frame slot: before and after the pass
    glm::dvec2 localOrigin{0};
    gpu::FrameUniforms sceneUniforms{}; // the scene's part of the uniforms
};

void createRenderer(const Device& dev, const PreparedScene& scene, Renderer& r);
void destroyRenderer(const Device& dev, Renderer& r);

// The frame's uniforms for a camera; `variant` selects grid lookup or brute force.
gpu::FrameUniforms frameUniforms(const Renderer& r, const Camera& cam, VkExtent2D size, uint32_t outputKind,
                                 uint32_t variant = 0);

} // namespace tarmac
