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

// One segment's stroke test with cheap, conservative rejections in front of the exact
// one: its box, then a slope bound. A curve whose offset from the chord changes by at
// most `slope` per metre along it cannot come within r of p unless
// |p.y - y(p.x)| <= r sqrt(1 + slope^2) (chord frame). Only the exact test says yes.
struct StrokeTester {
    explicit StrokeTester(const CurveSegment& s, const Marking& style);
    bool contains(glm::dvec2 p) const;
    const CurveSegment* segment;
    const Marking* style;
    GroundBox box;
    double rejectBand; // reach * sqrt(1 + slope^2), chord-frame metres
};

} // namespace tarmac
