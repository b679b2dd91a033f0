// The render tests' pins for a test that makes its Vulkan instance in process (the others
// set them for the tarmac they run: test_support.cpp): lavapipe, the validation layer,
// no device-selection layer reordering devices, poisoned memory.
#pragma once
#include <cstdlib>

namespace tarmac::test {

// Call before the first instance; returns true so that a static can hold it.
inline bool pinLavapipeInProcess() {
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 1);
    setenv("VK_INSTANCE_LAYERS", "VK_LAYER_KHRONOS_validation", 1);
    setenv("NODEVICE_SELECT", "1", 1);
    setenv("LVP_POISON_MEMORY", "true", 1);
    return true;
}

} // namespace tarmac::test
