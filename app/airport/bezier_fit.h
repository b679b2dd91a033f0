// Cubic Bezier curves (apt.dat's node chains) as tarmac polylines: points with the
// curve's own tangents, subdivided until the renderer's curve through them stays within a
// tolerance of the Bezier.
//
// Between two points with tangents t1, t2 the renderer draws, in the chord frame, a blend
// (1 - s) y1(x) + s y2(x), s in [0, 1], of the two support circles through both points,
// each tangent to one end's tangent (shaders/segment_eval.h, tm_curveAt). A blend of two
// curves lies between them, so a piece whose Bezier stays within the tolerance of both
// support circles (measured across the chord, which overstates the distance) is within
// the tolerance of the drawn curve.
#pragma once
#include <glm/glm.hpp>
#include <vector>

namespace tarmac {

struct Cubic {
    glm::dvec2 p0, p1, p2, p3; // p1, p2: the control points; straight sides repeat the end
};

glm::dvec2 cubicPoint(const Cubic& c, double s);
// Unit tangent at s; at an end whose control point sits on it, the direction towards the
// next distinct control point (the limit of the derivative's direction).
glm::dvec2 cubicTangent(const Cubic& c, double s);

// Offset across the chord of the support circle through (-h, 0) and (h, 0) that leaves
// (-h, 0) at `angle` (radians, left positive) to the chord, at chord coordinate x.
double supportCircleOffset(double h, double angle, double x);

// Whether the piece [s0, s1] of `c`, drawn with end tangents t0 and t1, stays within
// `tol` of both support circles at interior samples.
bool pieceFits(const Cubic& c, double s0, double s1, glm::dvec2 t0, glm::dvec2 t1, double tol);

// Parameters 0 = s0 < s1 < ... < sn = 1 at which to cut `c` so that each piece meets the
// tolerance (metres) against its support circles, tested at interior samples.
std::vector<double> subdivideCubic(const Cubic& c, double tolerance);

} // namespace tarmac

namespace tarmac {

// Points along `c` after its start (its end included) such that the polygon through them
// stays within `tolerance` of the curve: for ground polygons, which are drawn straight.
void flattenCubic(const Cubic& c, double tolerance, std::vector<glm::dvec2>& out);

} // namespace tarmac
