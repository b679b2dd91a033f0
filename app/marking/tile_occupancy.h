// Where the grid lists anything, in a form a whole screen tile can be asked about at once:
// per level, a summed-area table of its occupied cells (render/screen_tiles.h uses it).
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "layout.h"

namespace tarmac {

struct PreparedScene;

// One level's occupied cells: the level's geometry is its gpu::GridLevel's.
struct LevelOccupancy {
    uint32_t shift = 0;  // a block is 2^shift cells per side
    uint32_t stride = 0; // blocks per row + 1
    std::vector<uint32_t> sums; // row 0 and column 0 zero: block (x, y) at (y + 1) stride + x + 1
};

struct TileOccupancy {
    std::vector<LevelOccupancy> levels; // one per PreparedScene::gpuLevels
    bool coarsestListed = false;        // the coarsest level's whole set lists anything
    // Holds every segment's pre-test box at zero reach (markings.frag's addSegment): a
    // point farther than a slice's reach from it passes no pre-test. Empty when lo > hi.
    glm::dvec2 inkLo{1e300}, inkHi{-1e300};
    // Every filled region's box (scene-local, with its pieces' bulge): a tile whose slices
    // can reach it runs the whole pass. Inside inkLo, inkHi too. Empty when lo > hi.
    glm::dvec2 fillLo{1e300}, fillHi{-1e300};
    std::vector<LevelOccupancy> fillLevels; // one per FillGrid::gpuLevels: cells a region's list is in
};

// Blocks a level's table may hold whole: a larger level is coarsened (a block is occupied
// when any of its cells is), which only makes more tiles run the whole pass.
constexpr uint64_t kMaxOccupancyBlocks = uint64_t(1) << 20;

// From the buffers the pass reads (the levels' images, the cell table and lists), so what
// a tile's classification proves is about what the GPU sees.
TileOccupancy buildTileOccupancy(const PreparedScene& p);
// One level's, from its table and lists (their first entries at tableBase and listBase of
// the GPU's: the fill levels follow the markings').
LevelOccupancy levelOccupancy(const gpu::GridLevel& level, const std::vector<glm::uvec2>& table, uint32_t tableBase,
                              const std::vector<uint32_t>& lists, uint32_t listBase);

// The level's cells under the box [lo, hi] (scene-local metres), clamped to the level:
// columns c0..c1 and rows r0..r1, or none when the box misses it.
struct CellSpan {
    bool any = false;
    uint32_t c0 = 0, c1 = 0, r0 = 0, r1 = 0;
};
CellSpan cellsUnder(const gpu::GridLevel& level, glm::dvec2 lo, glm::dvec2 hi);

// Does any of those cells list anything?
bool occupiedUnder(const gpu::GridLevel& level, const LevelOccupancy& occupancy, glm::dvec2 lo, glm::dvec2 hi);

} // namespace tarmac
