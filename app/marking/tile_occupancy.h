// Where the grid lists anything, in a form a whole screen tile can be asked about at once:
// per level, a summed-area table of its occupied cells (render/screen_tiles.h uses it).
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace tarmac {

struct PreparedScene;

struct LevelOccupancy {
    // The level as the GPU reads it (its float image, widened).
    glm::dvec2 origin{0};
    double cellSize = 1, margin = 0;
    uint32_t columns = 0, rows = 0;
    uint32_t shift = 0;  // a block is 2^shift cells per side
    uint32_t stride = 0; // blocks per row + 1
    std::vector<uint32_t> sums; // row 0 and column 0 zero: block (x, y) at (y + 1) stride + x + 1
};

struct TileOccupancy {
    std::vector<LevelOccupancy> levels;
    bool coarsestListed = false; // the coarsest level's whole set lists anything
};

// Blocks a level's table may hold whole: a larger level is coarsened (a block is occupied
// when any of its cells is), which only makes more tiles run the whole pass.
constexpr uint64_t kMaxOccupancyBlocks = uint64_t(1) << 20;

// From the buffers the pass reads (the levels' images, the cell table and lists), so what
// a tile's classification proves is about what the GPU sees.
TileOccupancy buildTileOccupancy(const PreparedScene& p);

// Does any cell of the level under the box [lo, hi] (scene-local metres) list anything?
bool occupiedUnder(const LevelOccupancy& level, glm::dvec2 lo, glm::dvec2 hi);

} // namespace tarmac
