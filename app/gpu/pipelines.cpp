#include "gpu/pipelines.h"

#include <cstdint>

#include "layout.h"
#include "gpu/resources.h"
#include "gpu/vk_check.h"

namespace tarmac {

namespace {
#include "spirv.h"

VkShaderModule createModule(const Device& dev, const uint32_t* words, size_t bytes) {
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = bytes;
    ci.pCode = words;
    VkShaderModule m;
    VK_CHECK(vkCreateShaderModule(dev.device, &ci, dev.allocator, &m));
    return m;
}

struct PipelineDesc {
    const uint32_t* vert;
    size_t vertBytes;
    const uint32_t* frag;
    size_t fragBytes;
    const VkPipelineVertexInputStateCreateInfo* vertexInput;
    bool depthTest;
    bool depthWrite;
    enum class Blend { None, Straight, Premultiplied } blend = Blend::None;
    bool writeColor = true;
    const VkSpecializationInfo* specialization = nullptr; // both stages
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    // The target's ground stencil bits: tested (markings), set (ground) or cleared (raised).
    enum class Stencil { None, TestGround, SetGround, ClearGround } stencil = Stencil::None;
    uint32_t stencilBits = 0;
};

VkPipeline build(const Device& dev, VkPipelineLayout layout, const PipelineDesc& d, VkFormat format,
                 VkSampleCountFlagBits samples, VkFormat depthFormat) {
    VkShaderModule vert = createModule(dev, d.vert, d.vertBytes);
    VkShaderModule frag = createModule(dev, d.frag, d.fragBytes);
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vert;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = frag;
    stages[1].pName = "main";
    stages[0].pSpecializationInfo = stages[1].pSpecializationInfo = d.specialization;
    VkPipelineVertexInputStateCreateInfo noInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = d.topology;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = samples;
    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = d.writeColor ? 0xF : 0;
    if (d.blend == PipelineDesc::Blend::Straight) { // the text overlay
        blendAttachment.blendEnable = VK_TRUE;
        blendAttachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        blendAttachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        blendAttachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        blendAttachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    } else if (d.blend == PipelineDesc::Blend::Premultiplied) { // markings over the host's image
        blendAttachment.blendEnable = VK_TRUE;
        blendAttachment.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
        blendAttachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        blendAttachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        blendAttachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = d.depthTest && depthFormat != VK_FORMAT_UNDEFINED;
    depth.depthWriteEnable = d.depthWrite && depth.depthTestEnable;
    depth.depthCompareOp = VK_COMPARE_OP_GREATER; // set per view: the host's depth convention
    if (d.stencil != PipelineDesc::Stencil::None && d.stencilBits != 0 && hasStencil(depthFormat)) {
        VkStencilOpState op{};
        op.failOp = op.depthFailOp = VK_STENCIL_OP_KEEP;
        if (d.stencil == PipelineDesc::Stencil::TestGround) {
            op.passOp = VK_STENCIL_OP_KEEP;
            op.compareOp = VK_COMPARE_OP_EQUAL;
            op.compareMask = op.reference = d.stencilBits;
        } else {
            op.passOp = VK_STENCIL_OP_REPLACE;
            op.compareOp = VK_COMPARE_OP_ALWAYS;
            op.writeMask = d.stencilBits;
            op.reference = d.stencil == PipelineDesc::Stencil::SetGround ? d.stencilBits : 0;
        }
        depth.stencilTestEnable = VK_TRUE;
        depth.front = depth.back = op;
    }
    // Core in Vulkan 1.3: the compare op follows each view's projection (reversed or not).
    VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                      VK_DYNAMIC_STATE_DEPTH_COMPARE_OP};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 3;
    dynamic.pDynamicStates = dynamicStates;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &format;
    rendering.depthAttachmentFormat = depthFormat;
    if (hasStencil(depthFormat)) rendering.stencilAttachmentFormat = depthFormat; // the host's rendering binds both

    VkGraphicsPipelineCreateInfo pci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    pci.stageCount = 2;
    pci.pStages = stages;
    pci.pVertexInputState = d.vertexInput ? d.vertexInput : &noInput;
    pci.pInputAssemblyState = &assembly;
    pci.pViewportState = &viewport;
    pci.pRasterizationState = &raster;
    pci.pMultisampleState = &multisample;
    pci.pDepthStencilState = &depth;
    pci.pColorBlendState = &blend;
    pci.pDynamicState = &dynamic;
    pci.layout = layout;
    VkPipeline pipeline;
    VK_CHECK(vkCreateGraphicsPipelines(dev.device, dev.pipelineCache, 1, &pci, dev.allocator, &pipeline));
    vkDestroyShaderModule(dev.device, frag, dev.allocator);
    vkDestroyShaderModule(dev.device, vert, dev.allocator);
    return pipeline;
}
} // namespace

VkPipeline createMarkingPipeline(const Device& dev, VkPipelineLayout layout, const TargetFormat& target,
                                 MarkingShader shader, TileClass tiles) {
    PipelineDesc d{spv_fullscreen_vert, sizeof spv_fullscreen_vert, spv_markings_frag, sizeof spv_markings_frag,
                   nullptr, true, false};
    if (target.output == PassOutput::BlendOver) d.blend = PipelineDesc::Blend::Premultiplied;
    d.stencil = PipelineDesc::Stencil::TestGround;
    d.stencilBits = target.groundStencil;
    const bool fillsWhole = tiles == TileClass::ReachedFillsWhole || tiles == TileClass::ReachedFillsWholePoints;
    const bool points = tiles == TileClass::ReachedPoints || tiles == TileClass::ReachedFillsWholePoints;
    const bool reached =
        tiles == TileClass::Reached || tiles == TileClass::ReachedPoints || fillsWhole || tiles == TileClass::Draped;
    auto b = [](bool v) { return v ? VK_TRUE : VK_FALSE; };
    const VkBool32 constants[6] = {b(reached), b(points), b(!reached), b(tiles == TileClass::Sky),
                                   b(tiles == TileClass::Filled), b(fillsWhole)};
    VkSpecializationMapEntry entries[6];
    const uint32_t ids[6] = {gpu::kSpecEvaluateMarkings, gpu::kSpecPointTiles, gpu::kSpecRectTiles,
                             gpu::kSpecSkyRects,         gpu::kSpecFillsOnly,   gpu::kSpecFillsWhole};
    for (uint32_t i = 0; i < 6; ++i) entries[i] = {ids[i], i * uint32_t(sizeof(VkBool32)), sizeof(VkBool32)};
    const VkSpecializationInfo specialization{6, entries, sizeof constants, constants};
    switch (shader) {
    case MarkingShader::Tarmac:
        d.vert = spv_tiles_vert, d.vertBytes = sizeof spv_tiles_vert;
        d.specialization = &specialization;
        if (points) d.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
        if (tiles == TileClass::Sky) d.frag = spv_sky_frag, d.fragBytes = sizeof spv_sky_frag;
        if (tiles == TileClass::Draped) d.frag = spv_markings_draped_frag, d.fragBytes = sizeof spv_markings_draped_frag;
        break;
    case MarkingShader::Seed: d.frag = spv_seed_frag, d.fragBytes = sizeof spv_seed_frag; break;
    case MarkingShader::Empty: d.frag = spv_empty_frag, d.fragBytes = sizeof spv_empty_frag; break;
    case MarkingShader::Bitmap: d.frag = spv_bitmap_frag, d.fragBytes = sizeof spv_bitmap_frag; break;
    }
    return build(dev, layout, d, target.color, target.samples, target.depth);
}

VkPipeline createGroundPipeline(const Device& dev, VkPipelineLayout layout, GroundKind kind, const TargetFormat& target,
                                bool clipBelow) {
    VkVertexInputBindingDescription binding{0, sizeof(gpu::GroundVertex), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attributes[2] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(gpu::GroundVertex, position))},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(gpu::GroundVertex, uv))}};
    VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    input.vertexBindingDescriptionCount = 1;
    input.pVertexBindingDescriptions = &binding;
    input.vertexAttributeDescriptionCount = 2;
    input.pVertexAttributeDescriptions = attributes;
    bool depthTested = kind != GroundKind::Flat;
    PipelineDesc d{spv_ground_vert, sizeof spv_ground_vert, spv_ground_frag, sizeof spv_ground_frag, &input, depthTested,
                   depthTested};
    d.stencil = kind == GroundKind::Raised ? PipelineDesc::Stencil::ClearGround : PipelineDesc::Stencil::SetGround;
    if (clipBelow && dev.clipDistance) d.vert = spv_ground_clipped_vert, d.vertBytes = sizeof spv_ground_clipped_vert;
    d.stencilBits = target.groundStencil;
    // Into a coverage or premultiplied target the ground writes depth only: what it hides
    // reads 0, and the markings there are written, not blended, so a colour under them
    // would be lost where they are translucent.
    d.writeColor = target.output == PassOutput::BlendOver;
    return build(dev, layout, d, target.color, target.samples, target.depth);
}

VkPipeline createOverlayPipeline(const Device& dev, VkPipelineLayout layout, VkFormat format) {
    VkVertexInputBindingDescription binding{0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attr{0, 0, VK_FORMAT_R32G32_SFLOAT, 0};
    VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    input.vertexBindingDescriptionCount = 1;
    input.pVertexBindingDescriptions = &binding;
    input.vertexAttributeDescriptionCount = 1;
    input.pVertexAttributeDescriptions = &attr;
    PipelineDesc d{spv_overlay_vert, sizeof spv_overlay_vert, spv_overlay_frag, sizeof spv_overlay_frag, &input, false,
                   false, PipelineDesc::Blend::Straight};
    return build(dev, layout, d, format, VK_SAMPLE_COUNT_1_BIT, VK_FORMAT_UNDEFINED);
}

} // namespace tarmac
