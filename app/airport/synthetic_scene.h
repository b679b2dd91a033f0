// Synthetic scenes for scaling: random smoothed polylines of 5 m segments (ten to a
// polyline, 15 cm wide), packed into a square. At a fixed area the density grows with
// the count; at a fixed density the square grows with it. `tarmac bench` and the tests
// of the grid's structure use them.
#pragma once
#include <cstddef>

#include "scene/scene.h"

namespace tarmac {

constexpr double kSyntheticSegmentLength = 5.0; // metres

// About `segments` segments (a multiple of ten) in a square of `side` metres centred on
// the origin; the same seed gives the same scene.
Scene syntheticScene(size_t segments, double side, unsigned seed = 1);

} // namespace tarmac
