#include "window/swapchain.h"

#include <algorithm>
#include <stdexcept>

#include "gpu/vk_check.h"

namespace tarmac {

void createSwapchain(const Device& dev, VkExtent2D wanted, bool vsync, Swapchain& sc) {
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(dev.physical, dev.surface, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw std::runtime_error("the window's swapchain images cannot be blitted to");
    uint32_t n = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(dev.physical, dev.surface, &n, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(n);
    vkGetPhysicalDeviceSurfaceFormatsKHR(dev.physical, dev.surface, &n, formats.data());
    // sRGB formats take the offscreen image's values unchanged through the blit.
    VkSurfaceFormatKHR format = formats.at(0);
    for (const VkSurfaceFormatKHR& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
            format = f;
    vkGetPhysicalDeviceSurfacePresentModesKHR(dev.physical, dev.surface, &n, nullptr);
    std::vector<VkPresentModeKHR> modes(n);
    vkGetPhysicalDeviceSurfacePresentModesKHR(dev.physical, dev.surface, &n, modes.data());
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    if (!vsync)
        for (VkPresentModeKHR m : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR})
            if (std::find(modes.begin(), modes.end(), m) != modes.end()) mode = m;

    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {
        extent.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    uint32_t count = caps.minImageCount + 1;
    if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    ci.surface = dev.surface;
    ci.minImageCount = count;
    ci.imageFormat = format.format;
    ci.imageColorSpace = format.colorSpace;
    ci.imageExtent = extent;
    ci.imageArrayLayers = 1;
    ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.preTransform = caps.currentTransform;
    ci.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    ci.presentMode = mode;
    ci.clipped = VK_TRUE;
    ci.oldSwapchain = sc.swapchain;
    VkSwapchainKHR created;
    VK_CHECK(vkCreateSwapchainKHR(dev.device, &ci, nullptr, &created));
    destroySwapchain(dev, sc);
    sc.swapchain = created;
    sc.format = format.format;
    sc.extent = extent;
    vkGetSwapchainImagesKHR(dev.device, sc.swapchain, &n, nullptr);
    sc.images.resize(n);
    vkGetSwapchainImagesKHR(dev.device, sc.swapchain, &n, sc.images.data());
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    sc.presentReady.resize(n);
    for (VkSemaphore& s : sc.presentReady) VK_CHECK(vkCreateSemaphore(dev.device, &si, nullptr, &s));
}

void destroySwapchain(const Device& dev, Swapchain& sc) {
    for (VkSemaphore s : sc.presentReady) vkDestroySemaphore(dev.device, s, nullptr);
    sc.presentReady.clear();
    sc.images.clear();
    if (sc.swapchain) vkDestroySwapchainKHR(dev.device, sc.swapchain, nullptr);
    sc.swapchain = VK_NULL_HANDLE;
}

} // namespace tarmac
