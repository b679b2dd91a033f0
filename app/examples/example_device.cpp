#include "example_device.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace example {

namespace {

void check(VkResult r, const char* what) {
    if (r != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: VkResult " + std::to_string(r));
}

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        ++static_cast<Device*>(user)->validationErrors;
        std::fprintf(stderr, "validation error: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

uint32_t memoryType(const Device& d, uint32_t bits, VkMemoryPropertyFlags want) {
    VkPhysicalDeviceMemoryProperties mp;
    vkGetPhysicalDeviceMemoryProperties(d.gpu, &mp);
    for (uint32_t i = 0; i < mp.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & want) == want) return i;
    throw std::runtime_error("no suitable memory type");
}

} // namespace

void createDevice(Device& d, bool withStores, bool withLargePoints) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tarmac example host";
    app.apiVersion = VK_API_VERSION_1_3;
    const char* debugUtils = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
    mi.pfnUserCallback = onMessage;
    mi.pUserData = &d;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pApplicationInfo = &app;
    ici.enabledExtensionCount = 1;
    ici.ppEnabledExtensionNames = &debugUtils;
    check(vkCreateInstance(&ici, nullptr, &d.instance), "vkCreateInstance");
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(d.instance, "vkCreateDebugUtilsMessengerEXT"));
    check(createMessenger(d.instance, &mi, nullptr, &d.messenger), "vkCreateDebugUtilsMessengerEXT");

    uint32_t n = 1;
    VkResult r = vkEnumeratePhysicalDevices(d.instance, &n, &d.gpu);
    if (n == 0 || (r != VK_SUCCESS && r != VK_INCOMPLETE)) throw std::runtime_error("no Vulkan device");
    // The loader lists the layers that run on an instance this way: proof that the
    // validation layer is really loaded (VK_INSTANCE_LAYERS), so no error goes uncounted.
    vkEnumerateDeviceLayerProperties(d.gpu, &n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateDeviceLayerProperties(d.gpu, &n, layers.data());
    for (const VkLayerProperties& l : layers) d.validationLoaded |= std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0;

    vkGetPhysicalDeviceQueueFamilyProperties(d.gpu, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(d.gpu, &n, families.data());
    while (d.family < n && !(families[d.family].queueFlags & VK_QUEUE_GRAPHICS_BIT)) ++d.family;
    if (d.family == n) throw std::runtime_error("no graphics queue");
    float priority = 1;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = d.family;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    d.features13.dynamicRendering = VK_TRUE;
    d.features13.synchronization2 = VK_TRUE;
    d.features.features.fragmentStoresAndAtomics = withStores ? VK_TRUE : VK_FALSE;
    // Optional: with it tarmac draws its screen tiles as points, a little faster.
    VkPhysicalDeviceFeatures available;
    vkGetPhysicalDeviceFeatures(d.gpu, &available);
    d.features.features.largePoints = withLargePoints ? available.largePoints : VK_FALSE;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &d.features};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    check(vkCreateDevice(d.gpu, &dci, nullptr, &d.device), "vkCreateDevice");
    vkGetDeviceQueue(d.device, d.family, 0, &d.queue);
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = d.family;
    check(vkCreateCommandPool(d.device, &pci, nullptr, &d.pool), "vkCreateCommandPool");
}

void destroyDevice(Device& d) {
    if (d.device) {
        vkDestroyCommandPool(d.device, d.pool, nullptr);
        vkDestroyDevice(d.device, nullptr);
    }
    if (d.messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(d.instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(d.instance, d.messenger, nullptr);
    }
    if (d.instance) vkDestroyInstance(d.instance, nullptr);
    d.device = VK_NULL_HANDLE, d.messenger = VK_NULL_HANDLE, d.instance = VK_NULL_HANDLE;
}

tarmac::HostDevice hostDevice(const Device& d, uint32_t framesInFlight) {
    tarmac::HostDevice h;
    h.instance = d.instance;
    h.physicalDevice = d.gpu;
    h.device = d.device;
    h.queueFamily = d.family;
    h.queue = d.queue;
    h.apiVersion = VK_API_VERSION_1_3;
    h.enabledFeatures = &d.features;
    h.framesInFlight = framesInFlight;
    return h;
}

Image createImage(const Device& d, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage) {
    Image img;
    img.format = format, img.width = width, img.height = height;
    VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ii.imageType = VK_IMAGE_TYPE_2D;
    ii.format = format;
    ii.extent = {width, height, 1};
    ii.mipLevels = ii.arrayLayers = 1;
    ii.samples = VK_SAMPLE_COUNT_1_BIT;
    ii.usage = usage;
    check(vkCreateImage(d.device, &ii, nullptr, &img.image), "vkCreateImage");
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(d.device, img.image, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = memoryType(d, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    check(vkAllocateMemory(d.device, &ai, nullptr, &img.memory), "vkAllocateMemory");
    check(vkBindImageMemory(d.device, img.image, img.memory, 0), "vkBindImageMemory");
    bool depth = usage & VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = img.image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format;
    vi.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1, 0, 1};
    check(vkCreateImageView(d.device, &vi, nullptr, &img.view), "vkCreateImageView");
    return img;
}

void destroyImage(const Device& d, Image& img) {
    vkDestroyImageView(d.device, img.view, nullptr);
    vkDestroyImage(d.device, img.image, nullptr);
    vkFreeMemory(d.device, img.memory, nullptr);
    img = Image{};
}

void transition(VkCommandBuffer cmd, const Image& img, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                VkAccessFlags2 dstAccess) {
    bool depth = img.format == VK_FORMAT_D32_SFLOAT;
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage, b.srcAccessMask = srcAccess, b.dstStageMask = dstStage, b.dstAccessMask = dstAccess;
    b.oldLayout = from, b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = img.image;
    b.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0, 1, 0, 1};
    VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    di.imageMemoryBarrierCount = 1;
    di.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &di);
}

void beginRendering(VkCommandBuffer cmd, const Image& color, const Image& depth, const std::array<float, 3>& clear,
                    float clearDepth) {
    const auto attach = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const auto tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    transition(cmd, color, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
               attach, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    transition(cmd, depth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
               tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo c{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    c.imageView = color.view;
    c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    c.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    c.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    c.clearValue.color = {{clear[0], clear[1], clear[2], 1}};
    VkRenderingAttachmentInfo z{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    z.imageView = depth.view;
    z.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    z.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    z.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    z.clearValue.depthStencil = {clearDepth, 0};
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {color.width, color.height}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &c;
    ri.pDepthAttachment = &z;
    vkCmdBeginRendering(cmd, &ri);
}

void endRendering(VkCommandBuffer cmd, const Image& color) {
    vkCmdEndRendering(cmd);
    transition(cmd, color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
}

VkCommandBuffer beginCommands(const Device& d) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = d.pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd;
    check(vkAllocateCommandBuffers(d.device, &ai, &cmd), "vkAllocateCommandBuffers");
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
    return cmd;
}

void endSubmitWait(const Device& d, VkCommandBuffer cmd) {
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    check(vkCreateFence(d.device, &fi, nullptr, &fence), "vkCreateFence");
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    VkResult r = vkQueueSubmit2(d.queue, 1, &si, fence);
    if (r == VK_SUCCESS) r = vkWaitForFences(d.device, 1, &fence, VK_TRUE, 60'000'000'000ull);
    vkDestroyFence(d.device, fence, nullptr);
    vkFreeCommandBuffers(d.device, d.pool, 1, &cmd);
    check(r, "submitting the frame");
}

std::vector<uint8_t> readPixels(const Device& d, const Image& img) {
    VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bi.size = VkDeviceSize(img.width) * img.height * 4;
    bi.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer buffer;
    check(vkCreateBuffer(d.device, &bi, nullptr, &buffer), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(d.device, buffer, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex =
        memoryType(d, req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VkDeviceMemory memory;
    check(vkAllocateMemory(d.device, &ai, nullptr, &memory), "vkAllocateMemory");
    check(vkBindBufferMemory(d.device, buffer, memory, 0), "vkBindBufferMemory");
    submitAndWait(d, [&](VkCommandBuffer cmd) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {img.width, img.height, 1};
        vkCmdCopyImageToBuffer(cmd, img.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
        VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        b.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT, b.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        b.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT, b.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        di.memoryBarrierCount = 1;
        di.pMemoryBarriers = &b;
        vkCmdPipelineBarrier2(cmd, &di);
    });
    void* mapped = nullptr;
    check(vkMapMemory(d.device, memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
    std::vector<uint8_t> pixels(size_t(bi.size));
    std::memcpy(pixels.data(), mapped, pixels.size());
    vkUnmapMemory(d.device, memory);
    vkDestroyBuffer(d.device, buffer, nullptr);
    vkFreeMemory(d.device, memory, nullptr);
    return pixels;
}

void writePng(const Device& d, const Image& img, const std::string& path) {
    std::vector<uint8_t> pixels = readPixels(d, img);
    std::string part = path + ".part";
    int ok = stbi_write_png(part.c_str(), int(img.width), int(img.height), 4, pixels.data(), int(img.width * 4));
    if (!ok) {
        std::filesystem::remove(part);
        throw std::runtime_error(path + ": cannot write the PNG");
    }
    std::filesystem::rename(part, path);
}

int finish(const Device& d) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d.gpu, &p);
    std::fprintf(stderr, "device: %s\nvalidation layer: %s\nvalidation errors: %d\n", p.deviceName,
                 d.validationLoaded ? "active" : "not loaded", d.validationErrors.load());
    return d.validationErrors.load() == 0 ? 0 : 1;
}

} // namespace example
