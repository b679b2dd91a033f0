#include "marking/tile_occupancy.h"

#include <algorithm>
#include <cmath>

#include "marking/prepared_scene.h"

namespace tarmac {

TileOccupancy buildTileOccupancy(const PreparedScene& p) {
    const std::vector<glm::uvec2>& table = p.grid.table;
    const std::vector<uint32_t>& lists = p.grid.lists;
    TileOccupancy out;
    out.coarsestListed = p.grid.coarsestList < lists.size() && lists[p.grid.coarsestList] > 0;
    for (const gpu::Segment& s : p.gpuSegments) {
        // The box's half-diagonal, widened past the float rounding of the pass's test.
        const double past = double(gpu::kPastEndReach) * s.reach;
        const double bulge = s.halfLength * std::max(std::abs(s.halfTan1), std::abs(s.halfTan2));
        const double radius = (s.halfLength + bulge + 2 * past) * (1 + 1e-4) + 1e-3;
        const glm::dvec2 mid(s.mid);
        if (!(std::isfinite(radius) && std::isfinite(mid.x) && std::isfinite(mid.y))) {
            out.inkLo = glm::dvec2(-1e300), out.inkHi = glm::dvec2(1e300); // nothing to bound
            break;
        }
        out.inkLo = glm::min(out.inkLo, mid - radius);
        out.inkHi = glm::max(out.inkHi, mid + radius);
    }
    if (!p.fills.pieces.empty()) {
        out.fillLo = p.fills.lo - p.localOrigin - 1e-3 * (1 + glm::length(p.fills.lo - p.localOrigin));
        out.fillHi = p.fills.hi - p.localOrigin + 1e-3 * (1 + glm::length(p.fills.hi - p.localOrigin));
        out.inkLo = glm::min(out.inkLo, out.fillLo);
        out.inkHi = glm::max(out.inkHi, out.fillHi);
    }
    // The fill levels' table and lists follow the markings' on the GPU: their offsets count them.
    const uint32_t tableBase = uint32_t(table.size()), listBase = uint32_t(lists.size());
    for (const gpu::GridLevel& l : p.gpuLevels) out.levels.push_back(levelOccupancy(l, table, 0, lists, 0));
    for (const gpu::GridLevel& l : p.fills.gpuLevels)
        out.fillLevels.push_back(levelOccupancy(l, p.fills.table, tableBase, p.fills.lists, listBase));
    return out;
}

LevelOccupancy levelOccupancy(const gpu::GridLevel& l, const std::vector<glm::uvec2>& table, uint32_t tableBase,
                              const std::vector<uint32_t>& lists, uint32_t listBase) {
    {
        LevelOccupancy o;
        auto blocks = [&](uint32_t cells) { return (uint64_t(cells) + (uint64_t(1) << o.shift) - 1) >> o.shift; };
        while (blocks(l.columns) * blocks(l.rows) > kMaxOccupancyBlocks) ++o.shift;
        const uint64_t columns = blocks(l.columns), rows = blocks(l.rows);
        o.stride = uint32_t(columns + 1);
        std::vector<uint8_t> occupied(columns * rows, 0);
        for (uint64_t slot = 0; slot <= l.hashMask && l.tableOffset + slot >= tableBase &&
                                l.tableOffset + slot - tableBase < table.size();
             ++slot) {
            glm::uvec2 e = table[l.tableOffset + slot - tableBase];
            if (e.x == gpu::kEmptyCellKey || e.y < listBase || e.y - listBase >= lists.size() || lists[e.y - listBase] == 0)
                continue;
            // A fill list holding only its clearance word paints nothing.
            const size_t at = e.y - listBase;
            if (lists[at] == 1 && at + 1 < lists.size() &&
                (lists[at + 1] & (gpu::kFillHeader | gpu::kFillRegionMask)) == (gpu::kFillHeader | gpu::kFillClearanceRegion))
                continue;
            uint32_t column = e.x & 0xFFFFu, row = e.x >> 16;
            if (column < l.columns && row < l.rows) occupied[(row >> o.shift) * columns + (column >> o.shift)] = 1;
        }
        o.sums.assign(o.stride * (rows + 1), 0u);
        for (uint64_t y = 0; y < rows; ++y)
            for (uint64_t x = 0; x < columns; ++x)
                o.sums[(y + 1) * o.stride + x + 1] = occupied[y * columns + x] + o.sums[y * o.stride + x + 1] +
                                                     o.sums[(y + 1) * o.stride + x] - o.sums[y * o.stride + x];
        return o;
    }
}

CellSpan cellsUnder(const gpu::GridLevel& l, glm::dvec2 lo, glm::dvec2 hi) {
    const glm::dvec2 origin(l.origin), g0 = (lo - origin) / double(l.cellSize), g1 = (hi - origin) / double(l.cellSize);
    if (l.columns == 0 || l.rows == 0 || g1.x < 0 || g1.y < 0 || g0.x >= l.columns || g0.y >= l.rows) return {};
    auto cell = [](double g, uint32_t cells) { return uint32_t(std::clamp(g, 0.0, double(cells - 1))); };
    return {true, cell(g0.x, l.columns), cell(g1.x, l.columns), cell(g0.y, l.rows), cell(g1.y, l.rows)};
}

bool occupiedUnder(const gpu::GridLevel& l, const LevelOccupancy& o, glm::dvec2 lo, glm::dvec2 hi) {
    const CellSpan c = cellsUnder(l, lo, hi);
    if (!c.any) return false;
    const uint32_t x0 = c.c0 >> o.shift, x1 = c.c1 >> o.shift, y0 = c.r0 >> o.shift, y1 = c.r1 >> o.shift;
    const uint32_t* s = o.sums.data();
    const uint64_t w = o.stride;
    return s[(y1 + 1) * w + x1 + 1] - s[y0 * w + x1 + 1] - s[(y1 + 1) * w + x0] + s[y0 * w + x0] != 0;
}

} // namespace tarmac
