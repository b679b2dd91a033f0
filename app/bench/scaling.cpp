#include "bench/scaling.h"

#include <cmath>

namespace tarmac {

double fixedDensitySide(size_t segments) { return 1000.0 * std::sqrt(double(segments) / kFixedDensityPerKm2); }

Camera scalingCamera() { return Camera{{-150, -150, 150 * std::sqrt(2.0)}, {0, 0, 0}, 45}; }

// 30 m up, 60 degrees down: the top of a 45-degree view meets the ground 39 m out, so at
// 16:9 the view spans about x in [-36, 36], y in [-13, 22] m, inside the smallest square
// (100 m at 100 segments), and every square shows the same density of markings.
Camera fixedDensityCamera() { return Camera{{0, -30 / std::sqrt(3.0), 30}, {0, 0, 0}, 45}; }

} // namespace tarmac
