// Prefiltered stand-ins for the coarse levels of the grid pyramid. A level serves slices
// at least half its margin across, so detail well below that cannot be resolved there and
// is averaged once, at build time, keeping the ink (covered area) of what it replaces:
// - a marking's chain of segments becomes fewer straight pieces where the curve stays
//   within a small fraction of the margin of them, widened by arc length over chord
//   length so its ink is kept;
// - markings much smaller than the margin (a bar, a digit), grouped by colour within
//   margin-sized buckets, become one box: a straight butt-capped stroke over their
//   extent whose coverage is scaled by their ink over its area (its density).
// Level 0 always uses the scene's own segments.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "marking/curve.h"
#include "marking/grid.h"

namespace tarmac {

// What a box paints: its colour, and the rim it lies on when it stands for cores of
// bordered lines (Marking::rim), so that far away it adds only the colour it changes
// there, as the cores it replaces would.
struct Paint {
    glm::vec4 colour{0}, rim{0};
    bool operator==(const Paint&) const = default;
};

struct LevelSegments {
    std::vector<uint32_t> kept;            // scene segments used as they are
    std::vector<CurveSegment> standIns;    // new ones; marking >= scene markings: a paint
    // Per stand-in: the scene segment whose curve it keeps unchanged (a piece that merged
    // with none; its hull is that segment's), or kNotACopy.
    static constexpr uint32_t kNotACopy = UINT32_MAX;
    std::vector<uint32_t> copyOf;
    std::vector<Paint> paints;             // boxes' paints, index = marking - scene markings
};

// A marking as the levels see it, the same at every margin: its extent, and its compact
// form (ink-weighted centroid and doubled direction, not yet divided by the ink).
struct Compact {
    double ink = 0;
    glm::dvec2 centroid{0};
    glm::dvec2 doubledAngle{0}; // ink-weighted (cos 2a, sin 2a) of the segments' directions
    size_t first = 0, end = 0;  // its segments
};
struct MarkingSummary {
    glm::dvec2 lo{1e300}, hi{-1e300};
    Compact compact;
};

// The scene segments' curves sampled once for every level: their hulls (every second
// vertex is one of the kArcSamples + 1 arc-length samples, the same points) and arc lengths.
struct CurveSamples {
    const HullTable* hulls = nullptr;
    std::vector<double> arc;
    std::vector<MarkingSummary> markings; // in marking order, from the samples
    glm::dvec2 point(const std::vector<CurveSegment>& segs, size_t k, int q) const; // q of 8
};
CurveSamples curveSamples(const Scene& scene, const std::vector<CurveSegment>& segments, const HullTable& hulls,
                          unsigned threads);

// What a level of this margin evaluates instead of the scene's segments; with samples,
// the same from the shared samples, over `threads` threads.
LevelSegments levelSegments(const Scene& scene, const std::vector<CurveSegment>& segments, double margin,
                            const CurveSamples* samples = nullptr, unsigned threads = 1);

// Ink (covered area, square metres) of a segment's strokes, dashes counted by duty cycle,
// scaled by its density and by the share later markings leave showing (far away, where
// every level above level 0 serves). `m` is its marking (unused for boxes, which have no style).
double segmentInk(const CurveSegment& s, const Marking* m);
double segmentInk(const CurveSegment& s, const Marking* m, double arcLength);
// The same with overlaps counted in full: what a pile's union model (overfull_cells.h)
// starts from, since it accounts for overlap itself.
double strokeInk(const CurveSegment& s, const Marking* m);
double strokeInk(const CurveSegment& s, const Marking* m, double arcLength);

} // namespace tarmac
