// Math unit tests: the closed form, the normal rules and the Euclidean width.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <glm/gtc/packing.hpp>

#include "marking/curve.h"
#include "marking/segment_math.h"

using namespace tarmac;

namespace {

CurveSegment onlySegment(std::vector<glm::dvec2> pts, bool closed = false, bool smooth = true) {
    Scene s;
    Marking m;
    m.points = std::move(pts);
    m.closed = closed;
    m.smooth = smooth;
    s.markings.push_back(m);
    return buildSegments(s).at(0);
}

glm::dvec2 onCircle(glm::dvec2 c, double r, double deg) {
    double a = deg * M_PI / 180.0;
    return c + r * glm::dvec2(std::cos(a), std::sin(a));
}

// Largest |distance to the centre - r| over dense samples of every segment.
double circleDeviation(const std::vector<CurveSegment>& segs, glm::dvec2 c, double r) {
    double worst = 0;
    for (const CurveSegment& s : segs)
        for (int i = 0; i <= 200; ++i)
            worst = std::max(worst, std::abs(glm::length(curvePoint(s, s.halfLength * (-1 + i / 100.0)) - c) - r));
    return worst;
}

// Distance from p to the ellipse x^2/a^2 + y^2/b^2 = 1 by dense search then refinement.
double ellipseDistance(glm::dvec2 p, double a, double b) {
    auto d2 = [&](double t) {
        glm::dvec2 q{a * std::cos(t), b * std::sin(t)};
        return glm::dot(p - q, p - q);
    };
    double best = 0, bestD = d2(0);
    for (int i = 1; i < 720; ++i) {
        double t = 2 * M_PI * i / 720;
        if (d2(t) < bestD) bestD = d2(t), best = t;
    }
    double lo = best - 2 * M_PI / 720, hi = best + 2 * M_PI / 720;
    for (int i = 0; i < 100; ++i) {
        double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        (d2(m1) < d2(m2) ? hi : lo) = (d2(m1) < d2(m2) ? m2 : m1);
    }
    return std::sqrt(d2(0.5 * (lo + hi)));
}

double ellipseError(int n, bool smooth) {
    Scene s;
    Marking m;
    for (int i = 0; i < n; ++i) {
        double t = 2 * M_PI * i / n;
        m.points.push_back({20 * std::cos(t), 10 * std::sin(t)});
    }
    m.closed = true;
    m.smooth = smooth;
    s.markings.push_back(m);
    double worst = 0;
    for (const CurveSegment& seg : buildSegments(s))
        for (int i = 0; i <= 400; ++i)
            worst = std::max(worst, ellipseDistance(curvePoint(seg, seg.halfLength * (-1 + i / 200.0)), 20, 10));
    return worst;
}

} // namespace

TEST(Curve, CircleFromPointsIsExact) {
    // Unevenly spaced points on one circle: every segment must lie on it.
    glm::dvec2 c{12, -7};
    std::vector<glm::dvec2> pts;
    for (double deg : {0.0, 17.0, 50.0, 61.0, 110.0, 140.0, 200.0, 260.0, 300.0})
        pts.push_back(onCircle(c, 35, deg));
    Scene s;
    s.markings.push_back({.points = pts, .closed = true});
    std::vector<CurveSegment> segs = buildSegments(s);
    EXPECT_LT(circleDeviation(segs, c, 35), 1e-9);
    // Open polyline: end tangents from the mirrored-circle rule are exact as well.
    s.markings[0].closed = false;
    EXPECT_LT(circleDeviation(buildSegments(s), c, 35), 1e-9);
}

TEST(Curve, CircleFromNormalsIsExact) {
    glm::dvec2 c{0, 0};
    Marking m;
    for (double deg : {10.0, 40.0, 95.0})
        m.points.push_back(onCircle(c, 8, deg)), m.normals.push_back(-glm::normalize(onCircle(c, 8, deg) - c));
    Scene s;
    s.markings.push_back(m);
    EXPECT_LT(circleDeviation(buildSegments(s), c, 8), 1e-9);
}

TEST(Curve, StraightSegmentsAreExactlyStraight) {
    CurveSegment s = onlySegment({{-3, 1}, {5, 4}, {13, 7}});
    EXPECT_EQ(s.s1, 0.0);
    EXPECT_EQ(s.s2, 0.0);
    for (int i = 0; i <= 10; ++i) EXPECT_EQ(curveOffset(s, s.halfLength * (-1 + i / 5.0)), 0.0);
    eval32::TM_Shape f{float(s.halfLength), float(s.c1), float(s.s1), float(s.c2), float(s.s2)};
    for (int i = 0; i <= 10; ++i) {
        eval32::TM_CurveSample c = eval32::tm_curveAt(f, f.halfLength * (-1 + i / 5.0f));
        EXPECT_EQ(c.y, 0.0f);
        EXPECT_EQ(c.dy, 0.0f);
    }
}

TEST(Curve, NearlyStraightIsFiniteAndRight) {
    // Tangents 1e-9 rad off the chord: the seed's centre would be at ~1e10 m.
    const double a = 1e-9, L = 100;
    CurveSegment s = makeSegment({0, 0}, {std::cos(a), std::sin(a)}, {L, 0}, {std::cos(a), -std::sin(a)});
    // Exact circular sagitta: (L/2) tan(a/2).
    double sagitta = 0.5 * L * std::tan(0.5 * a);
    EXPECT_NEAR(curveOffset(s, 0), sagitta, 1e-6 * sagitta);
    eval32::TM_Shape f{float(s.halfLength), float(s.c1), float(s.s1), float(s.c2), float(s.s2)};
    for (int i = 0; i <= 20; ++i) {
        float x = f.halfLength * (-1 + i / 10.0f);
        eval32::TM_CurveSample c = eval32::tm_curveAt(f, x);
        ASSERT_TRUE(std::isfinite(c.y) && std::isfinite(c.dy));
        double exact = curveOffset(s, x);
        EXPECT_NEAR(c.y, exact, 1e-5 * sagitta + 1e-30);
    }
    eval32::TM_Nearest n = eval32::tm_nearest(f, {10.0f, 0.07f});
    EXPECT_NEAR(n.signedDistance, 0.07f, 1e-6f);
}

TEST(Curve, EllipseFiguresOfMethodMd) {
    // METHOD.md: N = 6: 0.86 m (polyline 2.03 m); 16: 0.055 m (0.36 m); 32: 0.0056 m (0.095 m).
    struct Row { int n; double smooth, poly; } rows[] = {{6, 0.86, 2.03}, {16, 0.055, 0.36}, {32, 0.0056, 0.095}};
    for (const Row& r : rows) {
        double e = ellipseError(r.n, true), p = ellipseError(r.n, false);
        std::printf("[ellipse] N=%d: smoothed %.4f m (METHOD.md %.4f), polyline %.4f m (%.3f)\n", r.n, e, r.smooth, p, r.poly);
        EXPECT_NEAR(e, r.smooth, 0.03 * r.smooth) << "N=" << r.n;
        EXPECT_NEAR(p, r.poly, 0.03 * r.poly) << "N=" << r.n;
    }
}

TEST(Curve, EuclideanWidthOnArcsUpTo60Degrees) {
    // Arc of radius R whose tangent meets the chord at `deg`: the shader's distance must
    // be the true distance |R - |p - c|| (the seed's guide distance is 1.96x at 60 deg).
    const double R = 30;
    for (double deg : {5.0, 15.0, 30.0, 45.0, 60.0}) {
        double a = deg * M_PI / 180.0;
        glm::dvec2 c{0, 0};
        glm::dvec2 p1 = onCircle(c, R, 90 + deg), p2 = onCircle(c, R, 90 - deg);
        // Travelling clockwise (p1 left, p2 right) over the top of the circle.
        CurveSegment s = makeSegment(p1, {std::cos(a), std::sin(a)}, p2, {std::cos(-a), std::sin(-a)});
        eval64::TM_Shape d{s.halfLength, s.c1, s.s1, s.c2, s.s2};
        eval32::TM_Shape f{float(s.halfLength), float(s.c1), float(s.s1), float(s.c2), float(s.s2)};
        double worst64 = 0, worst32 = 0;
        for (int i = 0; i <= 40; ++i)
            for (double off : {-0.3, -0.075, 0.075, 0.3}) {
                double ang = (90 + deg) - 2 * deg * (0.02 + 0.96 * i / 40.0);
                glm::dvec2 p = onCircle(c, R + off, ang);
                glm::dvec2 local = toChordFrame(s, p);
                double truth = off; // outside the circle is the left of the clockwise curve
                worst64 = std::max(worst64, std::abs(eval64::tm_nearest(d, local).signedDistance - truth));
                worst32 = std::max(worst32, std::abs(eval32::tm_nearest(f, glm::vec2(local)).signedDistance - truth));
            }
        std::printf("[width] %2.0f deg arc, R 30 m: distance error double %.2e m, float %.2e m\n", deg, worst64, worst32);
        EXPECT_LT(worst64, 1e-8) << deg << " deg";
        EXPECT_LT(worst32, 1e-5) << deg << " deg";
    }
}

TEST(Curve, SteepSegmentsAreSplitAndStayFinite) {
    // Three points of a circle 170 degrees apart: the arcs' end angles (85 degrees) exceed
    // the limit, so they are split, and the result still lies on the circle.
    glm::dvec2 c{5, 5};
    Scene s;
    s.markings.push_back({.points = {onCircle(c, 10, 0), onCircle(c, 10, 170), onCircle(c, 10, 340)}});
    std::vector<CurveSegment> segs = buildSegments(s);
    EXPECT_GT(segs.size(), 2u);
    for (const CurveSegment& seg : segs) {
        EXPECT_GE(seg.c1, std::cos(kMaxEndAngleDeg * M_PI / 180) - 1e-12);
        EXPECT_GE(seg.c2, std::cos(kMaxEndAngleDeg * M_PI / 180) - 1e-12);
    }
    EXPECT_LT(circleDeviation(segs, c, 10), 1e-9);
}

TEST(Curve, DegenerateInputStaysFinite) {
    Scene s;
    s.markings.push_back({.points = {{0, 0}, {0, 0}, {1, 0}, {0, 0}, {0, 0}, {1e-12, 0}, {5, 5}}});
    for (const CurveSegment& seg : buildSegments(s)) {
        for (double v : {seg.c1, seg.s1, seg.c2, seg.s2, seg.halfLength}) ASSERT_TRUE(std::isfinite(v));
        for (int i = 0; i <= 10; ++i) ASSERT_TRUE(std::isfinite(curveOffset(seg, seg.halfLength * (-1 + i / 5.0))));
    }
}

TEST(Coverage, FootprintCdfIsTheTrapezoid) {
    // Against numeric integration of the sum of two uniform variables.
    for (double a : {0.0, 0.3, 1.0}) {
        for (double b : {0.0, 0.2, 1.7}) {
            for (double s : {-2.0, -0.8, -0.3, 0.0, 0.1, 0.6, 1.5}) {
                int n = 1000, hits = 0;
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j) {
                        double x = a * ((i + 0.5) / n - 0.5), y = b * ((j + 0.5) / n - 0.5);
                        hits += (x + y <= s);
                    }
                EXPECT_NEAR(eval64::tm_footprintCdf(s, a, b), double(hits) / (n * n), 2e-3)
                    << a << " " << b << " " << s;
            }
        }
    }
}

TEST(Coverage, ButtEndCutsFlush) {
    // A straight bar from x = 0 to 10 (half width 0.5) under a 1 m axis-aligned footprint:
    // at the butt end the coverage halves exactly where the pixel centre is on the cut.
    CurveSegment s = makeSegment({0, 0}, {1, 0}, {10, 0}, {1, 0});
    eval64::TM_Shape d{s.halfLength, s.c1, s.s1, s.c2, s.s2};
    auto cov = [&](glm::dvec2 world, uint32_t flags) {
        eval64::TM_Style st{0.5, 1u, 0.0, 0.0, 0.0, 0.0};
        return eval64::tm_segmentCoverage(d, st, flags, toChordFrame(s, world), {1, 0}, {0, 1});
    };
    uint32_t butt = gpu::kSegButtStart | gpu::kSegButtEnd;
    EXPECT_NEAR(cov({5, 0}, butt), 1.0, 1e-12);
    EXPECT_NEAR(cov({10, 0}, butt), 0.5, 1e-12);
    EXPECT_NEAR(cov({10.25, 0}, butt), 0.25, 1e-12);
    EXPECT_NEAR(cov({10.6, 0}, butt), 0.0, 1e-12);
    EXPECT_NEAR(cov({10, 0.5}, butt), 0.25, 1e-12); // corner: half times half
    EXPECT_GT(cov({10.4, 0}, gpu::kSegRoundEnd), 0.3); // a round cap reaches past the end
}

// A bar shorter than the footprint along it (a threshold stripe 8 km out): both of its
// cuts lie inside the footprint, and the fraction between them is the two fractions
// added, less 1. Their product counted any bar as at least a quarter of the footprint
// along it: 5.5 times the ink of a 1 m bar under a 20 m footprint.
TEST(Coverage, ABarShorterThanTheFootprintKeepsItsInk) {
    const double w = 20, halfWidth = 0.5;
    uint32_t butt = gpu::kSegButtStart | gpu::kSegButtEnd;
    for (double length : {0.5, 2.0, 10.0, 40.0}) {
        CurveSegment s = makeSegment({0, 0}, {1, 0}, {length, 0}, {1, 0});
        eval64::TM_Shape d{s.halfLength, s.c1, s.s1, s.c2, s.s2};
        eval64::TM_Style st{halfWidth, 1u, 0.0, 0.0, 0.0, 0.0};
        auto cov = [&](glm::dvec2 world) {
            return eval64::tm_segmentCoverage(d, st, butt, toChordFrame(s, world), {w, 0}, {0, w});
        };
        // Centred: the bar's area over the footprint's, when it lies wholly inside.
        if (length < w) EXPECT_NEAR(cov({0.5 * length, 0}), 2 * halfWidth * length / (w * w), 1e-12) << length;
        // Over all footprint positions the coverage integrates to the bar's area (the
        // ink a tiling of pixels adds up).
        double step = w / 32, integral = 0;
        for (double x = -w - length; x <= 2 * w + length; x += step)
            for (double y = -w; y <= w; y += step) integral += cov({x, y}) * step * step;
        EXPECT_NEAR(integral / (2 * halfWidth * length), 1.0, 0.01) << length << " m bar";
    }
}

// Ink a tiling of footprints (edges jx, jy) adds up over every segment of the scene's
// markings: the coverage summed over a lattice of footprint centres, times a footprint's
// area. Footprints that tile the plane count every point once, so this is the painted
// area exactly when each footprint's coverage is the fraction of it painted.
template <typename Eval>
double latticeInk(const Scene& scene, glm::dvec2 jx, glm::dvec2 jy, int steps, Eval eval) {
    double sum = 0, area = std::abs(jx.x * jy.y - jx.y * jy.x);
    for (const CurveSegment& s : buildSegments(scene)) {
        const Marking& m = scene.markings[s.marking];
        glm::dvec2 n{-s.dir.y, s.dir.x};
        glm::dvec2 fx{glm::dot(jx, s.dir), glm::dot(jx, n)}, fy{glm::dot(jy, s.dir), glm::dot(jy, n)};
        for (int i = -steps; i <= steps; ++i)
            for (int j = -steps; j <= steps; ++j) {
                glm::dvec2 p = double(i) * jx + double(j) * jy + glm::dvec2(0.37, 0.71);
                sum += eval(s, m, toChordFrame(s, p), fx, fy) * area;
            }
    }
    return sum;
}

double coverage64(const CurveSegment& s, const Marking& m, glm::dvec2 p, glm::dvec2 fx, glm::dvec2 fy) {
    eval64::TM_Shape d{s.halfLength, s.c1, s.s1, s.c2, s.s2};
    eval64::TM_Style st{s.halfWidth, 1u, 0.0, m.dashOn, m.dashOff, s.arcStart, s.joinTurn1, s.joinTurn2};
    return eval64::tm_segmentCoverage(d, st, s.flags & 0xFu, p, fx, fy);
}

double coverage32(const CurveSegment& s, const Marking& m, glm::dvec2 p, glm::dvec2 fx, glm::dvec2 fy) {
    eval32::TM_Shape d{float(s.halfLength), float(s.c1), float(s.s1), float(s.c2), float(s.s2)};
    eval32::TM_Style st{float(s.halfWidth), 1u, 0.0f, float(m.dashOn), float(m.dashOff), float(s.arcStart),
                        float(s.joinTurn1), float(s.joinTurn2)};
    return eval32::tm_segmentCoverage(d, st, s.flags & 0xFu, glm::vec2(p), glm::vec2(fx), glm::vec2(fy));
}

TEST(Coverage, QuadWithinHalfPlanesIsTheClippedArea) {
    // The exact cut of a footprint (a convex quad) by half-planes, against counting
    // a dense grid of its points: random quads and lines, some of them inactive (a zero
    // normal), some through the quad's corners or along its edges.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1, 1);
    int cases = 0;
    for (int c = 0; c < 60; ++c) {
        glm::dvec2 jx{2 + u(rng), u(rng)}, jy{u(rng), 2 + u(rng)}, skew{0.3 * u(rng), 0.3 * u(rng)};
        glm::dvec2 q[4] = {-0.5 * (jx + jy), 0.5 * (jx - jy) + skew, 0.5 * (jx + jy), 0.5 * (jy - jx) - skew};
        glm::dvec2 n[3];
        double o[3];
        for (int k = 0; k < 3; ++k) {
            double a = M_PI * u(rng);
            n[k] = {std::cos(a), std::sin(a)};
            o[k] = u(rng);
            if (c % 5 == k) n[k] = {0, 0}, o[k] = 1;                               // none
            if (c % 7 == k) o[k] = glm::dot(q[k], n[k]);                           // through a corner
            if (c % 11 == k) n[k] = glm::normalize(glm::dvec2(q[1].y - q[0].y, q[0].x - q[1].x)), o[k] = glm::dot(q[0], n[k]);
        }
        double twice = eval64::tm_quadWithin(q[0], q[1], q[2], q[3], n[0], o[0], n[1], o[1], n[2], o[2], {0, 0}, 1);
        // The grid's count over the quad's parallelogram cell (u, v in [0, 1]) of the bilinear map.
        const int g = 600;
        double inside = 0, total = 0;
        for (int i = 0; i < g; ++i)
            for (int j = 0; j < g; ++j) {
                double s = (i + 0.5) / g, t = (j + 0.5) / g;
                glm::dvec2 p = (1 - s) * (1 - t) * q[0] + s * (1 - t) * q[1] + s * t * q[2] + (1 - s) * t * q[3];
                glm::dvec2 ds = (1 - t) * (q[1] - q[0]) + t * (q[2] - q[3]), dt = (1 - s) * (q[3] - q[0]) + s * (q[2] - q[1]);
                double jac = std::abs(ds.x * dt.y - ds.y * dt.x);
                total += jac;
                if (glm::dot(p, n[0]) <= o[0] && glm::dot(p, n[1]) <= o[1] && glm::dot(p, n[2]) <= o[2]) inside += jac;
            }
        double quad = 0.5 * std::abs((q[2] - q[0]).x * (q[3] - q[1]).y - (q[2] - q[0]).y * (q[3] - q[1]).x);
        EXPECT_NEAR(0.5 * twice / quad, inside / total, 5e-3) << "case " << c;
        cases += inside > 0 && inside < total;
    }
    EXPECT_GT(cases, 20); // most cases cut the quad
}

TEST(Coverage, AnObliqueBarUnderALargeFootprintKeepsItsInk) {
    // A threshold stripe (45.7 x 1.75 m) under the footprints of an approach 8 km out
    // (46 m across, 110 m along, slightly sheared), turned from the view: the product of
    // the fractions along and across counted 1.04-1.39 times its area from 10 to 60
    // degrees (both parts of the footprint straddled, and they are not independent).
    for (double deg : {0.0, 10.0, 30.0, 60.0, 90.0}) {
        double a = deg * M_PI / 180;
        glm::dvec2 along{std::sin(a), std::cos(a)};
        Scene scene;
        scene.markings.push_back({.points = {-22.85 * along, 22.85 * along}, .smooth = false, .width = 1.75,
                                  .cap = Cap::Butt});
        double ink = 45.7 * 1.75;
        EXPECT_NEAR(latticeInk(scene, {46, 0}, {8, 110}, 3, coverage64) / ink, 1.0, 1e-9) << deg << " degrees";
        EXPECT_NEAR(latticeInk(scene, {46, 0}, {8, 110}, 3, coverage32) / ink, 1.0, 1e-4) << deg << " degrees, float";
    }
}

TEST(Coverage, ACornerUnderAWideFootprintKeepsItsInk) {
    // A 15 cm line turning 50 degrees at a corner (a coarse level's straight pieces of a
    // curve), under footprints 20 and 80 times its width: the end point's disc, seen as a
    // straight band across the whole footprint, counted the corner's far side many times
    // over. Far away the edges run on to the cut (a mitre): the ink is the two strips'
    // area plus the mitre's, within 0.1% (the round join's area differs by hw^2 (tan t - t)).
    double turn = 50 * M_PI / 180, hw = 0.075;
    Scene scene;
    scene.markings.push_back({.points = {{-20, 0}, {0, 0}, {20 * std::cos(turn), 20 * std::sin(turn)}},
                              .smooth = false, .width = 2 * hw, .cap = Cap::Butt});
    double ink = 2 * hw * 40; // each piece runs to the bisector through the corner: 2 hw L exactly
    for (double size : {3.0, 12.0}) {
        double measured = latticeInk(scene, {size, 0.3 * size}, {-0.2 * size, 1.1 * size}, int(80 / size), coverage64);
        EXPECT_NEAR(measured / ink, 1.0, 1e-3) << size << " m footprints";
    }
}

TEST(Coverage, FootprintCdfBandIsStableInFloat) {
    // A 15 cm line's band under a footprint whose projected edges differ by up to 10^6:
    // thin footprints far away. The band is a difference of two CDFs, so the float CDF
    // must carry absolute error near float epsilon, not epsilon times hi / lo.
    const float halfWidth = 0.075f, hi = 2.0f;
    const double peak = 2.0 * halfWidth / hi;
    double worst = 0;
    for (double ratio : {1.0, 0.3, 1e-1, 1e-2, 1e-3, 3e-4, 1.01e-4, 1e-5, 1e-6}) {
        float lo = float(hi * ratio);
        for (int i = -200; i <= 200; ++i) {
            float d = float(i) * 0.006f;
            double band64 = eval64::tm_footprintCdf(double(halfWidth) - double(d), hi, lo) -
                            eval64::tm_footprintCdf(-double(halfWidth) - double(d), hi, lo);
            float band32 = eval32::tm_footprintCdf(halfWidth - d, hi, lo) - eval32::tm_footprintCdf(-halfWidth - d, hi, lo);
            // Relative to the band, with a floor of a few float steps at 0.5 where it is 0.
            double error = std::abs(double(band32) - band64);
            if (band64 > 1e-3 * peak) worst = std::max(worst, error / band64);
            EXPECT_LT(error, 1e-3 * band64 + 2.5e-7) << "lo/hi " << ratio << " d " << d;
        }
    }
    std::printf("worst relative error of a 15 cm band in float: %.2e\n", worst);
}

TEST(Curve, SharpJoinFlagAgreesWithTheHalfFloatsTheGpuReads) {
    // Turns within a few half-float steps (0.028 degrees at 30) of 60 degrees: the flag
    // the CPU sets must be what the shader's per-end test on the packed turns decides.
    int sharp = 0, smooth = 0;
    for (int i = -200; i <= 200; ++i) {
        double turn = (60.0 + i * 0.0005) * M_PI / 180.0;
        CurveSegment before = makeSegment({-10, 0}, {1, 0}, {0, 0}, {1, 0});
        glm::dvec2 dir{std::cos(turn), std::sin(turn)};
        CurveSegment after = makeSegment({0, 0}, dir, 10.0 * dir, dir);
        setJoinCut(before, after);
        glm::vec2 onGpuBefore = glm::unpackHalf2x16(glm::packHalf2x16(glm::vec2(float(before.joinTurn1), float(before.joinTurn2))));
        glm::vec2 onGpuAfter = glm::unpackHalf2x16(glm::packHalf2x16(glm::vec2(float(after.joinTurn1), float(after.joinTurn2))));
        bool gpuCutsBefore = std::abs(onGpuBefore.y) <= gpu::kSharpHalfTurn;
        bool gpuCutsAfter = std::abs(onGpuAfter.x) <= gpu::kSharpHalfTurn;
        ASSERT_EQ(gpuCutsBefore, gpuCutsAfter) << "turn " << turn;
        EXPECT_EQ((before.flags & gpu::kSegSharpJoin) != 0, !gpuCutsBefore) << "turn " << turn;
        EXPECT_EQ((after.flags & gpu::kSegSharpJoin) != 0, !gpuCutsAfter) << "turn " << turn;
        (gpuCutsBefore ? smooth : sharp)++;
    }
    EXPECT_GT(sharp, 0);
    EXPECT_GT(smooth, 0);
}
