#include "gpu/device.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "gpu/memory_pool.h"
#include "gpu/owner.h"
#include "gpu/resources.h"
#include "gpu/vk_check.h"
#include "gpu/vk_dispatch.h"
#include "layout.h"

namespace tarmac {

namespace {

const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* stats = static_cast<ValidationStats*>(user);
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        stats->errors++;
        std::fprintf(stderr, "validation error: %s\n", data->pMessage);
    } else if ((severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) &&
               !(type & VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT)) {
        // General warnings are the loader's notes (such as layers added from the
        // environment), not faults of ours.
        stats->warnings++;
        std::fprintf(stderr, "validation warning: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

bool hasInstanceExtension(const char* name) {
    uint32_t n = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> exts(n);
    vkEnumerateInstanceExtensionProperties(nullptr, &n, exts.data());
    for (const VkExtensionProperties& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

// Layers named in VK_INSTANCE_LAYERS are loaded by the loader, not by us; the loader
// reports the layers active on an instance through the (otherwise deprecated) device
// layer query, which is what proves the validation layer really runs.
bool layerActive(VkPhysicalDevice gpu, const char* name) {
    uint32_t n = 0;
    vkEnumerateDeviceLayerProperties(gpu, &n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateDeviceLayerProperties(gpu, &n, layers.data());
    for (const VkLayerProperties& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

int score(VkPhysicalDevice gpu) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(gpu, &p);
    if (p.apiVersion < VK_API_VERSION_1_3) return -1;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vkGetPhysicalDeviceFeatures2(gpu, &f);
    if (!f13.dynamicRendering || !f13.synchronization2 || !f.features.fragmentStoresAndAtomics) return -1;
    switch (p.deviceType) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 2;
    default: return 1;
    }
}

} // namespace

void createDevice(Device& dev, const DeviceOptions& options) {
    std::vector<const char*> exts = options.instanceExtensions;
    bool debugUtils = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils) exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tarmac";
    app.apiVersion = VK_API_VERSION_1_3;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onDebugMessage;
    messengerInfo.pUserData = dev.validation.get();

    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pNext = debugUtils ? &messengerInfo : nullptr; // also catches instance creation itself
    ici.pApplicationInfo = &app;
    ici.enabledExtensionCount = uint32_t(exts.size());
    ici.ppEnabledExtensionNames = exts.data();
    VkResult r = vkCreateInstance(&ici, nullptr, &dev.instance);
    if (r != VK_SUCCESS) throw std::runtime_error(std::string("cannot create a Vulkan instance: ") + vkResultName(r));
    vkd::registerInstance(dev.instance, nullptr); // the linked loader's functions
    if (debugUtils) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(dev.instance, "vkCreateDebugUtilsMessengerEXT"));
        VK_CHECK(create(dev.instance, &messengerInfo, nullptr, &dev.messenger));
    }

    if (options.makeSurface) dev.surface = options.makeSurface(dev.instance);
    uint32_t n = 0;
    vkEnumeratePhysicalDevices(dev.instance, &n, nullptr);
    std::vector<VkPhysicalDevice> gpus(n);
    vkEnumeratePhysicalDevices(dev.instance, &n, gpus.data());
    int best = -1;
    for (VkPhysicalDevice g : gpus)
        if (int s = score(g); s > best) best = s, dev.physical = g;
    if (best < 0) throw std::runtime_error("no Vulkan 1.3 device with dynamic rendering and synchronization2");
    dev.validationActive = layerActive(dev.physical, kValidationLayer);

    dev.driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &dev.driver};
    vkGetPhysicalDeviceProperties2(dev.physical, &p2);
    dev.properties = p2.properties;
    vkGetPhysicalDeviceMemoryProperties(dev.physical, &dev.memory);
    VkPhysicalDeviceFeatures features;
    vkGetPhysicalDeviceFeatures(dev.physical, &features);
    dev.anisotropy = features.samplerAnisotropy == VK_TRUE;
    dev.robustBufferAccess = features.robustBufferAccess == VK_TRUE;
    dev.largePoints = features.largePoints == VK_TRUE;
    dev.clipDistance = features.shaderClipDistance == VK_TRUE;

    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical, &n, families.data());
    dev.queueFamily = UINT32_MAX;
    for (uint32_t i = 0; i < n; ++i) {
        VkBool32 present = VK_TRUE;
        if (dev.surface) vkGetPhysicalDeviceSurfaceSupportKHR(dev.physical, i, dev.surface, &present);
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && families[i].timestampValidBits > 0 && present) {
            dev.queueFamily = i;
            break;
        }
    }
    if (dev.queueFamily == UINT32_MAX)
        throw std::runtime_error(dev.surface ? "no graphics queue with timestamps that presents to the window"
                                             : "no graphics queue with timestamps");

    float priority = 1;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = dev.queueFamily;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
    f12.hostQueryReset = VK_TRUE;
    std::vector<const char*> devExts;
    if (dev.surface) devExts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    // The marking pass counts its work with atomics when asked (PassStats).
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
    f2.features.fragmentStoresAndAtomics = VK_TRUE;
    // The bitmap method samples its texture with anisotropic filtering where the device has it.
    f2.features.samplerAnisotropy = dev.anisotropy ? VK_TRUE : VK_FALSE;
    // The shaders bound every index they read from a buffer themselves; robust access is
    // the device's guard behind them, for a mistake they do not anticipate.
    f2.features.robustBufferAccess = dev.robustBufferAccess ? VK_TRUE : VK_FALSE;
    // Screen tiles drawn as points (pointTiles).
    f2.features.largePoints = dev.largePoints ? VK_TRUE : VK_FALSE;
    // Raised geometry cut at the ground plane per sample, not per pixel.
    f2.features.shaderClipDistance = dev.clipDistance ? VK_TRUE : VK_FALSE;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = uint32_t(devExts.size());
    dci.ppEnabledExtensionNames = devExts.data();
    VK_CHECK(vkCreateDevice(dev.physical, &dci, nullptr, &dev.device));
    vkd::registerDevice(dev.instance, dev.device);
    dev.memoryPool = std::make_shared<MemoryPool>(dev);
    vkGetDeviceQueue(dev.device, dev.queueFamily, 0, &dev.queue);

    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = dev.queueFamily;
    VK_CHECK(vkCreateCommandPool(dev.device, &pci, nullptr, &dev.commandPool));
}

void destroyDevice(Device& dev) {
    dev.memoryPool.reset(); // its blocks go before the device
    if (dev.device) {
        vkDestroyCommandPool(dev.device, dev.commandPool, nullptr);
        vkDestroyDevice(dev.device, nullptr);
    }
    if (dev.surface) vkDestroySurfaceKHR(dev.instance, dev.surface, nullptr);
    dev.surface = VK_NULL_HANDLE;
    if (dev.messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(dev.instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(dev.instance, dev.messenger, nullptr);
    }
    if (dev.instance) vkDestroyInstance(dev.instance, nullptr);
    dev.device = VK_NULL_HANDLE;
    dev.messenger = VK_NULL_HANDLE;
    dev.instance = VK_NULL_HANDLE;
}

std::string deviceIdentity(const Device& dev) {
    return std::string(dev.properties.deviceName) + " / " + dev.driver.driverName + " " + dev.driver.driverInfo;
}

void keepStaging(const Device& dev, Buffer& staging) {
    if (!dev.deferred) return;
    dev.deferred->staging.push_back(new Buffer(staging));
    staging = Buffer{};
}

VkCommandBuffer beginOneShot(const Device& dev) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = dev.commandPool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(dev.device, &ai, &cmd));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    return cmd;
}

void endOneShot(const Device& dev, VkCommandBuffer cmd) {
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    VkFence fence = VK_NULL_HANDLE;
    // Also when a call below throws: the queue is drained before the buffer is freed.
    ScopeExit release([&] {
        vkQueueWaitIdle(dev.queue);
        vkDestroyFence(dev.device, fence, dev.allocator);
        vkFreeCommandBuffers(dev.device, dev.commandPool, 1, &cmd);
    });
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(dev.device, &fci, dev.allocator, &fence));
    VK_CHECK(vkQueueSubmit2(dev.queue, 1, &si, fence));
    // Bounded: a hung GPU is an error the run reports, not a process that never ends.
    VkResult waited = vkWaitForFences(dev.device, 1, &fence, VK_TRUE, 120'000'000'000ull);
    if (waited == VK_TIMEOUT) throw std::runtime_error("a one-time submission did not finish within 120 s (GPU hang)");
    VK_CHECK(waited);
}

bool pointTiles(const Device& dev, VkSampleCountFlagBits samples) {
    const VkPhysicalDeviceLimits& limits = dev.properties.limits;
    const float size = float(gpu::kScreenTile), lo = limits.pointSizeRange[0], hi = limits.pointSizeRange[1],
                step = limits.pointSizeGranularity;
    return dev.largePoints && size >= lo && size <= hi && (step <= 0 || std::fmod(size - lo, step) == 0) &&
           samples <= VK_SAMPLE_COUNT_8_BIT && limits.standardSampleLocations;
}

} // namespace tarmac
