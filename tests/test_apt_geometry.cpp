// apt.dat geometry: the local frame against the ellipsoid, and the Bezier fit against the
// renderer's own curve, on written cases and every Bezier of the shared 32 airports.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "airport/apt_dat.h"
#include "airport/apt_scene.h"
#include "airport/bezier_fit.h"
#include "airport/local_frame.h"
#include "apt_test_support.h"
#include "marking/curve.h"
#include "marking/gpu_image_check.h"
#include "marking/prepared_scene.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::apt_test;

namespace {

// The parameter of the point of c nearest to p, and the distance.
double nearestOn(const Cubic& c, glm::dvec2 p, double& dist) {
    double best = 0, bestD = 1e300;
    for (int k = 0; k <= 256; ++k) {
        double d = glm::length(cubicPoint(c, k / 256.0) - p);
        if (d < bestD) bestD = d, best = k / 256.0;
    }
    double lo = std::max(0.0, best - 1 / 256.0), hi = std::min(1.0, best + 1 / 256.0);
    for (int it = 0; it < 80; ++it) {
        double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (glm::length(cubicPoint(c, m1) - p) < glm::length(cubicPoint(c, m2) - p)) hi = m2;
        else lo = m1;
    }
    double s = 0.5 * (lo + hi);
    dist = glm::length(cubicPoint(c, s) - p);
    return s;
}

// East and north of a point on the ellipsoid in the plane tangent at `datum`, by the
// textbook rotation of ECEF offsets (Hofmann-Wellenhof, GNSS, 2008, eq. 2.153), apart
// from GeographicLib: the truth the frame is measured against.
glm::dvec2 eastNorth(glm::dvec2 datum, glm::dvec2 latLon) {
    double lat = datum.x * M_PI / 180, lon = datum.y * M_PI / 180;
    glm::dvec3 d = wgs84ToEcef(latLon) - wgs84ToEcef(datum);
    glm::dvec3 east{-std::sin(lon), std::cos(lon), 0};
    glm::dvec3 north{-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)};
    return {glm::dot(d, east), glm::dot(d, north)};
}

// A point about `metres` from `datum` at azimuth `az` (spherical, 0.5% is enough).
glm::dvec2 around(glm::dvec2 datum, double az, double metres) {
    double deg = metres / 111195.0;
    return {datum.x + deg * std::cos(az), datum.y + deg * std::sin(az) / std::cos(datum.x * M_PI / 180)};
}

} // namespace

// The frame against the ellipsoid, for points up to 10 km out at latitudes up to 70 degrees:
// the east and north it gives against the tangent plane's truth (target under 1 cm), and
// what a flat frame must give up, distances against straight ECEF chords (within 1 mm of
// the geodesic at 20 km: d^3 / 24 R^2).
TEST(AptFrame, ErrorAgainstTheEllipsoidOver10Km) {
    for (double lat : {0.0, 30.0, 45.0, 60.0, 70.0}) {
        glm::dvec2 datum{lat, 10};
        LocalFrame f = localFrame(datum);
        EXPECT_EQ(f.toLocal(datum), glm::dvec2(0));
        double worstPlane = 0, worstRadial = 0, worstPair = 0;
        std::vector<std::pair<glm::dvec2, glm::dvec3>> ring;
        for (int k = 0; k < 72; ++k)
            for (double metres : {2000.0, 10000.0}) {
                glm::dvec2 ll = around(datum, k * 5 * M_PI / 180, metres);
                glm::dvec2 local = f.toLocal(ll);
                worstPlane = std::max(worstPlane, glm::length(local - eastNorth(datum, ll)));
                double chord = glm::length(wgs84ToEcef(ll) - wgs84ToEcef(datum));
                worstRadial = std::max(worstRadial, std::abs(glm::length(local) - chord));
                if (metres == 10000.0) ring.push_back({local, wgs84ToEcef(ll)});
            }
        for (size_t i = 0; i < ring.size(); ++i)
            for (size_t j = i + 1; j < ring.size(); ++j)
                worstPair = std::max(worstPair, std::abs(glm::length(ring[i].first - ring[j].first) -
                                                         glm::length(ring[i].second - ring[j].second)));
        std::printf("frame at latitude %4.0f: east, north off the tangent plane by at most %.2e m within 10 km; "
                    "distance from the datum off by %.4f m at 10 km; between points 10 km out, %.4f m\n",
                    lat, worstPlane, worstRadial, worstPair);
        EXPECT_LT(worstPlane, 1e-3); // target 1 cm; the old equirectangular frame: 0.002-43 m
        // Dropping the height under the plane (d^2 / 2R, 7.8 m at 10 km) shortens a
        // distance from the datum by about d^3 / 8 R^2 (3 mm at 10 km) at any latitude.
        EXPECT_LT(worstRadial, 0.01);
        EXPECT_LT(worstPair, 0.02);
    }
}

// A Bezier's control points mapped one by one (the frame is not linear in latitude and
// longitude) against the mapped curve, on every Bezier of the 32 airports: whole, the
// longest are centimetres off; cut into pieces as the import cuts them, within 1 mm.
TEST(AptFrame, MappedControlPointsKeepEveryBezierOfTheSharedFile) {
    double worst = 0, worstWhole = 0, longest = 0;
    size_t curves = 0;
    forEachSharedNodePair([&](const AptImport& imp, const AptNode& p, const AptNode& q) {
        Cubic geo{p.pos, p.out, q.in, q.pos}; // in (lat, lon)
        if (geo.p1 == geo.p0 && geo.p2 == geo.p3) return;
        ++curves;
        longest = std::max(longest, glm::length(imp.frame.toLocal(geo.p3) - imp.frame.toLocal(geo.p0)));
        Cubic whole{imp.frame.toLocal(geo.p0), imp.frame.toLocal(geo.p1), imp.frame.toLocal(geo.p2),
                    imp.frame.toLocal(geo.p3)};
        std::vector<Cubic> pieces = imp.frame.toLocal(geo);
        for (int j = 1; j < 16; ++j) {
            // The mapped curve's point at s, and its distance from the pieces.
            double s = j / 16.0;
            glm::dvec2 truth = imp.frame.toLocal(cubicPoint(geo, s));
            worstWhole = std::max(worstWhole, glm::length(cubicPoint(whole, s) - truth));
            double best = 1e300, d;
            for (const Cubic& c : pieces) nearestOn(c, truth, d), best = std::min(best, d);
            worst = std::max(worst, best);
        }
    });
    std::printf("%zu Bezier curves (longest %.0f m): control points mapped whole %.3f mm off the mapped curve, "
                "in pieces of at most %.0f m %.3f mm\n",
                curves, longest, worstWhole * 1000, kMaxMappedBezier, worst * 1000);
    EXPECT_GT(curves, 1000u);
    EXPECT_GT(worstWhole, 2e-3); // what the cut is for
    EXPECT_LT(worst, 1e-3);
}

// Every Bezier segment of the 32 airports, cut where subdivideCubic cuts it: the
// renderer's curve (marking/curve.h) through each piece's ends and tangents stays within
// 1 cm of the Bezier at 64 points per piece.
TEST(AptBezier, RendererCurveStaysWithin1CmOfEveryBezierInTheSharedFile) {
    double worst = 0;
    size_t pieces = 0, curved = 0;
    forEachSharedNodePair([&](const AptImport& imp, const AptNode& p, const AptNode& q) {
        if (p.out != p.pos || q.in != q.pos) ++curved;
        for (const Cubic& c : imp.frame.toLocal(Cubic{p.pos, p.out, q.in, q.pos})) {
            std::vector<double> cuts = subdivideCubic(c, kBezierTolerance);
            for (size_t k = 0; k + 1 < cuts.size(); ++k) {
                glm::dvec2 a1 = cubicPoint(c, cuts[k]), a2 = cubicPoint(c, cuts[k + 1]);
                if (glm::length(a2 - a1) < 1e-6) continue;
                CurveSegment s = makeSegment(a1, cubicTangent(c, cuts[k]), a2, cubicTangent(c, cuts[k + 1]));
                ++pieces;
                for (int j = 1; j < 64; ++j) {
                    glm::dvec2 local = toChordFrame(s, cubicPoint(c, cuts[k] + (cuts[k + 1] - cuts[k]) * j / 64));
                    worst = std::max(worst, std::abs(local.y - curveOffset(s, local.x)));
                }
            }
        }
    });
    std::printf("Bezier fit: %zu curved segments, %zu pieces, worst distance %.2f mm\n", curved, pieces, worst * 1000);
    EXPECT_GT(curved, 1000u);
    EXPECT_LE(worst, 0.01);
}

// The same bound end to end, on the markings as imported: each pair of consecutive
// points of a marking drawn on its chain (not the offset strokes of hold lines) is found
// on its Bezier, and the renderer's curve through them, with the marking's own normals,
// is compared with the Bezier between them.
TEST(AptBezier, DrawnMarkingsStayWithin1CmOfTheirBeziers) {
    double worst = 0;
    size_t matched = 0;
    for (const std::string& code : allCodes()) {
        AptImport imp = importAptDat(sharedFile(), code);
        struct Box {
            Cubic c;
            glm::dvec2 lo, hi;
        };
        std::vector<Box> cubics;
        for (const AptFeature& f : imp.airport.features)
            for (const AptChain& ch : f.chains)
                for (size_t i = 0, n = ch.nodes.size(); i < (ch.closed ? n : n - 1); ++i) {
                    const AptNode &p = ch.nodes[i], &q = ch.nodes[(i + 1) % n];
                    for (const Cubic& c : imp.frame.toLocal(Cubic{p.pos, p.out, q.in, q.pos})) {
                    glm::dvec2 lo = glm::min(glm::min(c.p0, c.p1), glm::min(c.p2, c.p3)) - 1e-3;
                    glm::dvec2 hi = glm::max(glm::max(c.p0, c.p1), glm::max(c.p2, c.p3)) + 1e-3;
                    cubics.push_back({c, lo, hi});
                    }
                }
        for (const Marking& m : imp.scene.markings) {
            if (m.normals.empty()) continue; // runway markings
            size_t n = m.points.size();
            for (size_t j = 0; j < (m.closed ? n : n - 1); ++j) {
                glm::dvec2 a = m.points[j], b = m.points[(j + 1) % n];
                for (const Box& box : cubics) {
                    if (glm::any(glm::lessThan(a, box.lo)) || glm::any(glm::greaterThan(a, box.hi)) ||
                        glm::any(glm::lessThan(b, box.lo)) || glm::any(glm::greaterThan(b, box.hi)))
                        continue;
                    double da, db;
                    double sa = nearestOn(box.c, a, da), sb = nearestOn(box.c, b, db);
                    if (da > 1e-6 || db > 1e-6 || sb <= sa) continue;
                    auto tangent = [&](size_t k) {
                        glm::dvec2 t{m.normals[k].y, -m.normals[k].x};
                        return glm::dot(t, b - a) < 0 ? -t : t;
                    };
                    CurveSegment seg = makeSegment(a, tangent(j), b, tangent((j + 1) % n));
                    for (int k = 1; k < 32; ++k) {
                        glm::dvec2 local = toChordFrame(seg, cubicPoint(box.c, sa + (sb - sa) * k / 32));
                        worst = std::max(worst, std::abs(local.y - curveOffset(seg, local.x)));
                    }
                    ++matched;
                    break;
                }
            }
        }
    }
    std::printf("drawn markings: %zu pieces found on their Beziers, worst distance %.2f mm\n", matched, worst * 1000);
    EXPECT_GT(matched, 5000u);
    EXPECT_LE(worst, 0.01);
}

TEST(AptBezier, TangentsAtDegenerateHandles) {
    // The handle on its node: the tangent points to the next distinct control point.
    Cubic c{{0, 0}, {0, 0}, {10, 10}, {10, 0}};
    EXPECT_NEAR(cubicTangent(c, 0).x, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(cubicTangent(c, 1).y, -1, 1e-12);
    Cubic line{{0, 0}, {0, 0}, {5, 0}, {5, 0}};
    EXPECT_EQ(subdivideCubic(line, 0.01).size(), 2u); // a straight segment stays one piece
}
