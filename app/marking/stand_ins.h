// Prefiltered stand-ins for the coarse levels of the grid pyramid. A level serves slices
// at least half its margin across, so detail well below that cannot be resolved there and
// is averaged once, at build time, keeping the ink (covered area) of what it replaces:
// - a marking's chain of segments becomes fewer straight pieces where the curve stays
//   within a small fraction of the margin of them, widened by arc length over chord
//   length so its ink is kept;
// - markings much smaller than the margin (a bar, a digit), grouped by colour within
//   margin-sized buckets, become one box: a straight butt-capped stroke over their
//   extent whose coverage is scaled by their ink over its area (a dash pattern far
//   finer than the level, which the dash filter sees as its mean).
// Level 0 always uses the scene's own segments.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "marking/curve.h"

namespace tarmac {

// A box's paint: a colour and the fraction of the box its members cover.
struct StandInPaint {
    glm::vec4 color;
    double density;
};

struct LevelSegments {
    std::vector<uint32_t> kept;            // scene segments used as they are
    std::vector<CurveSegment> standIns;    // new ones; marking >= sceneMarkings: a paint
    std::vector<StandInPaint> paints;      // index = marking - sceneMarkings
};

// What a level of this margin evaluates instead of the scene's segments.
LevelSegments levelSegments(const Scene& scene, const std::vector<CurveSegment>& segments, double margin);

// Ink (covered area, square metres) of a segment's strokes, dashes counted by duty cycle.
double segmentInk(const CurveSegment& s, const Marking& m);

} // namespace tarmac
