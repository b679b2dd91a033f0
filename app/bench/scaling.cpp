#include "bench/scaling.h"

#include <cmath>

namespace tarmac {

double fixedDensitySide(size_t segments) { return 1000.0 * std::sqrt(double(segments) / kFixedDensityPerKm2); }

Camera scalingCamera() { return Camera{{-150, -150, 150 * std::sqrt(2.0)}, {0, 0, 0}, 45}; }

} // namespace tarmac
