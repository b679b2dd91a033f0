// The world frame of an apt.dat airport: x east, y north, metres from a datum, by a local
// equirectangular map. Linear in (lat, lon), so Bezier control points map exactly and
// Bezier curves stay Bezier curves. Scales are WGS84's radii of curvature at the datum:
// the meridian radius M for latitude, the prime-vertical radius N times cos(latitude) for
// longitude (NIMA TR8350.2, WGS84 a = 6378137 m, 1/f = 298.257223563).
#pragma once
#include <glm/glm.hpp>

namespace tarmac {

struct LocalFrame {
    glm::dvec2 datum{0};   // (lat, lon) degrees
    double metresPerDegLat = 0, metresPerDegLon = 0;

    glm::dvec2 toLocal(glm::dvec2 latLon) const {
        return {(latLon.y - datum.y) * metresPerDegLon, (latLon.x - datum.x) * metresPerDegLat};
    }
};

LocalFrame localFrame(glm::dvec2 datumLatLon);

// Earth-centred, earth-fixed position (metres) of a WGS84 point on the ellipsoid, for
// measuring the frame's error.
glm::dvec3 wgs84ToEcef(glm::dvec2 latLon);

} // namespace tarmac
