// Checked Vulkan calls. A failed call throws VulkanError naming the call, file and line;
// main turns it into exit 1 ("internal error"), and the owners on the way out destroy
// what exists, so the device goes down clean.
#pragma once
#include <vulkan/vulkan.h>

#include <stdexcept>

namespace tarmac {

const char* vkResultName(VkResult r);

struct VulkanError : std::runtime_error {
    VkResult result;
    VulkanError(VkResult r, const std::string& what) : std::runtime_error(what), result(r) {}
};

[[noreturn]] void throwVulkanError(VkResult r, const char* call, const char* file, int line);

// Test hook: with TARMAC_TEST_FAIL_VK_CALL=NAME in the environment, a checked call whose
// text starts with NAME reports VK_ERROR_DEVICE_LOST after it ran, so a test can drive
// the failure path through the real binary. Otherwise returns `r` unchanged.
VkResult injectVkFailure(VkResult r, const char* call);

} // namespace tarmac

#define VK_CHECK(call)                                                                               \
    do {                                                                                             \
        VkResult vk_check_result_ = ::tarmac::injectVkFailure((call), #call);                        \
        if (vk_check_result_ != VK_SUCCESS)                                                          \
            ::tarmac::throwVulkanError(vk_check_result_, #call, __FILE__, __LINE__);                 \
    } while (0)
