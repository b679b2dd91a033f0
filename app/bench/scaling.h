// Synthetic scenes for the scaling runs: random smoothed polylines of 5 m segments (ten
// to a polyline, 15 cm wide), packed into a square. At a fixed area the density grows
// with the count; at a fixed density the square grows with it.
#pragma once
#include <cstddef>

#include "camera/camera.h"
#include "scene/scene.h"

namespace tarmac {

constexpr double kScalingSegmentLength = 5.0;     // metres
constexpr double kFixedAreaSide = 1000.0;        // metres: issue 10's packed square kilometre
constexpr double kFixedDensityPerKm2 = 10000.0;  // segments per square kilometre

// About `segments` segments (a multiple of ten) in a square of `side` metres centred on
// the origin; the same seed gives the same scene.
Scene syntheticScene(size_t segments, double side, unsigned seed = 1);

// The side of the square that holds `segments` at kFixedDensityPerKm2.
double fixedDensitySide(size_t segments);

// One oblique view of the middle of every synthetic scene, seeing the same ground
// whatever the square's size: 150 m up, looking 45 degrees down.
Camera scalingCamera();

} // namespace tarmac
