// Axis-aligned ground boxes: a stroke's bounds (for culling) and the reference's own
// helpers shared between its files.
#pragma once
#include <glm/glm.hpp>

#include "marking/curve.h"

namespace tarmac {

struct GroundBox {
    glm::dvec2 lo, hi;
    bool contains(glm::dvec2 p) const { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; }
    bool meets(const GroundBox& o) const { return lo.x <= o.hi.x && hi.x >= o.lo.x && lo.y <= o.hi.y && hi.y >= o.lo.y; }
};

// Every point of the segment's strokes (bulge, half width, parallel copies) lies inside.
GroundBox segmentBox(const CurveSegment& s);

} // namespace tarmac
