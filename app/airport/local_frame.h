// The world frame of an apt.dat airport: x east, y north, metres, in the plane tangent to
// the WGS84 ellipsoid at the airport's datum (GeographicLib's LocalCartesian: a point's
// east and north in the datum's local tangent plane, its height above that plane
// dropped). A simulator that places the airport in its own world (ECEF, or a local
// tangent plane at the datum) finds the markings where the ellipsoid has them, to well
// under a millimetre in x and y at every latitude.
//
// The map is not linear in latitude and longitude, so a Bezier's control points mapped one
// by one give a curve off the mapped curve by the map's second derivative times the square
// of the curve's span: 10 mm on the longest Bezier of the shared test file (1219 m).
// Beziers are therefore cut (exactly, by de Casteljau in latitude and longitude) into
// pieces of at most kMaxMappedBezier before their control points are mapped, which brings
// the worst to a small fraction of a millimetre (tests/test_apt_dat.cpp, AptFrame.*).
#pragma once
#include <glm/glm.hpp>

#include <memory>
#include <vector>

#include "airport/bezier_fit.h"

namespace GeographicLib {
class LocalCartesian;
}

namespace tarmac {

// Control polygon length (metres) of a Bezier mapped by its control points.
constexpr double kMaxMappedBezier = 150;

class LocalFrame {
public:
    LocalFrame(); // at (0, 0)
    explicit LocalFrame(glm::dvec2 datumLatLon);
    LocalFrame(const LocalFrame&);
    LocalFrame& operator=(const LocalFrame&);
    ~LocalFrame();

    glm::dvec2 datum() const { return datum_; } // (lat, lon) degrees
    // East and north of a point on the ellipsoid, metres from the datum.
    glm::dvec2 toLocal(glm::dvec2 latLon) const;
    // A Bezier given in (lat, lon) as consecutive Beziers in the frame, each spanning at
    // most kMaxMappedBezier (its control polygon), first to last.
    std::vector<Cubic> toLocal(const Cubic& latLon) const;

private:
    glm::dvec2 datum_{0};
    std::unique_ptr<GeographicLib::LocalCartesian> plane_;
};

inline LocalFrame localFrame(glm::dvec2 datumLatLon) { return LocalFrame(datumLatLon); }

// Earth-centred, earth-fixed position (metres) of a WGS84 point on the ellipsoid (NIMA
// TR8350.2, a = 6378137 m, 1/f = 298.257223563), written here apart from GeographicLib so
// that the tests measure the frame against an independent truth.
glm::dvec3 wgs84ToEcef(glm::dvec2 latLon);

} // namespace tarmac
