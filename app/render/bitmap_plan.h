// Where the bitmap's texels lie (CPU only): the fine texel grid over the scene's strokes,
// cut into tiles with gutters, the coarse texture's texel, which tiles may hold ink, and
// what it all costs in memory. The bake (bitmap_bake.h) and the GPU images (bitmap.h)
// both follow it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "layout.h"
#include "marking/prepared_scene.h"

namespace tarmac {

// Every coarse dimension is padded to a multiple of this, so its first 9 mip levels halve
// exactly and a coarse mip texel there is the exact mean of the texels below it. The
// chain goes on to 1x1 (odd sides from there on read their last texel twice), so even a
// horizon footprint has a level as coarse as itself.
constexpr uint32_t kCoarsePad = 256;

struct BitmapPlan {
    double texel = 0.1;
    glm::dvec2 originWorld{0};  // world corner of fine texel (0, 0): a multiple of texel
    uint32_t coarseShift = 0;   // k: a coarse texel is 2^k fine texels per side
    uint32_t gutter = 0;        // texels around each tile's interior, copied from neighbours
    uint32_t layerTexels = 0;   // texels per layer side (a power of two)
    uint32_t tileTexels = 0;    // interior texels per side: layerTexels - 2 * gutter
    uint32_t columns = 0, rows = 0;
    uint32_t layerMips = 0;     // a full chain
    glm::uvec2 coarseSize{0};
    uint32_t coarseMips = 0;    // a full chain
    float fineLimit = 0;        // longest footprint axis, fine texels, the tiles serve
    std::vector<uint32_t> candidates; // tiles (row * columns + column) whose layer an ink bbox meets
};

// `maxDimension`: the device's largest 2D image side (the coarse texture's limit).
BitmapPlan planBitmap(const PreparedScene& scene, double texel, uint32_t maxDimension);

size_t mipChainBytes(uint32_t width, uint32_t height, uint32_t levels); // one byte per texel
size_t layerBytes(const BitmapPlan& p);  // one fine layer with its mips
size_t coarseBytes(const BitmapPlan& p); // the coarse texture with its mips
// The most the bitmap can take: every candidate tile baked, plus coarse and table.
size_t plannedBytes(const BitmapPlan& p);

// World point under the centre of tile `tile`'s layer (gutter included): where the bake's
// camera looks straight down, so layer texel centres fall on pixel centres.
glm::dvec2 layerCentre(const BitmapPlan& p, uint32_t tile);

gpu::BitmapInfo bitmapInfo(const BitmapPlan& p, glm::dvec2 localOrigin);

} // namespace tarmac
