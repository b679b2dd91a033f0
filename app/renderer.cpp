#include "renderer.h"

#include <cstring>

#include "shaders.h"
#include "vk_check.h"

namespace tarmac {

void createRenderer(const Device& dev, const PreparedScene& scene, Renderer& r) {
    const VkBufferUsageFlags ssbo = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    r.segments = createDeviceBuffer(dev, scene.gpuSegments.data(), scene.gpuSegments.size() * sizeof(gpu::Segment), ssbo);
    r.markings = createDeviceBuffer(dev, scene.gpuMarkings.data(), scene.gpuMarkings.size() * sizeof(gpu::Marking), ssbo);
    r.cellTable = createDeviceBuffer(dev, scene.grid.table.data(), scene.grid.table.size() * sizeof(glm::uvec2), ssbo);
    r.cellLists = createDeviceBuffer(dev, scene.grid.lists.data(), scene.grid.lists.size() * sizeof(uint32_t), ssbo);

    VkDescriptorSetLayoutBinding bindings[5]{};
    for (uint32_t i = 0; i < 5; ++i) {
        bindings[i].binding = i;
        bindings[i].descriptorType = i == gpu::kBindingFrame ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    }
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.bindingCount = 5;
    li.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &li, nullptr, &r.setLayout));
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = 1;
    pli.pSetLayouts = &r.setLayout;
    VK_CHECK(vkCreatePipelineLayout(dev.device, &pli, nullptr, &r.pipelineLayout));
    r.colorPipeline = createMarkingPipeline(dev, r.pipelineLayout, kColorFormat);
    r.coveragePipeline = createMarkingPipeline(dev, r.pipelineLayout, kCoverageFormat);

    VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFramesInFlight},
                                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4 * kFramesInFlight}};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = kFramesInFlight;
    dpi.poolSizeCount = 2;
    dpi.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(dev.device, &dpi, nullptr, &r.descriptorPool));
    for (FrameSlot& slot : r.slots) {
        slot.uniforms = createHostBuffer(dev, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = r.descriptorPool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &r.setLayout;
        VK_CHECK(vkAllocateDescriptorSets(dev.device, &ai, &slot.set));
        const Buffer* buffers[5] = {&slot.uniforms, &r.segments, &r.markings, &r.cellTable, &r.cellLists};
        VkDescriptorBufferInfo infos[5];
        VkWriteDescriptorSet writes[5];
        for (uint32_t i = 0; i < 5; ++i) {
            infos[i] = {buffers[i]->buffer, 0, VK_WHOLE_SIZE};
            writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[i].dstSet = slot.set;
            writes[i].dstBinding = i;
            writes[i].descriptorCount = 1;
            writes[i].descriptorType = bindings[i].descriptorType;
            writes[i].pBufferInfo = &infos[i];
        }
        vkUpdateDescriptorSets(dev.device, 5, writes, 0, nullptr);
    }
    VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qpi.queryCount = 2 * kFramesInFlight;
    VK_CHECK(vkCreateQueryPool(dev.device, &qpi, nullptr, &r.timestamps));

    r.localOrigin = scene.localOrigin;
    gpu::FrameUniforms& u = r.sceneUniforms;
    const Scene& s = scene.scene;
    u.skyColor = glm::vec4(s.skyColor, 1);
    u.groundColor = glm::vec4(s.groundColor, 1);
    u.gridOrigin = glm::vec2(scene.grid.origin - scene.localOrigin);
    u.cellSize = float(scene.grid.cellSize);
    u.filterMargin = float(scene.grid.filterMargin);
    u.hashMask = uint32_t(scene.grid.table.size() - 1);
    u.maxProbe = scene.grid.maxProbe;
    u.segmentCount = uint32_t(scene.gpuSegments.size());
    u.gridColumns = scene.grid.columns;
    u.gridRows = scene.grid.rows;
}

void destroyRenderer(const Device& dev, Renderer& r) {
    vkDestroyQueryPool(dev.device, r.timestamps, nullptr);
    for (FrameSlot& slot : r.slots) destroyBuffer(dev, slot.uniforms);
    vkDestroyDescriptorPool(dev.device, r.descriptorPool, nullptr);
    vkDestroyPipeline(dev.device, r.coveragePipeline, nullptr);
    vkDestroyPipeline(dev.device, r.colorPipeline, nullptr);
    vkDestroyPipelineLayout(dev.device, r.pipelineLayout, nullptr);
    vkDestroyDescriptorSetLayout(dev.device, r.setLayout, nullptr);
    destroyBuffer(dev, r.cellLists);
    destroyBuffer(dev, r.cellTable);
    destroyBuffer(dev, r.markings);
    destroyBuffer(dev, r.segments);
}

gpu::FrameUniforms frameUniforms(const Renderer& r, const Camera& cam, VkExtent2D size, uint32_t outputKind,
                                 uint32_t variant) {
    CameraBasis b = cameraBasis(cam);
    gpu::FrameUniforms u = r.sceneUniforms;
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
