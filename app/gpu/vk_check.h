#pragma once
#include <vulkan/vulkan.h>

#include <cstdio>
#include <cstdlib>

namespace tarmac {
const char* vkResultName(VkResult r);
}

// Aborts in every build type: a failed Vulkan call leaves no state worth continuing from.
#define VK_CHECK(call)                                                                          \
    do {                                                                                        \
        VkResult vk_check_result_ = (call);                                                     \
        if (vk_check_result_ != VK_SUCCESS) {                                                   \
            std::fprintf(stderr, "fatal: %s returned %s at %s:%d\n", #call,                     \
                         ::tarmac::vkResultName(vk_check_result_), __FILE__, __LINE__);         \
            std::fflush(stderr);                                                                \
            std::abort();                                                                       \
        }                                                                                       \
    } while (0)
