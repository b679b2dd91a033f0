// Everything a frame needs on the GPU: scene buffers, ground geometry, descriptor sets
// (one per frame in flight), the pipelines, and timestamp queries. Size-dependent images
// live in a FrameTarget, one per frame slot.
#pragma once
#include <vulkan/vulkan.h>

#include "camera/camera.h"
#include "marking/prepared_scene.h"
#include "render/ground.h"
#include "layout.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"

namespace tarmac {

constexpr uint32_t kFramesInFlight = 2;
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB; // linear shader output, sRGB stored
constexpr VkFormat kCoverageFormat = VK_FORMAT_R16_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kTimestampsPerSlot = 3; // start, ground pass done, marking pass done

// The images one frame renders through: the ground pass's multisampled colour and depth,
// their resolve (read by the marking pass), and the output (colour or coverage).
struct FrameTarget {
    VkExtent2D extent{};
    Image groundMsaa, depth, ground, output;
};

struct FrameSlot {
    Buffer uniforms;
    Buffer stats; // gpu::PassStats, host-visible: read after the slot's fence
    VkDescriptorSet set = VK_NULL_HANDLE;
};

// How the marking pass paints; the benchmark compares the choices on the same frames.
struct RendererOptions {
    MarkingShader shader = MarkingShader::Tarmac;
    // Set 2 of the marking pass, for a shader that reads more than the scene (the
    // bitmap's textures); owned by the caller, and must outlive the renderer.
    VkDescriptorSetLayout extraLayout = VK_NULL_HANDLE;
    VkDescriptorSet extraSet = VK_NULL_HANDLE;
};

struct Renderer {
    Buffer segments, markings, cellTable, cellLists, levels;
    GroundResources ground;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; // ground pass multisampling
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;         // set 0: frame and scene
    VkDescriptorSetLayout materialLayout = VK_NULL_HANDLE;    // set 1: material texture
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkPipeline flatPipeline = VK_NULL_HANDLE, raisedPipeline = VK_NULL_HANDLE;
    VkPipeline colorPipeline = VK_NULL_HANDLE, coveragePipeline = VK_NULL_HANDLE;
    VkSampler groundSampler = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
    FrameSlot slots[kFramesInFlight];
    VkQueryPool timestamps = VK_NULL_HANDLE;
    std::vector<GroundDraw> flatDraws, raisedDraws;
    glm::dvec2 localOrigin{0};
    gpu::FrameUniforms sceneUniforms{}; // the scene's part of the uniforms
    VkDescriptorSet extraSet = VK_NULL_HANDLE; // RendererOptions::extraSet
};

void createRenderer(const Device& dev, const PreparedScene& scene, Renderer& r, const RendererOptions& options = {});
// Bytes of the scene's GPU buffers (segments, markings, cell table and lists, levels).
size_t sceneBufferBytes(const Renderer& r);
void destroyRenderer(const Device& dev, Renderer& r);

// A target of `extent` whose output has `outputFormat` (kColorFormat or kCoverageFormat),
// usable as a copy or blit source.
FrameTarget createFrameTarget(const Device& dev, const Renderer& r, VkExtent2D extent, VkFormat outputFormat);
void destroyFrameTarget(const Device& dev, FrameTarget& t);
// Points the slot's descriptor set at the target's ground image; the slot must be idle.
void bindFrameTarget(const Device& dev, Renderer& r, uint32_t slot, const FrameTarget& t);

// The marking pass's segment evaluations in the slot's last frame (when collectStats was set).
gpu::PassStats passStats(const Renderer& r, uint32_t slot);

// The frame's uniforms for a camera; `variant` selects grid lookup or brute force.
gpu::FrameUniforms frameUniforms(const Renderer& r, const Camera& cam, VkExtent2D size, uint32_t outputKind,
                                 uint32_t variant = gpu::kVariantGrid);

} // namespace tarmac
