#include "gpu/render_pass.h"

namespace tarmac {

void setViewport(VkCommandBuffer cmd, VkExtent2D e) {
    VkViewport viewport{0, 0, float(e.width), float(e.height), 0, 1};
    VkRect2D scissor{{0, 0}, e};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void beginColorPass(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent, VkAttachmentLoadOp load) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = load;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, extent};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &color;
    vkCmdBeginRendering(cmd, &ri);
    setViewport(cmd, extent);
}

} // namespace tarmac
