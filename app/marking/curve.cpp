#include "marking/curve.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/packing.hpp>

#include "layout.h"
#include "marking/segment_math.h"

namespace tarmac {

static glm::dvec2 leftNormal(glm::dvec2 e) { return {-e.y, e.x}; }

static glm::dvec2 unitOr(glm::dvec2 v, glm::dvec2 fallback) {
    double len = glm::length(v);
    return len > 0 ? v / len : fallback;
}

std::vector<glm::dvec2> distinctPoints(const std::vector<glm::dvec2>& points, bool closed) {
    std::vector<glm::dvec2> out;
    for (glm::dvec2 p : points)
        if (out.empty() || p != out.back()) out.push_back(p);
    if (closed && out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
}

std::vector<glm::dvec2> polylineTangents(const std::vector<glm::dvec2>& pts,
                                         const std::vector<glm::dvec2>& normals, bool closed) {
    const size_t n = pts.size();
    std::vector<glm::dvec2> t(n);
    if (n < 2) return t;
    auto chord = [&](size_t i, size_t j) { return pts[j] - pts[i]; };
    std::vector<bool> known(n, false);
    for (size_t i = 0; i < n; ++i) {
        bool interior = closed || (i > 0 && i + 1 < n);
        size_t prev = (i + n - 1) % n, next = (i + 1) % n;
        glm::dvec2 along = interior ? chord(prev, next) : (i == 0 ? chord(0, 1) : chord(n - 2, n - 1));
        if (!normals.empty()) {
            glm::dvec2 nrm = normals[i];
            glm::dvec2 tan{nrm.y, -nrm.x};
            if (glm::length(tan) > 1e-12) {
                tan = glm::normalize(tan);
                t[i] = glm::dot(tan, along) < 0 ? -tan : tan;
                known[i] = true;
                continue;
            }
        }
        if (interior) {
            // Tangent at the middle point of the circle through three points; stays
            // finite and becomes the chord direction when they are collinear.
            glm::dvec2 d1 = chord(prev, i), d2 = chord(i, next);
            double l1 = glm::length(d1), l2 = glm::length(d2);
            glm::dvec2 tan = (l2 / l1) * d1 + (l1 / l2) * d2;
            t[i] = unitOr(tan, unitOr(d2, {1, 0}));
            known[i] = true;
        }
    }
    if (!closed) {
        // Open ends mirror the neighbour's tangent across the end chord's bisector.
        auto mirrored = [&](size_t end, size_t neighbour) {
            glm::dvec2 e = glm::normalize(pts[std::max(end, neighbour)] - pts[std::min(end, neighbour)]);
            if (n == 2 || !known[neighbour]) return e;
            return unitOr(2.0 * glm::dot(t[neighbour], e) * e - t[neighbour], e);
        };
        if (!known[0]) t[0] = mirrored(0, 1);
        if (!known[n - 1]) t[n - 1] = mirrored(n - 1, n - 2);
    }
    return t;
}

CurveSegment makeSegment(glm::dvec2 p1, glm::dvec2 t1, glm::dvec2 p2, glm::dvec2 t2) {
    CurveSegment s{};
    s.p1 = p1;
    s.p2 = p2;
    s.mid = 0.5 * (p1 + p2);
    s.dir = glm::normalize(p2 - p1);
    s.halfLength = 0.5 * glm::length(p2 - p1);
    glm::dvec2 n = leftNormal(s.dir);
    s.c1 = glm::dot(t1, s.dir);
    s.s1 = -glm::dot(t1, n);
    s.c2 = glm::dot(t2, s.dir);
    s.s2 = glm::dot(t2, n);
    return s;
}

// Signed angle from the chord direction e to the tangent t (left positive).
static double angleTo(glm::dvec2 e, glm::dvec2 t) { return std::atan2(glm::dot(t, leftNormal(e)), glm::dot(t, e)); }

static glm::dvec2 rotated(glm::dvec2 e, double angle) {
    return std::cos(angle) * e + std::sin(angle) * leftNormal(e);
}

// Appends the segment p1 -> p2, halving it on the support circle of its steeper end until
// both end angles are below kMaxEndAngleDeg. A half of a circular arc is that circle
// again, so circles stay exact.
static void appendSplit(std::vector<CurveSegment>& out, glm::dvec2 p1, glm::dvec2 t1, glm::dvec2 p2,
                        glm::dvec2 t2, int depth) {
    const double limit = kMaxEndAngleDeg * M_PI / 180.0, splitLimit = kMaxSplitAngleDeg * M_PI / 180.0;
    glm::dvec2 e = glm::normalize(p2 - p1);
    // The end at p2 is measured mirrored, as the closed form does: its circle's angle is
    // the tangent's angle with the chord taken backwards.
    double a1 = angleTo(e, t1), a2 = -angleTo(e, t2);
    if (std::abs(a1) > splitLimit) t1 = rotated(e, std::copysign(limit, a1)), a1 = std::copysign(limit, a1);
    if (std::abs(a2) > splitLimit) t2 = rotated(e, -std::copysign(limit, a2)), a2 = std::copysign(limit, a2);
    CurveSegment s = makeSegment(p1, t1, p2, t2);
    if (std::max(std::abs(a1), std::abs(a2)) <= limit + 1e-12 || depth >= 6) {
        if (std::max(std::abs(a1), std::abs(a2)) > limit + 1e-12) {
            // Give up on the curve rather than emit an unbounded slope: straight chord.
            s.c1 = s.c2 = 1;
            s.s1 = s.s2 = 0;
        }
        out.push_back(s);
        return;
    }
    // Mid-arc point of the steeper end's circle; the tangent there is parallel to the chord.
    double theta = std::abs(a1) >= std::abs(a2) ? a1 : a2;
    glm::dvec2 m = s.mid + leftNormal(e) * (s.halfLength * std::tan(0.5 * theta));
    appendSplit(out, p1, t1, m, e, depth + 1);
    appendSplit(out, m, e, p2, t2, depth + 1);
}

glm::dvec2 endTangent(const CurveSegment& s, int end) {
    glm::dvec2 n = leftNormal(s.dir);
    return glm::normalize(end == 0 ? s.c1 * s.dir - s.s1 * n : s.c2 * s.dir + s.s2 * n);
}

void setJoinCut(CurveSegment& before, CurveSegment& after) {
    glm::dvec2 ta = endTangent(before, 1), tb = endTangent(after, 0);
    double turn = std::atan2(ta.x * tb.y - ta.y * tb.x, glm::dot(ta, tb));
    double half = std::clamp(0.5 * turn, -85.0 * M_PI / 180.0, 85.0 * M_PI / 180.0);
    // Decided on the half float the GPU reads (Segment.joinTurns), not on the double: within
    // a half float's step of 60 degrees the two could disagree, and the shader would then
    // drop the cut of a join the grid and the max-combining treat as smooth, or keep it.
    float halfOnGpu = glm::unpackHalf2x16(glm::packHalf2x16(glm::vec2(float(half), 0.0f))).x;
    if (std::abs(halfOnGpu) > gpu::kSharpHalfTurn) {
        before.flags |= gpu::kSegSharpJoin;
        after.flags |= gpu::kSegSharpJoin;
    }
    before.joinTurn2 = half;        // from ta to the cut's normal
    after.joinTurn1 = half - turn;  // from -tb (outward at the start) to minus it: the same line
}

std::vector<CurveSegment> polylineSegments(const std::vector<glm::dvec2>& points,
                                           const std::vector<glm::dvec2>& fileNormals, bool closedLine, bool smooth) {
    std::vector<CurveSegment> out;
    std::vector<glm::dvec2> pts = distinctPoints(points, closedLine);
    bool closed = closedLine && pts.size() >= 3;
    if (pts.size() < 2) return out;
    std::vector<glm::dvec2> normals = pts.size() == points.size() ? fileNormals : std::vector<glm::dvec2>{};
    std::vector<glm::dvec2> tan = polylineTangents(pts, normals, closed);
    size_t count = closed ? pts.size() : pts.size() - 1;
    for (size_t i = 0; i < count; ++i) {
        size_t j = (i + 1) % pts.size();
        glm::dvec2 chordDir = glm::normalize(pts[j] - pts[i]);
        if (smooth)
            appendSplit(out, pts[i], tan[i], pts[j], tan[j], 0);
        else
            out.push_back(makeSegment(pts[i], chordDir, pts[j], chordDir));
    }
    return out;
}

std::vector<CurveSegment> ringSegments(const Ring& ring) {
    if (ring.leaving.empty()) return polylineSegments(ring.points, ring.normals, true, ring.smooth);
    std::vector<CurveSegment> out;
    const size_t n = ring.points.size();
    for (size_t i = 0; i < n; ++i) {
        size_t j = (i + 1) % n;
        if (ring.points[i] == ring.points[j]) continue;
        appendSplit(out, ring.points[i], glm::normalize(ring.leaving[i]), ring.points[j], glm::normalize(ring.arriving[j]), 0);
    }
    return out;
}

std::vector<CurveSegment> buildSegments(const Scene& scene) {
    std::vector<CurveSegment> out;
    for (size_t mi = 0; mi < scene.markings.size(); ++mi) {
        const Marking& m = scene.markings[mi];
        bool closed = m.closed && distinctPoints(m.points, true).size() >= 3;
        size_t first = out.size();
        std::vector<CurveSegment> line = polylineSegments(m.points, m.normals, m.closed, m.smooth);
        out.insert(out.end(), line.begin(), line.end());
        double arc = 0;
        for (size_t k = first; k < out.size(); ++k) {
            out[k].halfWidth = 0.5 * m.width;
            out[k].reach = out[k].halfWidth + 0.5 * (m.lines - 1) * m.spacing;
            out[k].arcStart = arc;
            out[k].marking = static_cast<uint32_t>(mi);
            out[k].flags = 0;
            arc += 2 * out[k].halfLength;
        }
        for (size_t k = first; k + 1 < out.size(); ++k) setJoinCut(out[k], out[k + 1]);
        if (closed && out.size() > first + 1) setJoinCut(out.back(), out[first]);
        if (!closed && out.size() > first) {
            bool butt = m.cap == Cap::Butt;
            out[first].flags |= butt ? gpu::kSegButtStart : gpu::kSegRoundStart;
            out.back().flags |= butt ? gpu::kSegButtEnd : gpu::kSegRoundEnd;
        }
    }
    return out;
}

double curveOffset(const CurveSegment& s, double x) {
    eval64::TM_Shape sh{s.halfLength, s.c1, s.s1, s.c2, s.s2};
    return eval64::tm_curveAt(sh, x).y;
}

glm::dvec2 curvePoint(const CurveSegment& s, double x) {
    return s.mid + x * s.dir + curveOffset(s, x) * leftNormal(s.dir);
}

glm::dvec2 toChordFrame(const CurveSegment& s, glm::dvec2 world) {
    glm::dvec2 r = world - s.mid;
    return {glm::dot(r, s.dir), glm::dot(r, leftNormal(s.dir))};
}

} // namespace tarmac
