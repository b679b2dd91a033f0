// Every Vulkan call tarmac makes goes through function pointers loaded from the
// vkGetInstanceProcAddr of whoever made the instance: the host's own (a host with its own
// loader, or one that layers its device), or the Vulkan loader tarmac links. Each call
// finds its table by the dispatchable handle it is made on (the loader's dispatch pointer,
// its first word, the key layers use too), so one process may hold several instances and
// devices, the host's and tarmac's own. Force-included into every layer (app/CMakeLists.txt),
// with VK_NO_PROTOTYPES: the vkXxx names below are macros onto those tables.
#pragma once
#ifndef VK_NO_PROTOTYPES
#define VK_NO_PROTOTYPES
#endif
#include <vulkan/vulkan.h>

// The linked loader's entry point, the one function tarmac calls by name.
extern "C" VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance, const char* name);

// Functions without a dispatchable handle (before any instance exists).
#define TARMAC_VK_GLOBAL_FUNCTIONS(X) \
    X(vkCreateInstance) \
    X(vkEnumerateInstanceExtensionProperties) \
    X(vkEnumerateInstanceLayerProperties)

// Functions of an instance or its physical devices.
#define TARMAC_VK_INSTANCE_FUNCTIONS(X) \
    X(vkCreateDevice) \
    X(vkDestroyInstance) \
    X(vkDestroySurfaceKHR) \
    X(vkEnumerateDeviceLayerProperties) \
    X(vkEnumeratePhysicalDevices) \
    X(vkGetDeviceProcAddr) \
    X(vkGetPhysicalDeviceFeatures) \
    X(vkGetPhysicalDeviceFeatures2) \
    X(vkGetPhysicalDeviceFormatProperties) \
    X(vkGetPhysicalDeviceImageFormatProperties) \
    X(vkGetPhysicalDeviceMemoryProperties) \
    X(vkGetPhysicalDeviceProperties) \
    X(vkGetPhysicalDeviceProperties2) \
    X(vkGetPhysicalDeviceQueueFamilyProperties) \
    X(vkGetPhysicalDeviceSurfaceCapabilitiesKHR) \
    X(vkGetPhysicalDeviceSurfaceFormatsKHR) \
    X(vkGetPhysicalDeviceSurfacePresentModesKHR) \
    X(vkGetPhysicalDeviceSurfaceSupportKHR)

// Functions of a device, its queues and command buffers.
#define TARMAC_VK_DEVICE_FUNCTIONS(X) \
    X(vkAcquireNextImageKHR) \
    X(vkAllocateCommandBuffers) \
    X(vkAllocateDescriptorSets) \
    X(vkAllocateMemory) \
    X(vkBeginCommandBuffer) \
    X(vkBindBufferMemory) \
    X(vkBindImageMemory) \
    X(vkCmdBeginRendering) \
    X(vkCmdBindDescriptorSets) \
    X(vkCmdBindIndexBuffer) \
    X(vkCmdBindPipeline) \
    X(vkCmdBindVertexBuffers) \
    X(vkCmdBlitImage) \
    X(vkCmdClearColorImage) \
    X(vkCmdCopyBuffer) \
    X(vkCmdCopyBufferToImage) \
    X(vkCmdCopyImageToBuffer) \
    X(vkCmdDraw) \
    X(vkCmdDrawIndexed) \
    X(vkCmdEndRendering) \
    X(vkCmdExecuteCommands) \
    X(vkCmdFillBuffer) \
    X(vkCmdPipelineBarrier2) \
    X(vkCmdPushConstants) \
    X(vkCmdResetQueryPool) \
    X(vkCmdSetDepthCompareOp) \
    X(vkCmdSetScissor) \
    X(vkCmdSetViewport) \
    X(vkCmdWriteTimestamp2) \
    X(vkCreateBuffer) \
    X(vkCreateCommandPool) \
    X(vkCreateDescriptorPool) \
    X(vkCreateDescriptorSetLayout) \
    X(vkCreateFence) \
    X(vkCreateGraphicsPipelines) \
    X(vkCreateImage) \
    X(vkCreateImageView) \
    X(vkCreatePipelineLayout) \
    X(vkCreateQueryPool) \
    X(vkCreateSampler) \
    X(vkCreateSemaphore) \
    X(vkCreateShaderModule) \
    X(vkCreateSwapchainKHR) \
    X(vkDestroyBuffer) \
    X(vkDestroyCommandPool) \
    X(vkDestroyDescriptorPool) \
    X(vkDestroyDescriptorSetLayout) \
    X(vkDestroyDevice) \
    X(vkDestroyFence) \
    X(vkDestroyImage) \
    X(vkDestroyImageView) \
    X(vkDestroyPipeline) \
    X(vkDestroyPipelineLayout) \
    X(vkDestroyQueryPool) \
    X(vkDestroySampler) \
    X(vkDestroySemaphore) \
    X(vkDestroyShaderModule) \
    X(vkDestroySwapchainKHR) \
    X(vkDeviceWaitIdle) \
    X(vkEndCommandBuffer) \
    X(vkFreeCommandBuffers) \
    X(vkFreeMemory) \
    X(vkGetBufferMemoryRequirements) \
    X(vkGetDeviceQueue) \
    X(vkGetImageMemoryRequirements) \
    X(vkGetQueryPoolResults) \
    X(vkGetSwapchainImagesKHR) \
    X(vkMapMemory) \
    X(vkQueuePresentKHR) \
    X(vkQueueSubmit2) \
    X(vkQueueWaitIdle) \
    X(vkResetCommandBuffer) \
    X(vkResetFences) \
    X(vkUnmapMemory) \
    X(vkUpdateDescriptorSets) \
    X(vkWaitForFences)

namespace tarmac::vkd {

#define TARMAC_VK_MEMBER(name) PFN_##name name = nullptr;
struct Globals {
    TARMAC_VK_GLOBAL_FUNCTIONS(TARMAC_VK_MEMBER)
};
struct Table {
    TARMAC_VK_INSTANCE_FUNCTIONS(TARMAC_VK_MEMBER)
    TARMAC_VK_DEVICE_FUNCTIONS(TARMAC_VK_MEMBER)
};
#undef TARMAC_VK_MEMBER

// The loader tarmac links, for what comes before an instance.
const Globals& globals();
// The table of the instance or device `handle` belongs to; throws std::logic_error for a
// handle of an instance or device never registered.
const Table& of(const void* handle);
// Loads an instance's functions through `getInstanceProcAddr` (null: the linked loader's);
// its physical devices share its table.
void registerInstance(VkInstance instance, PFN_vkGetInstanceProcAddr getInstanceProcAddr);
// Loads a device's functions through its instance's vkGetDeviceProcAddr; its queues and
// command buffers share its table.
void registerDevice(VkInstance instance, VkDevice device);

} // namespace tarmac::vkd

#define vkCreateInstance(...) (::tarmac::vkd::globals().vkCreateInstance(__VA_ARGS__))
#define vkEnumerateInstanceExtensionProperties(...) (::tarmac::vkd::globals().vkEnumerateInstanceExtensionProperties(__VA_ARGS__))
#define vkEnumerateInstanceLayerProperties(...) (::tarmac::vkd::globals().vkEnumerateInstanceLayerProperties(__VA_ARGS__))
#define vkAcquireNextImageKHR(handle, ...) (::tarmac::vkd::of(handle).vkAcquireNextImageKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkAllocateCommandBuffers(handle, ...) (::tarmac::vkd::of(handle).vkAllocateCommandBuffers(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkAllocateDescriptorSets(handle, ...) (::tarmac::vkd::of(handle).vkAllocateDescriptorSets(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkAllocateMemory(handle, ...) (::tarmac::vkd::of(handle).vkAllocateMemory(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkBeginCommandBuffer(handle, ...) (::tarmac::vkd::of(handle).vkBeginCommandBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkBindBufferMemory(handle, ...) (::tarmac::vkd::of(handle).vkBindBufferMemory(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkBindImageMemory(handle, ...) (::tarmac::vkd::of(handle).vkBindImageMemory(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdBeginRendering(handle, ...) (::tarmac::vkd::of(handle).vkCmdBeginRendering(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdBindDescriptorSets(handle, ...) (::tarmac::vkd::of(handle).vkCmdBindDescriptorSets(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdBindIndexBuffer(handle, ...) (::tarmac::vkd::of(handle).vkCmdBindIndexBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdBindPipeline(handle, ...) (::tarmac::vkd::of(handle).vkCmdBindPipeline(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdBindVertexBuffers(handle, ...) (::tarmac::vkd::of(handle).vkCmdBindVertexBuffers(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdBlitImage(handle, ...) (::tarmac::vkd::of(handle).vkCmdBlitImage(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdClearColorImage(handle, ...) (::tarmac::vkd::of(handle).vkCmdClearColorImage(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdCopyBuffer(handle, ...) (::tarmac::vkd::of(handle).vkCmdCopyBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdCopyBufferToImage(handle, ...) (::tarmac::vkd::of(handle).vkCmdCopyBufferToImage(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdCopyImageToBuffer(handle, ...) (::tarmac::vkd::of(handle).vkCmdCopyImageToBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdDraw(handle, ...) (::tarmac::vkd::of(handle).vkCmdDraw(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdDrawIndexed(handle, ...) (::tarmac::vkd::of(handle).vkCmdDrawIndexed(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdEndRendering(handle, ...) (::tarmac::vkd::of(handle).vkCmdEndRendering(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdExecuteCommands(handle, ...) (::tarmac::vkd::of(handle).vkCmdExecuteCommands(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdFillBuffer(handle, ...) (::tarmac::vkd::of(handle).vkCmdFillBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdPipelineBarrier2(handle, ...) (::tarmac::vkd::of(handle).vkCmdPipelineBarrier2(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdPushConstants(handle, ...) (::tarmac::vkd::of(handle).vkCmdPushConstants(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdResetQueryPool(handle, ...) (::tarmac::vkd::of(handle).vkCmdResetQueryPool(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdSetDepthCompareOp(handle, ...) (::tarmac::vkd::of(handle).vkCmdSetDepthCompareOp(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdSetScissor(handle, ...) (::tarmac::vkd::of(handle).vkCmdSetScissor(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdSetViewport(handle, ...) (::tarmac::vkd::of(handle).vkCmdSetViewport(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCmdWriteTimestamp2(handle, ...) (::tarmac::vkd::of(handle).vkCmdWriteTimestamp2(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateBuffer(handle, ...) (::tarmac::vkd::of(handle).vkCreateBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateCommandPool(handle, ...) (::tarmac::vkd::of(handle).vkCreateCommandPool(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateDescriptorPool(handle, ...) (::tarmac::vkd::of(handle).vkCreateDescriptorPool(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateDescriptorSetLayout(handle, ...) (::tarmac::vkd::of(handle).vkCreateDescriptorSetLayout(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateDevice(handle, ...) (::tarmac::vkd::of(handle).vkCreateDevice(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateFence(handle, ...) (::tarmac::vkd::of(handle).vkCreateFence(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateGraphicsPipelines(handle, ...) (::tarmac::vkd::of(handle).vkCreateGraphicsPipelines(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateImage(handle, ...) (::tarmac::vkd::of(handle).vkCreateImage(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateImageView(handle, ...) (::tarmac::vkd::of(handle).vkCreateImageView(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreatePipelineLayout(handle, ...) (::tarmac::vkd::of(handle).vkCreatePipelineLayout(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateQueryPool(handle, ...) (::tarmac::vkd::of(handle).vkCreateQueryPool(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateSampler(handle, ...) (::tarmac::vkd::of(handle).vkCreateSampler(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateSemaphore(handle, ...) (::tarmac::vkd::of(handle).vkCreateSemaphore(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateShaderModule(handle, ...) (::tarmac::vkd::of(handle).vkCreateShaderModule(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkCreateSwapchainKHR(handle, ...) (::tarmac::vkd::of(handle).vkCreateSwapchainKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyBuffer(handle, ...) (::tarmac::vkd::of(handle).vkDestroyBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyCommandPool(handle, ...) (::tarmac::vkd::of(handle).vkDestroyCommandPool(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyDescriptorPool(handle, ...) (::tarmac::vkd::of(handle).vkDestroyDescriptorPool(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyDescriptorSetLayout(handle, ...) (::tarmac::vkd::of(handle).vkDestroyDescriptorSetLayout(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyDevice(handle, ...) (::tarmac::vkd::of(handle).vkDestroyDevice(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyFence(handle, ...) (::tarmac::vkd::of(handle).vkDestroyFence(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyImage(handle, ...) (::tarmac::vkd::of(handle).vkDestroyImage(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyImageView(handle, ...) (::tarmac::vkd::of(handle).vkDestroyImageView(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyInstance(handle, ...) (::tarmac::vkd::of(handle).vkDestroyInstance(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyPipeline(handle, ...) (::tarmac::vkd::of(handle).vkDestroyPipeline(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyPipelineLayout(handle, ...) (::tarmac::vkd::of(handle).vkDestroyPipelineLayout(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyQueryPool(handle, ...) (::tarmac::vkd::of(handle).vkDestroyQueryPool(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroySampler(handle, ...) (::tarmac::vkd::of(handle).vkDestroySampler(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroySemaphore(handle, ...) (::tarmac::vkd::of(handle).vkDestroySemaphore(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroyShaderModule(handle, ...) (::tarmac::vkd::of(handle).vkDestroyShaderModule(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroySurfaceKHR(handle, ...) (::tarmac::vkd::of(handle).vkDestroySurfaceKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDestroySwapchainKHR(handle, ...) (::tarmac::vkd::of(handle).vkDestroySwapchainKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkDeviceWaitIdle(handle, ...) (::tarmac::vkd::of(handle).vkDeviceWaitIdle(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkEndCommandBuffer(handle, ...) (::tarmac::vkd::of(handle).vkEndCommandBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkEnumerateDeviceLayerProperties(handle, ...) (::tarmac::vkd::of(handle).vkEnumerateDeviceLayerProperties(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkEnumeratePhysicalDevices(handle, ...) (::tarmac::vkd::of(handle).vkEnumeratePhysicalDevices(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkFreeCommandBuffers(handle, ...) (::tarmac::vkd::of(handle).vkFreeCommandBuffers(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkFreeMemory(handle, ...) (::tarmac::vkd::of(handle).vkFreeMemory(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetBufferMemoryRequirements(handle, ...) (::tarmac::vkd::of(handle).vkGetBufferMemoryRequirements(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetDeviceProcAddr(handle, ...) (::tarmac::vkd::of(handle).vkGetDeviceProcAddr(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetDeviceQueue(handle, ...) (::tarmac::vkd::of(handle).vkGetDeviceQueue(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetImageMemoryRequirements(handle, ...) (::tarmac::vkd::of(handle).vkGetImageMemoryRequirements(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceFeatures(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceFeatures(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceFeatures2(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceFeatures2(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceFormatProperties(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceFormatProperties(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceImageFormatProperties(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceImageFormatProperties(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceMemoryProperties(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceMemoryProperties(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceProperties(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceProperties(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceProperties2(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceProperties2(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceQueueFamilyProperties(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceQueueFamilyProperties(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceSurfaceCapabilitiesKHR(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceSurfaceCapabilitiesKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceSurfaceFormatsKHR(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceSurfaceFormatsKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceSurfacePresentModesKHR(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceSurfacePresentModesKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetPhysicalDeviceSurfaceSupportKHR(handle, ...) (::tarmac::vkd::of(handle).vkGetPhysicalDeviceSurfaceSupportKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetQueryPoolResults(handle, ...) (::tarmac::vkd::of(handle).vkGetQueryPoolResults(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkGetSwapchainImagesKHR(handle, ...) (::tarmac::vkd::of(handle).vkGetSwapchainImagesKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkMapMemory(handle, ...) (::tarmac::vkd::of(handle).vkMapMemory(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkQueuePresentKHR(handle, ...) (::tarmac::vkd::of(handle).vkQueuePresentKHR(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkQueueSubmit2(handle, ...) (::tarmac::vkd::of(handle).vkQueueSubmit2(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkQueueWaitIdle(handle, ...) (::tarmac::vkd::of(handle).vkQueueWaitIdle(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkResetCommandBuffer(handle, ...) (::tarmac::vkd::of(handle).vkResetCommandBuffer(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkResetFences(handle, ...) (::tarmac::vkd::of(handle).vkResetFences(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkUnmapMemory(handle, ...) (::tarmac::vkd::of(handle).vkUnmapMemory(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkUpdateDescriptorSets(handle, ...) (::tarmac::vkd::of(handle).vkUpdateDescriptorSets(handle __VA_OPT__(, ) __VA_ARGS__))
#define vkWaitForFences(handle, ...) (::tarmac::vkd::of(handle).vkWaitForFences(handle __VA_OPT__(, ) __VA_ARGS__))
