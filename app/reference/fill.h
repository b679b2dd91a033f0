// The reference's filled regions: whether a ground point lies inside, by the winding number
// of the region's rings about it along the +x ray, in double precision: each piece's chord
// crossing plus, where the point lies between a curved piece's chord and its curve, that
// lens's winding (the curve's offset evaluated at the point). It shares the pieces' curve
// definition with the pass and none of its code.
#pragma once
#include <vector>

#include "reference/stroke_box.h"
#include "scene/scene.h"

namespace tarmac {

struct FillTester {
    FillTester(const Region& region, uint32_t index);
    bool contains(glm::dvec2 p) const;
    // Whether any boundary piece's box meets b: where none does, the region is the same
    // inside the whole box (inside when its centre is).
    bool boundaryMeets(const GroundBox& b) const;

    const Region* region;
    uint32_t index;
    GroundBox box;
    std::vector<CurveSegment> pieces;
    std::vector<GroundBox> pieceBoxes;
    // Pieces by horizontal band of their boxes, for the ray's crossings.
    double bandY0 = 0, bandHeight = 1;
    std::vector<std::vector<uint32_t>> bands;
};

} // namespace tarmac
