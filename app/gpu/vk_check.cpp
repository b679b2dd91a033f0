#include "gpu/vk_check.h"

#include <cstdlib>
#include <cstring>
#include <string>

namespace tarmac {

const char* vkResultName(VkResult r) {
    switch (r) {
#define TM_CASE(x) case x: return #x;
        TM_CASE(VK_SUCCESS) TM_CASE(VK_NOT_READY) TM_CASE(VK_TIMEOUT) TM_CASE(VK_INCOMPLETE)
        TM_CASE(VK_SUBOPTIMAL_KHR) TM_CASE(VK_ERROR_OUT_OF_HOST_MEMORY) TM_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        TM_CASE(VK_ERROR_INITIALIZATION_FAILED) TM_CASE(VK_ERROR_DEVICE_LOST) TM_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        TM_CASE(VK_ERROR_LAYER_NOT_PRESENT) TM_CASE(VK_ERROR_EXTENSION_NOT_PRESENT) TM_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        TM_CASE(VK_ERROR_INCOMPATIBLE_DRIVER) TM_CASE(VK_ERROR_TOO_MANY_OBJECTS) TM_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        TM_CASE(VK_ERROR_SURFACE_LOST_KHR) TM_CASE(VK_ERROR_OUT_OF_DATE_KHR) TM_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
#undef TM_CASE
    default: return "VkResult(unknown)";
    }
}

void throwVulkanError(VkResult r, const char* call, const char* file, int line) {
    throw VulkanError(r, std::string(call) + " returned " + vkResultName(r) + " at " + file + ":" + std::to_string(line));
}

VkResult injectVkFailure(VkResult r, const char* call) {
    static const char* name = std::getenv("TARMAC_TEST_FAIL_VK_CALL");
    if (name && *name && std::strncmp(call, name, std::strlen(name)) == 0) return VK_ERROR_DEVICE_LOST;
    return r;
}

} // namespace tarmac
