// CPU reference renderer for coverage, in double precision: each pixel is supersampled
// with stratified jittered rays, and each ground hit is tested against every stroke by
// exact (numerically minimised) distance to the curve. It shares only the curve's
// definition with the shader, none of its evaluation, grid or footprint code.
#pragma once
#include <vector>

#include "camera/camera.h"
#include "marking/curve.h"

namespace tarmac {

struct ReferenceOptions {
    int samplesPerAxis = 16; // 16 x 16 stratified samples per pixel
    unsigned seed = 1;
};

// Coverage in [0, 1], row-major, row 0 at the top.
// `scene` supplies the markings' styles (parallel copies, dashes).
std::vector<double> referenceCoverage(const std::vector<CurveSegment>& segments, const Scene& scene,
                                      const Camera& cam, int width, int height, const ReferenceOptions& opt = {});

// Exact distance from p to the segment's curve (and the chord-frame parameter of the
// nearest point), and whether p lies in the segment's strokes as the style defines them.
double exactCurveDistance(const CurveSegment& s, glm::dvec2 p, double* nearestX = nullptr);
bool insideStroke(const CurveSegment& s, const Marking& style, glm::dvec2 p);

} // namespace tarmac
