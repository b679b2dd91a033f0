#include "airport/local_frame.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

namespace tarmac {

LocalFrame::LocalFrame() : LocalFrame(glm::dvec2(0)) {}

LocalFrame::LocalFrame(glm::dvec2 datumLatLon)
    : datum_(datumLatLon), plane_(std::make_unique<GeographicLib::LocalCartesian>(datumLatLon.x, datumLatLon.y, 0.0)) {}

LocalFrame::LocalFrame(const LocalFrame& o) : datum_(o.datum_), plane_(std::make_unique<GeographicLib::LocalCartesian>(*o.plane_)) {}

LocalFrame& LocalFrame::operator=(const LocalFrame& o) {
    if (this != &o) datum_ = o.datum_, plane_ = std::make_unique<GeographicLib::LocalCartesian>(*o.plane_);
    return *this;
}

LocalFrame::~LocalFrame() = default;

glm::dvec2 LocalFrame::toLocal(glm::dvec2 latLon) const {
    double x, y, z;
    plane_->Forward(latLon.x, latLon.y, 0.0, x, y, z);
    return {x, y};
}

namespace {

// The halves of `c` at s = 1/2 (de Casteljau).
void split(const Cubic& c, Cubic& a, Cubic& b) {
    glm::dvec2 p01 = 0.5 * (c.p0 + c.p1), p12 = 0.5 * (c.p1 + c.p2), p23 = 0.5 * (c.p2 + c.p3);
    glm::dvec2 p012 = 0.5 * (p01 + p12), p123 = 0.5 * (p12 + p23), mid = 0.5 * (p012 + p123);
    a = {c.p0, p01, p012, mid};
    b = {mid, p123, p23, c.p3};
}

void mapPieces(const LocalFrame& f, const Cubic& geo, int depth, std::vector<Cubic>& out) {
    Cubic m{f.toLocal(geo.p0), f.toLocal(geo.p1), f.toLocal(geo.p2), f.toLocal(geo.p3)};
    double polygon = glm::length(m.p1 - m.p0) + glm::length(m.p2 - m.p1) + glm::length(m.p3 - m.p2);
    if (polygon <= kMaxMappedBezier || depth >= 12) return out.push_back(m);
    Cubic a, b;
    split(geo, a, b);
    mapPieces(f, a, depth + 1, out);
    mapPieces(f, b, depth + 1, out);
}

} // namespace

std::vector<Cubic> LocalFrame::toLocal(const Cubic& latLon) const {
    std::vector<Cubic> out;
    mapPieces(*this, latLon, 0, out);
    return out;
}

glm::dvec3 wgs84ToEcef(glm::dvec2 latLon) {
    constexpr double kA = 6378137.0, kF = 1 / 298.257223563, kE2 = kF * (2 - kF), kRad = M_PI / 180;
    double lat = latLon.x * kRad, lon = latLon.y * kRad;
    double n = kA / std::sqrt(1 - kE2 * std::sin(lat) * std::sin(lat));
    return {n * std::cos(lat) * std::cos(lon), n * std::cos(lat) * std::sin(lon), n * (1 - kE2) * std::sin(lat)};
}

} // namespace tarmac
