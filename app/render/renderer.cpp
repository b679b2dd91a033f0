#include "render/renderer.h"

#include <cstring>
#include <iterator>
#include <utility>

#include "gpu/pipelines.h"
#include "gpu/vk_check.h"

namespace tarmac {

namespace {

constexpr uint32_t kSetBindings = 8;
constexpr double kNearPlane = 0.05; // metres: the eye may come this close to geometry

VkSampleCountFlagBits pickSamples(const Device& dev) {
    VkSampleCountFlags both = dev.properties.limits.framebufferColorSampleCounts &
                              dev.properties.limits.framebufferDepthSampleCounts;
    return (both & VK_SAMPLE_COUNT_4_BIT) ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
}

// Clip space for a scene-local point q, matching the marking pass's rays: x right, y down
// (Vulkan), and reversed infinite depth z/w = near / distance along the view axis.
glm::mat4 clipFromLocal(const Camera& cam, glm::dvec2 localOrigin, VkExtent2D size) {
    CameraBasis b = cameraBasis(cam);
    glm::dvec3 eye = cam.eye - glm::dvec3(localOrigin, 0);
    double aspect = double(size.width) / size.height;
    glm::dvec3 rows[3] = {b.right / (b.tanHalfFov * aspect), -b.up / b.tanHalfFov, b.forward};
    glm::dmat4 m(0.0);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = rows[0][c];
        m[c][1] = rows[1][c];
        m[c][3] = rows[2][c];
    }
    m[3][0] = -glm::dot(rows[0], eye);
    m[3][1] = -glm::dot(rows[1], eye);
    m[3][2] = kNearPlane;
    m[3][3] = -glm::dot(rows[2], eye);
    return glm::mat4(m);
}

} // namespace

void createRenderer(const Device& dev, const PreparedScene& scene, Renderer& r, const RendererOptions& options) {
    const VkBufferUsageFlags ssbo = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    r.segments = createDeviceBuffer(dev, scene.gpuSegments.data(), scene.gpuSegments.size() * sizeof(gpu::Segment), ssbo);
    r.markings = createDeviceBuffer(dev, scene.gpuMarkings.data(), scene.gpuMarkings.size() * sizeof(gpu::Marking), ssbo);
    r.cellTable = createDeviceBuffer(dev, scene.grid.table.data(), scene.grid.table.size() * sizeof(glm::uvec2), ssbo);
    r.cellLists = createDeviceBuffer(dev, scene.grid.lists.data(), scene.grid.lists.size() * sizeof(uint32_t), ssbo);
    r.levels = createDeviceBuffer(dev, scene.gpuLevels.data(), scene.gpuLevels.size() * sizeof(gpu::GridLevel), ssbo);
    // Multisampling is for the silhouettes of raised geometry (buildings), which hide
    // markings and stand out against the sky. Flat polygons lie under the markings, their
    // edges pavement against grass; they cover the whole screen on an airport, and drawn
    // single-sampled the ground pass costs a quarter of what it did with 4 samples.
    r.samples = scene.raisedDraws.empty() ? VK_SAMPLE_COUNT_1_BIT : pickSamples(dev);

    VkDescriptorSetLayoutBinding bindings[kSetBindings]{};
    for (uint32_t i = 0; i < kSetBindings; ++i) {
        bindings[i].binding = i;
        bindings[i].descriptorType = i == gpu::kBindingFrame    ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                     : i == gpu::kBindingGround ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER
                                                                : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT | (i == gpu::kBindingFrame ? VK_SHADER_STAGE_VERTEX_BIT : 0);
    }
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = kSetBindings;
    li.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, nullptr, &r.setLayout));
    VkDescriptorSetLayoutBinding texture{gpu::kBindingMaterialTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    li.bindingCount = 1;
    li.pBindings = &texture;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, nullptr, &r.materialLayout));
    VkDescriptorSetLayout layouts[3] = {r.setLayout, r.materialLayout, options.extraLayout};
    VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GroundPush)};
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = options.extraLayout ? 3 : 2;
    pli.pSetLayouts = layouts;
    pli.pushConstantRangeCount = 1;
    pli.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(dev.device, &pli, nullptr, &r.pipelineLayout));
    r.flatPipeline = createGroundPipeline(dev, r.pipelineLayout, GroundKind::Flat, kColorFormat, r.samples, kDepthFormat);
    r.raisedPipeline = createGroundPipeline(dev, r.pipelineLayout, GroundKind::Raised, kColorFormat, r.samples, kDepthFormat);
    r.colorPipeline = createMarkingPipeline(dev, r.pipelineLayout, kColorFormat, options.shader);
    r.coveragePipeline = createMarkingPipeline(dev, r.pipelineLayout, kCoverageFormat, options.shader);
    r.extraSet = options.extraSet;
    createGround(dev, scene, r.materialLayout, r.ground);
    r.flatDraws = scene.flatDraws;
    r.raisedDraws = scene.raisedDraws;

    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO}; // texelFetch only
    VK_CHECK(vkCreateSampler(dev.device, &si, nullptr, &r.groundSampler));

    VkDescriptorPoolSize sizes[3] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFramesInFlight},
                                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 6 * kFramesInFlight},
                                     {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFramesInFlight}};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = kFramesInFlight;
    dpi.poolSizeCount = 3;
    dpi.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(dev.device, &dpi, nullptr, &r.descriptorPool));
    for (FrameSlot& slot : r.slots) {
        slot.uniforms = createHostBuffer(dev, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        slot.stats = createHostBuffer(dev, sizeof(gpu::PassStats), ssbo | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = r.descriptorPool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &r.setLayout;
        VK_CHECK(vkAllocateDescriptorSets(dev.device, &ai, &slot.set));
        // Every binding but the ground image, which bindFrameTarget points at its target.
        const std::pair<uint32_t, const Buffer*> buffers[] = {
            {gpu::kBindingFrame, &slot.uniforms}, {gpu::kBindingSegments, &r.segments},
            {gpu::kBindingMarkings, &r.markings}, {gpu::kBindingCellTable, &r.cellTable},
            {gpu::kBindingCellLists, &r.cellLists}, {gpu::kBindingLevels, &r.levels},
            {gpu::kBindingStats, &slot.stats}};
        constexpr uint32_t n = std::size(buffers);
        VkDescriptorBufferInfo infos[n];
        VkWriteDescriptorSet writes[n];
        for (uint32_t i = 0; i < n; ++i) {
            infos[i] = {buffers[i].second->buffer, 0, VK_WHOLE_SIZE};
            writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[i].dstSet = slot.set;
            writes[i].dstBinding = buffers[i].first;
            writes[i].descriptorCount = 1;
            writes[i].descriptorType = bindings[buffers[i].first].descriptorType;
            writes[i].pBufferInfo = &infos[i];
        }
        vkUpdateDescriptorSets(dev.device, n, writes, 0, nullptr);
    }
    VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qpi.queryCount = kTimestampsPerSlot * kFramesInFlight;
    VK_CHECK(vkCreateQueryPool(dev.device, &qpi, nullptr, &r.timestamps));

    r.localOrigin = scene.localOrigin;
    gpu::FrameUniforms& u = r.sceneUniforms;
    const Scene& s = scene.scene;
    u.skyColor = glm::vec4(s.skyColor, 1);
    u.groundColor = glm::vec4(s.groundColor, 1);
    u.sceneLo = glm::vec2(scene.strokeLo - scene.localOrigin);
    u.sceneHi = glm::vec2(scene.strokeHi - scene.localOrigin);
    u.levelCount = uint32_t(scene.gpuLevels.size());
    u.coarsestList = scene.grid.coarsestList;
    u.sceneList = scene.grid.sceneList;
    u.segmentCount = uint32_t(scene.gpuSegments.size());
}

void destroyRenderer(const Device& dev, Renderer& r) {
    vkDestroyQueryPool(dev.device, r.timestamps, nullptr);
    for (FrameSlot& slot : r.slots) {
        destroyBuffer(dev, slot.stats);
        destroyBuffer(dev, slot.uniforms);
    }
    vkDestroyDescriptorPool(dev.device, r.descriptorPool, nullptr);
    vkDestroySampler(dev.device, r.groundSampler, nullptr);
    destroyGround(dev, r.ground);
    for (VkPipeline p : {r.coveragePipeline, r.colorPipeline, r.raisedPipeline, r.flatPipeline})
        vkDestroyPipeline(dev.device, p, nullptr);
    vkDestroyPipelineLayout(dev.device, r.pipelineLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev.device, r.materialLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev.device, r.setLayout, nullptr);
    destroyBuffer(dev, r.levels);
    destroyBuffer(dev, r.cellLists);
    destroyBuffer(dev, r.cellTable);
    destroyBuffer(dev, r.markings);
    destroyBuffer(dev, r.segments);
}

size_t sceneBufferBytes(const Renderer& r) {
    size_t bytes = 0;
    for (const Buffer* b : {&r.segments, &r.markings, &r.cellTable, &r.cellLists, &r.levels}) bytes += b->size;
    return bytes;
}

FrameTarget createFrameTarget(const Device& dev, const Renderer& r, VkExtent2D extent, VkFormat outputFormat) {
    FrameTarget t;
    t.extent = extent;
    t.groundMsaa = createColorImage(dev, extent, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                    (r.samples == VK_SAMPLE_COUNT_1_BIT ? VK_IMAGE_USAGE_SAMPLED_BIT : 0), 1, r.samples);
    t.depth = createDepthImage(dev, extent, kDepthFormat, r.samples);
    if (r.samples != VK_SAMPLE_COUNT_1_BIT)
        t.ground = createColorImage(dev, extent, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    t.output = createColorImage(dev, extent, outputFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    return t;
}

void destroyFrameTarget(const Device& dev, FrameTarget& t) {
    destroyImage(dev, t.output);
    if (t.ground.image) destroyImage(dev, t.ground);
    destroyImage(dev, t.depth);
    destroyImage(dev, t.groundMsaa);
}

void bindFrameTarget(const Device& dev, Renderer& r, uint32_t slot, const FrameTarget& t) {
    const Image& ground = t.ground.image ? t.ground : t.groundMsaa;
    VkDescriptorImageInfo ii{r.groundSampler, ground.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = r.slots[slot].set;
    w.dstBinding = gpu::kBindingGround;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &ii;
    vkUpdateDescriptorSets(dev.device, 1, &w, 0, nullptr);
}

gpu::PassStats passStats(const Renderer& r, uint32_t slot) {
    gpu::PassStats s;
    std::memcpy(&s, r.slots[slot].stats.mapped, sizeof s);
    return s;
}

gpu::FrameUniforms frameUniforms(const Renderer& r, const Camera& cam, VkExtent2D size, uint32_t outputKind,
                                 uint32_t variant) {
    CameraBasis b = cameraBasis(cam);
    gpu::FrameUniforms u = r.sceneUniforms;
    u.clipFromLocal = clipFromLocal(cam, r.localOrigin, size);
    u.eye = glm::vec4(glm::vec3(cam.eye - glm::dvec3(r.localOrigin, 0)), float(2.0 * b.tanHalfFov / size.height));
    u.forward = glm::vec4(glm::vec3(b.forward), 0);
    u.right = glm::vec4(glm::vec3(b.right), 0);
    u.up = glm::vec4(glm::vec3(b.up), 0);
    u.imageSize = glm::uvec2(size.width, size.height);
    u.outputKind = outputKind;
    u.variant = variant;
    return u;
}

} // namespace tarmac
