#include "marking/gpu_image_check.h"

#include <algorithm>
#include <cmath>

namespace tarmac {

namespace {

struct Checker {
    const PreparedScene& p;
    const std::vector<uint32_t>& lists = p.grid.lists;
    mutable uint32_t longest = 0;

    // The leaf list at `at`: its count within the buffer, its ids segments, ascending.
    std::string leaf(size_t at, const std::string& what) const {
        if (at >= lists.size()) return what + ": list head " + std::to_string(at) + " past the lists";
        uint32_t count = lists[at];
        if (count >= gpu::kCellSplit) return what + ": a split inside a split";
        if (count > lists.size() - at - 1) return what + ": " + std::to_string(count) + " ids run past the lists";
        longest = std::max(longest, count);
        for (size_t i = 0; i < count; ++i) {
            uint32_t id = lists[at + 1 + i];
            if (id >= p.gpuSegments.size()) return what + ": segment id " + std::to_string(id) + " past the segments";
            if (i > 0 && id <= lists[at + i]) return what + ": ids not ascending";
        }
        return {};
    }

    // A cell's list: a leaf, or a split into n x n leaves.
    std::string cell(size_t at, const std::string& what) const {
        if (at >= lists.size()) return what + ": list head " + std::to_string(at) + " past the lists";
        uint32_t head = lists[at];
        if (head < gpu::kCellSplit) return leaf(at, what);
        uint32_t log2 = head & 0xFu;
        if (log2 > gpu::kMaxSplitLog2 || (head & ~(gpu::kCellSplit | 0xFu)) != 0)
            return what + ": split head " + std::to_string(head) + " is not one";
        size_t n = size_t(1) << log2;
        if (n * n > lists.size() - at - 1) return what + ": split children run past the lists";
        for (size_t c = 0; c < n * n; ++c) {
            size_t child = at + size_t(lists[at + 1 + c]);
            if (std::string e = leaf(child, what + " child " + std::to_string(c)); !e.empty()) return e;
        }
        return {};
    }

    std::string level(size_t k) const {
        const gpu::GridLevel& l = p.gpuLevels[k];
        std::string what = "level " + std::to_string(k);
        size_t slots = size_t(l.hashMask) + 1;
        if ((slots & (slots - 1)) != 0) return what + ": table size " + std::to_string(slots) + " not a power of two";
        if (l.tableOffset > p.grid.table.size() || slots > p.grid.table.size() - l.tableOffset)
            return what + ": table past the cell table";
        if (l.maxProbe > l.hashMask) return what + ": probe limit past the table";
        if (!(l.cellSize > 0 && std::isfinite(l.cellSize) && l.margin >= 0)) return what + ": cell size or margin";
        for (size_t slot = 0; slot < slots; ++slot) {
            glm::uvec2 e = p.grid.table[l.tableOffset + slot];
            if (e.x == gpu::kEmptyCellKey) continue;
            uint32_t column = e.x & 0xFFFFu, row = e.x >> 16;
            std::string cellName = what + " cell " + std::to_string(column) + "," + std::to_string(row);
            if (column >= l.columns || row >= l.rows) return cellName + ": outside the level";
            // Found where the pass looks: within maxProbe slots of its hash, no empty slot between.
            size_t home = gpu::tm_cellHash(e.x) & l.hashMask, distance = (slot + slots - home) & l.hashMask;
            if (distance > l.maxProbe) return cellName + ": beyond the probe limit";
            for (size_t d = 0; d < distance; ++d)
                if (p.grid.table[l.tableOffset + ((home + d) & l.hashMask)].x == gpu::kEmptyCellKey)
                    return cellName + ": an empty slot before it on its probe";
            if (std::string err = cell(e.y, cellName); !err.empty()) return err;
        }
        return {};
    }
};

std::string problemIn(const Checker& c) {
    const PreparedScene& p = c.p;
    if (p.gpuLevels.size() != p.grid.levels.size()) return "the levels' images do not match the pyramid";
    for (size_t k = 0; k < p.gpuLevels.size(); ++k)
        if (std::string e = c.level(k); !e.empty()) return e;
    if (!p.gpuSegments.empty()) {
        if (std::string e = c.leaf(p.grid.coarsestList, "the coarsest level's set"); !e.empty()) return e;
        uint32_t longestCell = c.longest; // the brute-force list is not a cell's
        if (std::string e = c.leaf(p.grid.sceneList, "the scene list"); !e.empty()) return e;
        c.longest = longestCell;
    }
    for (size_t i = 0; i < p.gpuSegments.size(); ++i) {
        const gpu::Segment& s = p.gpuSegments[i];
        std::string what = "segment " + std::to_string(i);
        if (s.marking >= p.gpuMarkings.size()) return what + ": marking id past the markings";
        for (float v : {s.mid.x, s.mid.y, s.dir.x, s.dir.y, s.halfLength, s.halfWidth, s.halfTan1, s.halfTan2, s.arcStart, s.reach})
            if (!std::isfinite(v)) return what + ": a value that is not finite";
    }
    for (size_t i = 0; i < p.gpuMarkings.size(); ++i)
        if (p.gpuMarkings[i].lines < 1 || p.gpuMarkings[i].lines > gpu::kMaxLinesPerMarking)
            return "marking " + std::to_string(i) + ": " + std::to_string(p.gpuMarkings[i].lines) + " parallel lines";
    return {};
}

} // namespace

GpuImageCheck checkGpuImages(const PreparedScene& p) {
    Checker c{p};
    std::string problem = problemIn(c);
    return {problem, c.longest};
}

} // namespace tarmac
