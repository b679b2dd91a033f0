// Vulkan instance, debug messenger, physical and logical device, one graphics queue.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tarmac {

struct ValidationStats {
    std::atomic<int> errors{0};
    std::atomic<int> warnings{0};
};

struct DeviceOptions {
    std::vector<const char*> instanceExtensions; // e.g. surface extensions for a window
    // For a window: makes the surface once the instance exists; the queue must present to it.
    std::function<VkSurfaceKHR(VkInstance)> makeSurface;
};

struct Buffer;
class MemoryPool;

// Uploads recorded for later instead of submitted at once: a scene prepared off the
// render thread records its copies into `commands` (a secondary command buffer), which
// the host's frame executes; the staging buffers live until that frame is done.
struct DeferredUploads {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer commands = VK_NULL_HANDLE; // recording while uploads are deferred
    std::vector<Buffer*> staging;              // owned: destroyed with the uploads
};

// The device tarmac renders with: created by the CLI's own host (createDevice), or
// wrapped around a host's handles by the library (tarmac::Context).
struct Device {
    VkInstance instance = VK_NULL_HANDLE;
    VkSurfaceKHR surface = VK_NULL_HANDLE; // only with a window
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceDriverProperties driver{};
    VkPhysicalDeviceMemoryProperties memory{};
    bool anisotropy = false;       // samplerAnisotropy is enabled (properties.limits.maxSamplerAnisotropy)
    bool robustBufferAccess = false; // enabled where the device has it: a bad read is bounded, not undefined
    bool largePoints = false;      // enabled: tarmac draws screen tiles as points (pointTiles)
    bool clipDistance = false;     // shaderClipDistance enabled: raised geometry is cut at z = 0 per sample
    bool validationActive = false; // the Khronos validation layer is loaded
    std::unique_ptr<ValidationStats> validation = std::make_unique<ValidationStats>();
    const VkAllocationCallbacks* allocator = nullptr; // the host's, for every object tarmac makes
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;   // the host's, or none
    DeferredUploads* deferred = nullptr;              // set while a scene is prepared off the frame
    // Every buffer's and image's memory (gpu/memory_pool.h), shared by worker devices;
    // released before the device is destroyed.
    std::shared_ptr<MemoryPool> memoryPool;
};

// Throws std::runtime_error when no Vulkan 1.3 device with the needed features exists.
void createDevice(Device& dev, const DeviceOptions& options);
void destroyDevice(Device& dev);

// "llvmpipe (LLVM 15.0.6, 256 bits) / Mesa 22.3.6 (LLVM 15.0.6)"
std::string deviceIdentity(const Device& dev);

// Records and submits commands once, waiting for them to finish; while dev.deferred is
// set, records them into its command buffer instead (executed later by the host's frame).
// keepStaging hands a staging buffer to the deferred uploads (or leaves it to the caller,
// whose copy has then finished).
void keepStaging(const Device& dev, Buffer& staging);
template <typename F> void submitNow(const Device& dev, F&& record);
VkCommandBuffer beginOneShot(const Device& dev);
void endOneShot(const Device& dev, VkCommandBuffer cmd);

template <typename F> void submitNow(const Device& dev, F&& record) {
    if (dev.deferred) {
        record(dev.deferred->commands);
        return;
    }
    VkCommandBuffer cmd = beginOneShot(dev);
    record(cmd);
    endOneShot(dev, cmd);
}

// Screen tiles can be drawn as points of kScreenTile pixels into a target of `samples`:
// largePoints enabled, the size within pointSizeRange and a multiple of its granularity,
// and at most 8 samples at the standard locations (points have no tie rule for samples on
// their edges; none of those lies on one). A square without the diagonal that two
// triangles have, along which lockstep rasterisers shade both halves.
bool pointTiles(const Device& dev, VkSampleCountFlagBits samples);

} // namespace tarmac
