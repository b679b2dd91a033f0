// The bitmap's bake, on the GPU with tarmac's own renderer: for each tile that may hold
// ink, a camera straight down over its layer renders the coverage output, one pixel per
// texel. A plane parallel to the image plane projects affinely, so this perspective
// camera is an exact orthographic bake, and tarmac's coverage is the area mean over each
// pixel's square: over each texel.
#pragma once
#include <cstdint>
#include <vector>

#include "camera/camera.h"
#include "gpu/device.h"
#include "render/bitmap_plan.h"

namespace tarmac {

struct BakedBitmap {
    std::vector<uint32_t> tileLayer;          // per tile: its layer + 1, 0 when it holds no ink
    std::vector<std::vector<uint8_t>> layers; // level 0 of each layer, row 0 at the lowest y
    std::vector<uint8_t> coarse;              // level 0 of the coarse texture, row 0 at the lowest y
};

// The camera whose pixel (i, j) centre is the centre of layer texel (i, layerTexels-1-j).
Camera bakeCamera(const BitmapPlan& p, uint32_t tile);

BakedBitmap bakeBitmap(const Device& dev, const PreparedScene& scene, const BitmapPlan& plan);

} // namespace tarmac
