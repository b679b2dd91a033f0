// The grid pyramid: level 0 is the fine grid (cells chosen from the scene, the given
// filter margin) over the scene's segments; each level above doubles the margin, with
// cells at least as large as the margin, until one margin spans the whole scene. Coarse
// levels list prefiltered stand-ins (marking/stand_ins.h) where detail is far below their
// margin. Every level is complete for its margin: a footprint slice finds all that can
// touch it at the finest level whose margin covers it.
#pragma once
#include <cstdint>
#include <vector>

#include "marking/grid.h"
#include "marking/stand_ins.h"

namespace tarmac {

struct GridPyramid {
    std::vector<Grid> levels; // finest first; list ids are global segment ids
    std::vector<CurveSegment> standIns; // every level's, global ids from the scene's count on
    std::vector<Paint> paints;          // their paints: marking ids from the scene's count on
    // The cell table and lists of all levels, flattened for the GPU: level k's slots start
    // at tableOffsets[k], and its list offsets point into the shared lists.
    std::vector<glm::uvec2> table;
    std::vector<uint32_t> lists;
    std::vector<uint32_t> tableOffsets;
    uint32_t coarsestList = 0; // offset in lists of the coarsest level's whole set (count, ids)
    uint32_t sceneList = 0;    // offset in lists of every scene segment (brute force)
    std::vector<PhaseTime> phases; // per level: stand-ins, the grid's phases, overfull cells
};

GridPyramid buildPyramid(const Scene& scene, const std::vector<CurveSegment>& segments, const GridOptions& options);

} // namespace tarmac
