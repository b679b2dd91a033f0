// The scaling runs' scenes (airport/synthetic_scene.h) and camera: a fixed area with
// growing density, and a fixed density over a growing area.
#pragma once
#include <cstddef>

#include "camera/camera.h"
#include "airport/synthetic_scene.h"

namespace tarmac {

constexpr double kFixedAreaSide = 1000.0;        // metres: issue 10's packed square kilometre
constexpr double kFixedDensityPerKm2 = 10000.0;  // segments per square kilometre

// The side of the square that holds `segments` at kFixedDensityPerKm2.
double fixedDensitySide(size_t segments);

// The packed square's oblique view of its middle (issue 10's): 150 m up, looking 45
// degrees down, to the horizon.
Camera scalingCamera();
// The fixed density's view: steep enough that it sees only ground inside the smallest
// square, so a growing scene shows the pass the same markings per pixel.
Camera fixedDensityCamera();

} // namespace tarmac
