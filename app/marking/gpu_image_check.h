// A check of the buffers a prepared scene sends to the GPU, walked as the marking pass
// walks them: every table slot, list head, split child, count and id within its buffer,
// every list ascending (the pass groups a marking's segments by that order), every cell
// found within its level's probe limit. The shader bounds what it reads anyway; this
// catches a builder's mistake on the CPU, where it can be named.
#pragma once
#include <string>

#include "marking/prepared_scene.h"

namespace tarmac {

struct GpuImageCheck {
    std::string problem;          // the first one found, or empty
    uint32_t longestCellList = 0; // over every cell's leaves and the coarsest level's set
};
GpuImageCheck checkGpuImages(const PreparedScene& p);

} // namespace tarmac
