#include "window/overlay.h"

#include <cstring>
#include <vector>

#include "layout.h"
#include "gpu/barriers.h"
#include "gpu/render_pass.h"
#include "gpu/pipelines.h"
#include "gpu/vk_check.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace tarmac {

namespace {

constexpr size_t kMaxVertices = 60000;
constexpr float kScale = 2.0f;

} // namespace

void createOverlay(const Device& dev, Overlay& o) {
    VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::OverlayPush)};
    VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    li.pushConstantRangeCount = 1;
    li.pPushConstantRanges = &range;
    VK_CHECK(vkCreatePipelineLayout(dev.device, &li, nullptr, &o.layout));
    o.pipeline = createOverlayPipeline(dev, o.layout, VK_FORMAT_R8G8B8A8_SRGB);
    for (Buffer& b : o.vertices) b = createHostBuffer(dev, kMaxVertices * 2 * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
}

void destroyOverlay(const Device& dev, Overlay& o) {
    for (Buffer& b : o.vertices) destroyBuffer(dev, b);
    vkDestroyPipeline(dev.device, o.pipeline, nullptr);
    vkDestroyPipelineLayout(dev.device, o.layout, nullptr);
}

void setOverlayText(Overlay& o, uint32_t slot, const std::string& text) {
    // stb_easy_font writes quads of 4 vertices (x, y, z, rgba: 16 bytes each); they
    // become two triangles each, in pixels scaled up for legibility.
    std::vector<char> buffer(kMaxVertices / 6 * 4 * 16);
    std::vector<char> copy(text.begin(), text.end());
    copy.push_back('\0');
    unsigned char white[4] = {255, 255, 255, 255};
    int quads = stb_easy_font_print(0, 0, copy.data(), white, buffer.data(), int(buffer.size()));
    auto* out = static_cast<float*>(o.vertices[slot].mapped);
    uint32_t n = 0;
    for (int q = 0; q < quads; ++q) {
        const char* v = buffer.data() + size_t(q) * 64;
        float xy[4][2];
        for (int k = 0; k < 4; ++k) std::memcpy(xy[k], v + k * 16, 8);
        for (int k : {0, 1, 2, 0, 2, 3}) {
            out[2 * n] = 10 + kScale * xy[k][0];
            out[2 * n + 1] = 10 + kScale * xy[k][1];
            ++n;
        }
    }
    o.vertexCount[slot] = n;
}

void recordOverlay(VkCommandBuffer cmd, const Overlay& o, uint32_t slot, const FrameTarget& target) {
    if (o.vertexCount[slot] == 0) return;
    auto barrier = [&](VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkImageLayout from,
                       VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, VkImageLayout to) {
        transition(cmd, {{target.output.image, srcStage, srcAccess, from, dstStage, dstAccess, to}});
    };
    const VkPipelineStageFlags2 attach = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkPipelineStageFlags2 transfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    const VkAccessFlags2 rw = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    // recordFrame's last barrier moved the output to TRANSFER_SRC with the transfer stage
    // as its destination, and made the marking pass's writes available. This barrier's
    // source stage is that same stage, so the two layout transitions chain (this one
    // happens after that one); the blended text then sees the marking pass's pixels.
    barrier(transfer, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, attach, rw,
            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    beginColorPass(cmd, target.output.view, target.extent, VK_ATTACHMENT_LOAD_OP_LOAD);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, o.pipeline);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &o.vertices[slot].buffer, &offset);
    // A dark shadow under white text keeps it legible on sky and on markings.
    glm::vec2 viewport(float(target.extent.width), float(target.extent.height));
    gpu::OverlayPush shadow{{0, 0, 0, 0.8f}, viewport, {2, 2}};
    gpu::OverlayPush text{{1, 1, 1, 1}, viewport, {0, 0}};
    for (const gpu::OverlayPush* p : {&shadow, &text}) {
        vkCmdPushConstants(cmd, o.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::OverlayPush), p);
        vkCmdDraw(cmd, o.vertexCount[slot], 1, 0, 0);
    }
    vkCmdEndRendering(cmd);
    barrier(attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, transfer,
            VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

} // namespace tarmac
