// The smallest host of tarmac: its own device, ground and an aircraft-sized box, drawn
// with its own pipeline into its own colour and depth images (reversed Z), with tarmac's
// markings recorded into the same rendering. Writes one PNG.
//
//   tarmac_minimal_host OUT.png [--no-box] [SCENE.glb | SCENE.dat ICAO]
#include <cstdio>
#include <cstring>
#include <string>

#include "box_shaders.h"
#include "example_device.h"
#include "tarmac/tarmac.h"

namespace {

struct BoxPush {
    float clipFromWorld[16];
    float lo[4], hi[4], color[4];
};

VkShaderModule shaderModule(VkDevice device, const uint32_t* words, size_t bytes) {
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = bytes;
    ci.pCode = words;
    VkShaderModule m;
    if (vkCreateShaderModule(device, &ci, nullptr, &m) != VK_SUCCESS) throw std::runtime_error("vkCreateShaderModule");
    return m;
}

// The host's pipeline for its boxes: depth-tested and written, reversed Z.
VkPipeline boxPipeline(VkDevice device, VkPipelineLayout layout, VkFormat color, VkFormat depth) {
    VkShaderModule vs = shaderModule(device, box_vert, sizeof box_vert), fs = shaderModule(device, box_frag, sizeof box_frag);
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT, stages[0].module = vs, stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT, stages[1].module = fs, stages[1].pName = "main";
    VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.lineWidth = 1;
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    ds.depthTestEnable = ds.depthWriteEnable = VK_TRUE;
    ds.depthCompareOp = VK_COMPARE_OP_GREATER; // reversed Z
    VkPipelineColorBlendAttachmentState attachment{};
    attachment.colorWriteMask = 0xF;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &attachment;
    VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dyn;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &color;
    rendering.depthAttachmentFormat = depth;
    VkGraphicsPipelineCreateInfo pci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    pci.stageCount = 2, pci.pStages = stages;
    pci.pVertexInputState = &input, pci.pInputAssemblyState = &assembly, pci.pViewportState = &viewport;
    pci.pRasterizationState = &raster, pci.pMultisampleState = &ms, pci.pDepthStencilState = &ds;
    pci.pColorBlendState = &blend, pci.pDynamicState = &dynamic, pci.layout = layout;
    VkPipeline pipeline;
    VkResult r = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &pci, nullptr, &pipeline);
    vkDestroyShaderModule(device, vs, nullptr);
    vkDestroyShaderModule(device, fs, nullptr);
    if (r != VK_SUCCESS) throw std::runtime_error("vkCreateGraphicsPipelines");
    return pipeline;
}

// P V in float for the host's own geometry (the world here is within a few km).
void clipFromWorld(const tarmac::Matrix& p, const tarmac::Matrix& v, float out[16]) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += p[size_t(4 * k + r)] * v[size_t(4 * c + k)];
            out[4 * c + r] = float(s);
        }
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
        std::fprintf(argc < 2 ? stderr : stdout, "usage: tarmac_minimal_host OUT.png [--no-box] [SCENE.glb | SCENE.dat ICAO]\n");
        return argc < 2 ? 2 : 0;
    }
    std::string out = argv[1], scenePath, airport;
    bool box = true;
    for (int i = 2; i < argc; ++i) {
        if (std::strcmp(argv[i], "--no-box") == 0) box = false;
        else if (scenePath.empty()) scenePath = argv[i];
        else airport = argv[i];
    }
    return example::run("tarmac_minimal_host", [&] {
        example::Device d;
        example::createDevice(d);
        const uint32_t width = 960, height = 540;
        const VkFormat colorFormat = VK_FORMAT_R8G8B8A8_SRGB, depthFormat = VK_FORMAT_D32_SFLOAT;
        example::Image color = example::createImage(d, width, height, colorFormat,
                                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        example::Image depth = example::createImage(d, width, height, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
        VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(BoxPush)};
        VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        li.pushConstantRangeCount = 1;
        li.pPushConstantRanges = &range;
        VkPipelineLayout layout;
        vkCreatePipelineLayout(d.device, &li, nullptr, &layout);
        VkPipeline pipeline = boxPipeline(d.device, layout, colorFormat, depthFormat);
        {
            // tarmac on the host's device: a scene, and the host's target formats.
            auto ctx = tarmac::Context::create(example::hostDevice(d));
            tarmac::SceneData scene =
                scenePath.empty() ? tarmac::SceneData::defaultAirport() : tarmac::SceneData::load(scenePath, airport);
            ctx->setScene(tarmac::prepareScene(scene));
            tarmac::TargetId target = ctx->addTarget({colorFormat, depthFormat});

            // The host's camera: on the default airport's runway 09, 3 m up, looking east.
            tarmac::ViewDesc view;
            view.view = tarmac::lookAt({-1300, -4, 3}, {-1000, 0, 0.5});
            view.projection = tarmac::perspective(45, double(width) / height, 0.05, true);
            view.viewport = {{0, 0}, {width, height}};
            BoxPush ground{{}, {-3000, -3000, -10, 0}, {3000, 3000, 0, 0}, {0.09f, 0.2f, 0.07f, 1}};
            BoxPush aircraft{{}, {-1235, -6, 0, 0}, {-1215, 6, 5, 0}, {0.8f, 0.05f, 0.04f, 1}}; // standing on the centre line
            clipFromWorld(view.projection, view.view, ground.clipFromWorld);
            std::memcpy(aircraft.clipFromWorld, ground.clipFromWorld, sizeof ground.clipFromWorld);
            std::array<float, 3> sky = scene.skyColor();

            example::submitAndWait(d, [&](VkCommandBuffer cmd) {
                ctx->beginFrame(cmd, 0); // outside rendering: tarmac's uploads
                example::beginRendering(cmd, color, depth, sky, 0); // reversed Z: 0 is infinitely far
                VkViewport vp{0, 0, float(width), float(height), 0, 1};
                vkCmdSetViewport(cmd, 0, 1, &vp);
                vkCmdSetScissor(cmd, 0, 1, &view.viewport);
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                for (const BoxPush* b : {&ground, box ? &aircraft : nullptr}) {
                    if (!b) continue;
                    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof *b, b);
                    vkCmdDraw(cmd, 36, 1, 0, 0);
                }
                ctx->recordMarkings(cmd, target, view); // blended over, hidden behind the box
                example::endRendering(cmd, color);
                ctx->endFrame(cmd);
            });
            std::printf("%s: %s\n", out.c_str(), ctx->deviceName().c_str());
        } // the context goes before the device
        example::writePng(d, color, out);
        vkDestroyPipeline(d.device, pipeline, nullptr);
        vkDestroyPipelineLayout(d.device, layout, nullptr);
        example::destroyImage(d, depth);
        example::destroyImage(d, color);
        int code = example::finish(d);
        example::destroyDevice(d);
        return code;
    });
}
