// What the example hosts share, and what any host already has: a Vulkan 1.3 device of
// its own (with the validation layer's errors counted when it is loaded), an offscreen
// image, one-shot submission and a PNG of the result. Nothing here is tarmac's.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include "tarmac/tarmac.h"

namespace example {

struct Device {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice gpu = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    std::atomic<int> validationErrors{0};
    bool validationLoaded = false;
};

// A device with what tarmac needs enabled (dynamic rendering, synchronization2, fragment
// stores), and largePoints where the device has it; `withStores` false leaves fragment
// stores out, to see tarmac refuse it, `withLargePoints` false leaves large points out.
void createDevice(Device& d, bool withStores = true, bool withLargePoints = true);
void destroyDevice(Device& d);
// The handles tarmac::Context::create takes.
tarmac::HostDevice hostDevice(const Device& d, uint32_t framesInFlight = 1);

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0;
};
Image createImage(const Device& d, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage);
void destroyImage(const Device& d, Image& img);

// One layout transition (synchronization2), whole image.
void transition(VkCommandBuffer cmd, const Image& img, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                VkAccessFlags2 dstAccess);

// The host's frame around tarmac: colour and depth made attachments, cleared, and a
// dynamic rendering begun over the whole image; then ended, and the colour made ready to
// be read back.
void beginRendering(VkCommandBuffer cmd, const Image& color, const Image& depth, const std::array<float, 3>& clear,
                    float clearDepth);
void endRendering(VkCommandBuffer cmd, const Image& color);

// Records into a fresh command buffer with `record`, submits it, waits for it.
template <typename F> void submitAndWait(const Device& d, F&& record);
VkCommandBuffer beginCommands(const Device& d);
void endSubmitWait(const Device& d, VkCommandBuffer cmd);
template <typename F> void submitAndWait(const Device& d, F&& record) {
    VkCommandBuffer cmd = beginCommands(d);
    record(cmd);
    endSubmitWait(d, cmd);
}

// An RGBA8 colour image's pixels (the image in TRANSFER_SRC_OPTIMAL), row 0 at the top.
std::vector<uint8_t> readPixels(const Device& d, const Image& img);
// The same written as a PNG, whole or not at all.
void writePng(const Device& d, const Image& img, const std::string& path);

// Prints the device, driver and validation state; 1 when the layer reported errors.
int finish(const Device& d);

// A host program's exit code: what `body` returns, 2 on tarmac's InputError (bad input),
// 1 on any other error, each said in one line prefixed with `program`.
template <typename F> int run(const char* program, F&& body) {
    try {
        return body();
    } catch (const tarmac::InputError& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return 1;
    }
}

} // namespace example
