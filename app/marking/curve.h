// From polylines to curve segments: tangents by METHOD.md's normal rules, then each
// segment in its chord frame with the stable closed-form parameters.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "scene/scene.h"

namespace tarmac {

struct CurveSegment {
    glm::dvec2 p1, p2;  // world end points
    glm::dvec2 mid;     // chord midpoint
    glm::dvec2 dir;     // unit chord direction e; the left normal is (-dir.y, dir.x)
    double halfLength;
    double c1, s1, c2, s2; // support circles: c = t.e, s1 = -(t1.n), s2 = t2.n
    double halfWidth;
    double reach;       // half width plus the offset of the outermost parallel copy
    double arcStart;    // running chord length of the polyline at p1 (dash phase)
    uint32_t marking;   // index into Scene::markings
    uint32_t flags;     // gpu::kSegButt*, gpu::kSegRound*
    // At a join: the angle from the end's outward tangent to the cut shared with the
    // neighbour (half the turn between their tangents; 0 where the curve is C1).
    double joinTurn1 = 0, joinTurn2 = 0;
    double density = 1; // stand-ins: the painted fraction of the area they cover
    // The fraction of its ink that later markings leave showing (marking/overlap.h): what
    // it adds where coverages are summed, far away.
    double farShare = 1;
};

// Unit tangent of the curve at p1 (end 0) or p2 (end 1), along the chord's direction.
glm::dvec2 endTangent(const CurveSegment& s, int end);

// A tangent-to-chord angle above this splits the segment on its support circle: the
// closed form's slope grows without bound at 90 degrees and the minor-arc assumption
// fails beyond it (METHOD.md).
constexpr double kMaxEndAngleDeg = 80.0;
// Beyond this the tangent turns back on the chord (a hairpin in the polyline): the
// support circle's major arc would loop far away, so the tangent is clamped to
// kMaxEndAngleDeg instead of split.
constexpr double kMaxSplitAngleDeg = 120.0;

// Unit tangents at the points, oriented along the polyline. Interior points: the tangent
// of the circle through the point and its neighbours; open ends: the circle through the
// end and its neighbour that matches the neighbour's tangent; normals from the file win.
std::vector<glm::dvec2> polylineTangents(const std::vector<glm::dvec2>& points,
                                         const std::vector<glm::dvec2>& normals, bool closed);

// Consecutive duplicate points removed (and a closing point equal to the first).
std::vector<glm::dvec2> distinctPoints(const std::vector<glm::dvec2>& points, bool closed);

// The segment from p1 to p2 with the given unit tangents at its ends.
CurveSegment makeSegment(glm::dvec2 p1, glm::dvec2 t1, glm::dvec2 p2, glm::dvec2 t2);

// Joins split the stroke between two consecutive segments along the bisector of their
// tangents, so the segments of one marking partition it and their coverages add up: at a
// C1 join that is the common normal, at a corner it halves the round join.
// A join turning more than twice gpu::kSharpHalfTurn (60 degrees), as the GPU reads the
// half turn, marks both segments gpu::kSegSharpJoin.
void setJoinCut(CurveSegment& before, CurveSegment& after);

// One polyline's segments (unstyled): tangents by the normal rules where `smooth`, else
// straight chords; a closed line of three or more distinct points joins its last to its first.
std::vector<CurveSegment> polylineSegments(const std::vector<glm::dvec2>& points,
                                           const std::vector<glm::dvec2>& normals, bool closed, bool smooth);

// A filled region's ring as curve pieces along it: from its own tangents where it gives
// them (a corner keeps both sides' own), else as a closed polyline.
std::vector<CurveSegment> ringSegments(const Ring& ring);

// Every marking's segments, in marking order.
std::vector<CurveSegment> buildSegments(const Scene& scene);

// Chord-frame curve offset y(x) and world point of a segment, in double.
double curveOffset(const CurveSegment& s, double x);
glm::dvec2 curvePoint(const CurveSegment& s, double x);
glm::dvec2 toChordFrame(const CurveSegment& s, glm::dvec2 world);

} // namespace tarmac
