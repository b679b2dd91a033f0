// The bitmap method's GPU objects: the sparse fine tiles (a mipmapped 2D array texture,
// one layer per tile with ink), the coarse whole-airport texture, the indirection table,
// their sampler (trilinear, 16x anisotropic) and descriptor set 2 for shaders/bitmap.frag.
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>

#include "gpu/resources.h"
#include "marking/prepared_scene.h"
#include "render/bitmap_plan.h"

namespace tarmac {

// The most memory a bitmap may take; a finer --texel is refused (InputError) before baking.
constexpr size_t kBitmapMemoryCap = size_t(2) << 30;

struct Bitmap {
    BitmapPlan plan;
    Image tiles, coarse;
    Buffer info, table;
    VkSampler sampler = VK_NULL_HANDLE;
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    uint32_t layers = 0;  // fine tiles stored
    double bakeMs = 0;    // planning, baking, mips and upload
    size_t bytes = 0;     // every image with its mips, and the table
};

// Bakes the scene's markings at `texel` metres and uploads them.
void createBitmap(const Device& dev, const PreparedScene& scene, double texel, Bitmap& b);
void destroyBitmap(const Device& dev, Bitmap& b);

} // namespace tarmac
