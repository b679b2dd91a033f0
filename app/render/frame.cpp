#include "render/frame.h"

#include <cstring>

#include "gpu/barriers.h"
#include "gpu/render_pass.h"
#include "gpu/vk_check.h"

namespace tarmac {

namespace {

void drawGround(VkCommandBuffer cmd, const Renderer& r, const std::vector<GroundDraw>& draws, bool raised) {
    for (const GroundDraw& d : draws) {
        size_t m = materialSlot(r.ground, d.material);
        gpu::GroundPush push = r.ground.materialPush[m];
        push.raised = raised ? 1u : 0u;
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.pipelineLayout, 1, 1, &r.ground.materialSets[m], 0,
                                nullptr);
        vkCmdPushConstants(cmd, r.pipelineLayout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
        vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, 0, 0);
    }
}

} // namespace

void recordFrame(VkCommandBuffer cmd, const Renderer& r, uint32_t slot, const gpu::FrameUniforms& uniforms,
                 const FrameTarget& target) {
    std::memcpy(r.slots[slot].uniforms.mapped, &uniforms, sizeof uniforms);
    std::memset(r.slots[slot].stats.mapped, 0, sizeof(gpu::PassStats)); // the slot is idle: host order suffices
    uint32_t q = kTimestampsPerSlot * slot;
    vkCmdResetQueryPool(cmd, r.timestamps, q, kTimestampsPerSlot);
    const bool resolve = target.ground.image != VK_NULL_HANDLE;
    const VkImage ground = resolve ? target.ground.image : target.groundMsaa.image;
    const VkPipelineStageFlags2 attach = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkPipelineStageFlags2 depthStages =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    // Last frame's marking pass sampled the ground image and its copy or blit read the
    // output; this frame overwrites all of them, so only execution order matters.
    transition(cmd, {{target.groundMsaa.image, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                     {target.depth.image, depthStages, VK_ACCESS_2_NONE,
                      VK_IMAGE_LAYOUT_UNDEFINED, depthStages,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_ASPECT_DEPTH_BIT}});
    if (resolve)
        transition(cmd, {{ground, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                          VK_IMAGE_LAYOUT_UNDEFINED, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}});
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, r.timestamps, q);

    // Ground pass.
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.groundMsaa.view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    // Cleared to the ground colour, not drawn: the marking pass, which casts every ray
    // anyway, paints the sky where its ray misses the ground (a full-screen draw into the
    // multisampled image cost a third of the frame on lavapipe).
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.clearValue.color = {{uniforms.groundColor.x, uniforms.groundColor.y, uniforms.groundColor.z, 0.0f}};
    color.storeOp = resolve ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    if (resolve) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = target.ground.view;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth.view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {0.0f, 0}; // reversed Z: 0 is infinitely far
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, target.extent};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &color;
    ri.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &ri);
    setViewport(cmd, target.extent);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.pipelineLayout, 0, 1, &r.slots[slot].set, 0, nullptr);
    if (!r.flatDraws.empty() || !r.raisedDraws.empty()) {
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &r.ground.vertices.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, r.ground.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.flatPipeline);
        drawGround(cmd, r, r.flatDraws, false);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.raisedPipeline);
        drawGround(cmd, r, r.raisedDraws, true);
    }
    vkCmdEndRendering(cmd);
    vkCmdWriteTimestamp2(cmd, attach, r.timestamps, q + 1);

    // Marking pass: reads the resolved ground image, writes the output.
    transition(cmd, {{ground, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                     {target.output.image, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}});
    beginColorPass(cmd, target.output.view, target.extent, VK_ATTACHMENT_LOAD_OP_DONT_CARE); // writes every pixel
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      uniforms.outputKind == gpu::kOutputCoverage ? r.coveragePipeline : r.colorPipeline);
    if (r.extraSet)
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.pipelineLayout, 2, 1, &r.extraSet, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
    vkCmdWriteTimestamp2(cmd, attach, r.timestamps, q + 2);
    if (uniforms.collectStats)
        bufferBarrier(cmd, r.slots[slot].stats.buffer, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    transition(cmd, {{target.output.image, attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}});
}

PassTimes framePassTimes(const Device& dev, const Renderer& r, uint32_t slot) {
    uint64_t ticks[kTimestampsPerSlot];
    VK_CHECK(vkGetQueryPoolResults(dev.device, r.timestamps, kTimestampsPerSlot * slot, kTimestampsPerSlot, sizeof ticks,
                                   ticks, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    double ms = dev.properties.limits.timestampPeriod * 1e-6;
    return {double(ticks[1] - ticks[0]) * ms, double(ticks[2] - ticks[1]) * ms};
}

} // namespace tarmac
