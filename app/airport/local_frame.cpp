#include "airport/local_frame.h"

#include <cmath>

namespace tarmac {

namespace {
constexpr double kA = 6378137.0;               // WGS84 semi-major axis, metres
constexpr double kF = 1 / 298.257223563;       // WGS84 flattening
constexpr double kE2 = kF * (2 - kF);          // first eccentricity squared
constexpr double kRad = M_PI / 180;
} // namespace

LocalFrame localFrame(glm::dvec2 datum) {
    double s = std::sin(datum.x * kRad);
    double w = 1 - kE2 * s * s;
    double meridian = kA * (1 - kE2) / (w * std::sqrt(w));
    double primeVertical = kA / std::sqrt(w);
    return {datum, meridian * kRad, primeVertical * std::cos(datum.x * kRad) * kRad};
}

glm::dvec3 wgs84ToEcef(glm::dvec2 latLon) {
    double lat = latLon.x * kRad, lon = latLon.y * kRad;
    double n = kA / std::sqrt(1 - kE2 * std::sin(lat) * std::sin(lat));
    return {n * std::cos(lat) * std::cos(lon), n * std::cos(lat) * std::sin(lon), n * (1 - kE2) * std::sin(lat)};
}

} // namespace tarmac
