// The reference's stroke predicate: exact distance to the curve by numerical
// minimisation, then the style (parallel copies, caps, dashes) applied to that nearest
// point. Written from METHOD.md's definitions, not from the shader's evaluation.
#include "reference/stroke_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "layout.h"
#include "reference/reference.h"

namespace tarmac {

namespace {

// METHOD.md's minor-arc offset, written out again here in double so the reference does
// not run the shader's code path.
double arc(double halfLength, double q, double c, double s) {
    double root = std::sqrt(c * c + q * s * s);
    return c + root > 0 ? -halfLength * q * s / (c + root) : 0.0;
}

glm::dvec2 localPoint(const CurveSegment& s, double x) {
    double u = std::clamp(x / s.halfLength, -1.0, 1.0);
    double q = (1 - u) * (1 + u), t = 0.5 * (u + 1);
    return {x, (1 - t) * arc(s.halfLength, q, s.c1, s.s1) + t * arc(s.halfLength, q, s.c2, s.s2)};
}

// Below this the curve's largest offset from its chord (about halfLength * |s| / 2) is
// under a nanometre: the chord itself is the curve, and the distance is closed form.
bool isStraight(const CurveSegment& s) { return s.halfLength * std::max(std::abs(s.s1), std::abs(s.s2)) < 1e-9; }

double curveOffsetAt(const CurveSegment& s, double x) { return localPoint(s, x).y; }

} // namespace

GroundBox segmentBox(const CurveSegment& s) {
    GroundBox b{glm::dvec2(std::numeric_limits<double>::infinity()), glm::dvec2(-std::numeric_limits<double>::infinity())};
    for (int i = 0; i <= 256; ++i) {
        glm::dvec2 l = localPoint(s, s.halfLength * (-1 + i / 128.0));
        glm::dvec2 w = s.mid + l.x * s.dir + l.y * glm::dvec2(-s.dir.y, s.dir.x);
        b.lo = glm::min(b.lo, w), b.hi = glm::max(b.hi, w);
    }
    // Sampling at 1/128 of the chord misses at most a sliver of bulge.
    double pad = s.reach + 1e-3 * s.halfLength + 1e-9;
    return {b.lo - pad, b.hi + pad};
}

StrokeTester::StrokeTester(const CurveSegment& s, const Marking& m) : segment(&s), style(&m), box(segmentBox(s)) {
    // The steepest secant over 512 pieces, widened: the slope of a blend of minor arcs
    // changes little over 1/512 of the chord (end angles stay below 80 degrees), and the
    // end tangents' own slopes are included since the steepest point is usually an end.
    double slope = 0, prev = curveOffsetAt(s, -s.halfLength);
    for (int i = 1; i <= 512; ++i) {
        double x = s.halfLength * (-1 + i / 256.0), y = curveOffsetAt(s, x);
        slope = std::max(slope, std::abs(y - prev) / (s.halfLength / 256.0));
        prev = y;
    }
    for (double c : {s.c1, s.c2}) slope = std::max(slope, std::sqrt(std::max(0.0, 1 - c * c)) / std::max(std::abs(c), 1e-3));
    slope = 1.25 * slope + 1e-3;
    rejectBand = s.reach * std::sqrt(1 + slope * slope) * (1 + 1e-9) + 1e-12;
}

bool StrokeTester::contains(glm::dvec2 p) const {
    if (!box.contains(p)) return false;
    const CurveSegment& s = *segment;
    glm::dvec2 r = p - s.mid;
    glm::dvec2 local{glm::dot(r, s.dir), glm::dot(r, glm::dvec2(-s.dir.y, s.dir.x))};
    double x = std::clamp(local.x, -s.halfLength, s.halfLength);
    if (std::abs(local.x - x) > s.reach) return false; // beyond an end by more than the reach
    if (std::abs(local.y - curveOffsetAt(s, x)) > rejectBand) return false;
    return insideStroke(s, *style, p);
}

double exactCurveDistance(const CurveSegment& s, glm::dvec2 world, double* nearestX, double within) {
    glm::dvec2 r = world - s.mid;
    glm::dvec2 p{glm::dot(r, s.dir), glm::dot(r, glm::dvec2(-s.dir.y, s.dir.x))};
    auto d2 = [&](double x) {
        glm::dvec2 q = localPoint(s, x) - p;
        return glm::dot(q, q);
    };
    // A curve point within `within` of p has its chord coordinate within `within` of p's:
    // only that stretch can hold the answer the caller asks for.
    double lo = -s.halfLength, hi = s.halfLength;
    if (within >= 0) lo = std::max(lo, p.x - within), hi = std::min(hi, p.x + within);
    if (isStraight(s) || lo >= hi) {
        double x = std::clamp(p.x, -s.halfLength, s.halfLength);
        if (nearestX) *nearestX = x;
        return std::sqrt(d2(x));
    }
    // The whole segment may hold several local minima (a hairpin): scan it finely. A
    // stretch of at most twice the reach is far shorter than the curve's radius, so a
    // coarser scan brackets the one minimum there.
    const int n = within >= 0 ? 16 : 64;
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    auto at = [&](int i) { return lo + (hi - lo) * i / n; };
    for (int i = 0; i <= n; ++i) {
        double v = d2(at(i));
        if (v < bestD) bestD = v, best = i;
    }
    // Golden-section search on the bracket around the best sample.
    double a0 = at(std::max(best - 1, 0)), b0 = at(std::min(best + 1, n));
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double a = b0 - g * (b0 - a0), b = a0 + g * (b0 - a0), fa = d2(a), fb = d2(b);
    // Each step keeps 0.618 of the bracket: 40 steps take 2/16 of a metre to under a nm.
    for (int i = 0, steps = within >= 0 ? 40 : 60; i < steps; ++i) {
        if (fa < fb) b0 = b, b = a, fb = fa, a = b0 - g * (b0 - a0), fa = d2(a);
        else a0 = a, a = b, fa = fb, b = a0 + g * (b0 - a0), fb = d2(b);
    }
    double x = 0.5 * (a0 + b0);
    // The segment's ends are candidates too: the minimum may sit on one.
    for (double cand : {-s.halfLength, s.halfLength})
        if (d2(cand) <= d2(x)) x = cand;
    if (nearestX) *nearestX = x;
    return std::sqrt(d2(x));
}

bool insideStroke(const CurveSegment& s, const Marking& style, glm::dvec2 p) {
    double x;
    if (exactCurveDistance(s, p, &x, s.reach) > s.reach) return false;
    glm::dvec2 r = p - s.mid;
    glm::dvec2 local{glm::dot(r, s.dir), glm::dot(r, glm::dvec2(-s.dir.y, s.dir.x))};
    // Signed distance to the base curve, positive on its left: from the curve's normal
    // at the nearest point, found by a central difference here.
    double h = 1e-6 * s.halfLength;
    glm::dvec2 q = localPoint(s, x);
    glm::dvec2 tangent = glm::normalize(localPoint(s, std::min(x + h, s.halfLength)) - localPoint(s, std::max(x - h, -s.halfLength)));
    glm::dvec2 normal{-tangent.y, tangent.x};
    bool atStart = std::abs(x + s.halfLength) <= 1e-7 * s.halfLength;
    bool atEnd = std::abs(x - s.halfLength) <= 1e-7 * s.halfLength;
    bool openEnd = (atStart && (s.flags & (gpu::kSegButtStart | gpu::kSegRoundStart))) ||
                   (atEnd && (s.flags & (gpu::kSegButtEnd | gpu::kSegRoundEnd)));
    // Past a join the neighbour's own curve holds the parallel copies (their joins are not
    // rounded); a single line's join is the disc around the vertex.
    if ((atStart || atEnd) && !openEnd && style.lines > 1) return false;
    double side = glm::dot(local - q, normal) >= 0 ? 1.0 : -1.0;
    double signedDistance = (atStart || atEnd) ? side * glm::length(local - q) : glm::dot(local - q, normal);
    bool inAny = false;
    for (int k = 0; k < style.lines && !inAny; ++k) {
        double offset = (k - 0.5 * (style.lines - 1)) * style.spacing;
        // Each copy is the parallel curve at `offset`. At an open end its cap is the disc
        // around its own end point; elsewhere (joins included, where the parallel curve's
        // round join is an arc around the vertex) it is the band |sd - offset| <= w/2.
        double d = openEnd ? glm::length(local - (q + offset * normal)) : std::abs(signedDistance - offset);
        inAny = d <= s.halfWidth;
    }
    if (!inAny) return false;
    // A butt end removes the part of the end disc that lies past the end's normal line.
    for (int end = 0; end < 2; ++end) {
        if (!(s.flags & (end == 0 ? gpu::kSegButtStart : gpu::kSegButtEnd))) continue;
        if (!(end == 0 ? atStart : atEnd)) continue;
        glm::dvec2 outward = end == 0 ? -tangent : tangent;
        if (glm::dot(local - q, outward) > 0) return false;
    }
    if (style.dashOn > 0) {
        double along = s.arcStart + x + s.halfLength;
        if (std::fmod(along, style.dashOn + style.dashOff) >= style.dashOn) return false;
    }
    return true;
}

} // namespace tarmac
