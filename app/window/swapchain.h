// The window's swapchain: images, and one present semaphore per image (an image's
// semaphore is only reused once that image comes back from the presentation engine).
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "gpu/device.h"

namespace tarmac {

struct Swapchain {
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    std::vector<VkImage> images;
    std::vector<VkSemaphore> presentReady; // per image: signalled by the frame's submit
};

// Creates (or re-creates, retiring `sc`'s old swapchain) for a framebuffer of `wanted`
// pixels. FIFO when `vsync`, else MAILBOX or IMMEDIATE where offered.
void createSwapchain(const Device& dev, VkExtent2D wanted, bool vsync, Swapchain& sc);
void destroySwapchain(const Device& dev, Swapchain& sc);

} // namespace tarmac
