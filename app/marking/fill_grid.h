// Filled regions for the marking pass (issue 19): each region's rings become boundary
// pieces (curve segments, smoothed like markings), and a pyramid of grids lists, per cell,
// every region that reaches it: a header with the winding number at the cell's reference
// point and the region's pieces that reach the cell widened by the level's margin. A cell
// that lies inside a region with none of its pieces near holds the header alone. The pass
// (markings.frag) then finds the winding anywhere in the cell by counting the chords the
// path from the reference point crosses, and a footprint's covered area exactly, piece by
// piece (METHOD.md, "Filled regions").
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "layout.h"
#include "marking/curve.h"
#include "marking/grid.h"
#include "scene/scene.h"

namespace tarmac {

struct FillGridStats {
    size_t pieces = 0;
    size_t headers = 0;       // (cell, region) entries, all levels
    size_t insideCells = 0;   // of those, cells inside a region with no piece near
    size_t pieceEntries = 0;  // piece ids listed, all levels
    size_t crowdedPoints = 0; // cells where no reference point keeps clear of every chord
};

struct FillGrid {
    std::vector<CurveSegment> pieces; // world frame; `marking` is the region
    std::vector<gpu::FillPiece> gpuPieces;
    std::vector<gpu::FillRegion> gpuRegions;
    std::vector<Grid> levels; // finest first; their lists hold headers and piece ids
    // Flattened for the GPU, to follow the markings' table and lists in the same buffers:
    // list offsets already count `listBase` words before them, and the levels' table
    // offsets `tableBase` slots.
    std::vector<glm::uvec2> table;
    std::vector<uint32_t> lists;
    std::vector<gpu::GridLevel> gpuLevels;
    uint32_t longestList = 0;
    glm::dvec2 lo{1e300}, hi{-1e300}; // world bounds of every piece with its bulge
    FillGridStats stats;
};

// The winding number at p (scene-local) of the polygon of a region's chords, as the GPU
// stores them: the +x ray's signed crossings.
int chordWinding(const std::vector<gpu::FillPiece>& pieces, const std::vector<uint32_t>& ids, glm::dvec2 p);

// Whether a winding number is inside under a fill rule.
inline bool windingInside(int w, FillRule rule) { return rule == FillRule::NonZero ? w != 0 : (w & 1) != 0; }

// `localOrigin` is where the GPU's scene-local coordinates start; `tableBase` and
// `listBase` are the sizes of the markings' table and lists the fill images follow.
// `margin` is the finest level's (the markings' filter margin).
FillGrid buildFillGrid(const Scene& scene, glm::dvec2 localOrigin, double margin, uint32_t tableBase,
                       uint32_t listBase);

} // namespace tarmac
