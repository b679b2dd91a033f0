// The scene prepared for the GPU: segments, the domain grid, and their buffer images in
// the shared layout, with the figures `tarmac info` reports.
#pragma once
#include <vector>

#include "curve.h"
#include "grid.h"
#include "layout.h"
#include "scene.h"

namespace tarmac {

struct PreparedScene {
    Scene scene;
    std::vector<CurveSegment> segments; // double precision, world frame
    Grid grid;
    glm::dvec2 localOrigin{0};           // world point that scene-local coordinates start from
    std::vector<gpu::Segment> gpuSegments;
    std::vector<gpu::Marking> gpuMarkings;
    double prepareMs = 0;
};

// Builds segments and grid; positions go to the GPU relative to localOrigin (the scene's
// centre) so float keeps sub-millimetre precision across an airport.
PreparedScene prepareScene(Scene scene, const GridOptions& grid = {});

} // namespace tarmac
