// Per-segment evaluation: curve offset, Euclidean distance and analytic coverage of one
// marking segment under a pixel footprint. Written in the common subset of GLSL and
// C++/GLM so the fragment shader and the CPU unit tests run the same code: C++ includes
// it inside a namespace that defines tm_real / tm_real2 (float and double variants);
// GLSL defines them as macros before including it. No include guard on purpose.
//
// Frame: the segment's chord frame, origin at the chord midpoint, x along the chord,
// y along its left normal; the curve is y(x) for x in [-halfLength, halfLength].

#ifndef TM_FN
#define TM_FN
#endif

struct TM_Shape {
    tm_real halfLength;
    tm_real c1;
    tm_real s1;
    tm_real c2;
    tm_real s2;
};

struct TM_CurveSample {
    tm_real y;  // offset of the curve from the chord
    tm_real dy; // dy/dx
};

struct TM_Nearest {
    tm_real signedDistance; // > 0 on the left of the curve
    tm_real2 gradient;      // unit direction in which the distance grows fastest
    tm_real x;              // chord-frame parameter of the nearest curve point found
    tm_real slope;          // the curve's dy/dx there
};

// METHOD.md's stable closed form: the blend of the two support circles' minor arcs. The
// arc offset -(L/2) q s / (c + sqrt(c^2 + q s^2)) is exactly 0 for a straight segment and
// has no centre at infinity; its slope simplifies to s u / sqrt(c^2 + q s^2).
TM_FN TM_CurveSample tm_curveAt(TM_Shape sh, tm_real x) {
    tm_real u = clamp(x / sh.halfLength, tm_real(-1), tm_real(1));
    tm_real q = max((tm_real(1) - u) * (tm_real(1) + u), tm_real(0));
    tm_real d1 = sqrt(sh.c1 * sh.c1 + q * sh.s1 * sh.s1);
    tm_real d2 = sqrt(sh.c2 * sh.c2 + q * sh.s2 * sh.s2);
    tm_real y1 = -sh.halfLength * q * sh.s1 / max(sh.c1 + d1, tm_real(1e-30));
    tm_real y2 = -sh.halfLength * q * sh.s2 / max(sh.c2 + d2, tm_real(1e-30));
    tm_real slope1 = sh.s1 * u / max(d1, tm_real(1e-30));
    tm_real slope2 = sh.s2 * u / max(d2, tm_real(1e-30));
    tm_real t = (u + tm_real(1)) * tm_real(0.5);
    TM_CurveSample r;
    r.y = (tm_real(1) - t) * y1 + t * y2;
    r.dy = (y2 - y1) / (tm_real(2) * sh.halfLength) + (tm_real(1) - t) * slope1 + t * slope2;
    return r;
}

// Nearest curve point by Gauss-Newton from the clamped chord projection: each step moves
// to the foot of p on the current tangent. Inside the slab the first step is the
// first-order distance |y0 - y(x)| / sqrt(1 + y'^2); the second makes it second order.
// Clamping the parameter to the segment gives the end discs (round joins and caps).
TM_FN TM_Nearest tm_nearest(TM_Shape sh, tm_real2 p) {
    tm_real x = clamp(p.x, -sh.halfLength, sh.halfLength);
    TM_CurveSample c = tm_curveAt(sh, x);
    for (int i = 0; i < 2; ++i) {
        tm_real step = ((p.x - x) + (p.y - c.y) * c.dy) / (tm_real(1) + c.dy * c.dy);
        x = clamp(x + step, -sh.halfLength, sh.halfLength);
        c = tm_curveAt(sh, x);
    }
    tm_real2 delta = p - tm_real2(x, c.y);
    tm_real2 normal = normalize(tm_real2(-c.dy, tm_real(1)));
    tm_real dist = length(delta);
    tm_real side = dot(delta, normal) >= tm_real(0) ? tm_real(1) : tm_real(-1);
    TM_Nearest r;
    r.signedDistance = side * dist;
    r.gradient = dist > tm_real(1e-6) * sh.halfLength ? side * delta / dist : normal;
    r.x = x;
    r.slope = c.dy;
    return r;
}

// CDF at s of the footprint's extent along a direction: the sum of two uniform variables
// of widths a and b (the pixel square's edges projected on that direction), a trapezoid.
// Piecewise, so float keeps its absolute error near epsilon for any lo / hi: the single
// expression (r1^2 - r2^2 - r3^2) / (2 hi lo) cancels hi^2-sized squares and loses
// epsilon * hi / lo (54% of a thin line's band at lo / hi = 1e-3).
TM_FN tm_real tm_footprintCdf(tm_real s, tm_real a, tm_real b) {
    tm_real hi = max(a, b);
    tm_real lo = min(a, b);
    tm_real reach = tm_real(0.5) * (hi + lo);
    if (s >= reach) return tm_real(1);
    if (s <= -reach) return tm_real(0);
    if (lo <= tm_real(1e-4) * hi) return clamp(s / hi + tm_real(0.5), tm_real(0), tm_real(1));
    tm_real inner = tm_real(0.5) * (hi - lo);
    if (s <= -inner) {
        tm_real r = s + reach; // in [0, lo]: the rising ramp
        return r * r / (tm_real(2) * hi * lo);
    }
    if (s >= inner) {
        tm_real r = reach - s; // the falling ramp, mirrored
        return tm_real(1) - r * r / (tm_real(2) * hi * lo);
    }
    return s / hi + tm_real(0.5);
}

// A marking's style as the coverage needs it.
struct TM_Style {
    tm_real halfWidth;
    uint lines;       // parallel copies, offset (k - (lines - 1) / 2) * spacing along the normal
    tm_real spacing;
    tm_real dashOn;   // 0: solid
    tm_real dashOff;
    tm_real arcStart; // running chord length at the segment's start
    tm_real joinTurn1; // at a join: angle from the outward tangent to the shared cut
    tm_real joinTurn2;
};

// A join whose cut turns less than this from the end's normal is smooth (C1).
#define TM_SMOOTH_JOIN tm_real(1e-4)
// Beyond kSharpHalfTurn (layout.h) a join is not cut: a bisector that far from the normal
// would run along the strokes instead of across.
#define TM_SHARP_HALF_TURN tm_real(kSharpHalfTurn)

// Coverage by a round cap's half disc (radius r, centre at -rel from p) of the part of the
// footprint beyond the cut. The disc's edge is curved on the scale of the footprint, so
// the straight-edge model runs on the four half-size quarters of the pixel square (a 2x2
// midpoint rule); where the footprint dwarfs the disc, its area bounds what it can cover.
TM_FN tm_real tm_halfDiscCoverage(tm_real2 rel, tm_real2 outward, tm_real cut, tm_real r, tm_real2 jx,
                                  tm_real2 jy, tm_real area) {
    tm_real sum = tm_real(0);
    tm_real2 hx = tm_real(0.5) * jx, hy = tm_real(0.5) * jy;
    for (int q = 0; q < 4; ++q) {
        tm_real2 c = rel + (q % 2 == 0 ? tm_real(-0.5) : tm_real(0.5)) * hx + (q < 2 ? tm_real(-0.5) : tm_real(0.5)) * hy;
        tm_real dist = length(c);
        tm_real2 radial = dist > tm_real(1e-6) * r ? c / dist : outward;
        tm_real a = abs(dot(hx, radial)), b = abs(dot(hy, radial));
        sum += tm_footprintCdf(r - dist, a, b) - tm_footprintCdf(-r - dist, a, b);
    }
    tm_real halfDiscShare = tm_real(1.5707963) * r * r / max(area, tm_real(1e-30));
    return min(tm_real(0.25) * sum * (tm_real(1) - cut), halfDiscShare);
}

// Whether arc position s is on a dash.
TM_FN bool tm_onDash(tm_real s, tm_real on, tm_real period) { return s - floor(s / period) * period < on; }

// Fraction of the footprint along the curve that falls on dashes: the periodic on/off
// pattern integrated against the footprint's extent (widths a, b) around arc position s.
// The pattern lives on [lo, hi], the polyline's open ends (or far away past joins);
// beyond them it keeps its value at the end, so the end's own cut alone shapes the end.
// A footprint spanning many periods sees the pattern's mean.
TM_FN tm_real tm_dashCoverage(tm_real s, tm_real on, tm_real off, tm_real a, tm_real b, tm_real lo, tm_real hi) {
    tm_real period = on + off;
    tm_real reach = tm_real(0.5) * (a + b);
    if (reach > tm_real(4) * period) return on / period;
    tm_real sum = tm_onDash(lo, on, period) ? tm_footprintCdf(lo - s, a, b) : tm_real(0);
    if (tm_onDash(hi, on, period)) sum += tm_real(1) - tm_footprintCdf(hi - s, a, b);
    tm_real first = floor((max(s - reach, lo)) / period);
    for (int j = 0; j < 10; ++j) {
        tm_real start = (first + tm_real(j)) * period;
        if (start > min(s + reach, hi)) break;
        tm_real from = max(start, lo), to = min(start + on, hi);
        if (to > from) sum += tm_footprintCdf(to - s, a, b) - tm_footprintCdf(from - s, a, b);
    }
    return clamp(sum, tm_real(0), tm_real(1));
}

// Fraction of the footprint (parallelogram with edges jx, jy around p, in the chord frame)
// covered by this segment's strokes, treating each edge as straight across the footprint.
// An open end is a flush cut perpendicular to the curve's end tangent, plus for a round
// cap the half disc beyond it. A join is a cut too, along the bisector of the two
// tangents, so the segments of one marking partition its stroke and their coverages
// add: at a smooth join the stroke runs on straight to the cut, at a corner the clamped
// distance's disc gives the round join, halved by the cut. Parallel copies share the
// nearest point (offset curves share normals) and do not overlap.
TM_FN tm_real tm_segmentCoverage(TM_Shape sh, TM_Style st, uint flags, tm_real2 p, tm_real2 jx, tm_real2 jy) {
    TM_Nearest n = tm_nearest(sh, p);
    tm_real sd = n.signedDistance;
    tm_real2 g = n.gradient;
    // Fraction of the footprint on the stroke's side of both cuts: the two fractions added,
    // less 1. Facing cuts cover the whole plane between them, so this is exact for a
    // straight segment's parallel cuts; their product (the cuts as independent) counted
    // a segment shorter than the footprint as a quarter of it at least, whatever its
    // length (threshold stripes far away: 1.31 times their ink at 8 km).
    tm_real inside = tm_real(1);
    tm_real caps = tm_real(0);   // coverage by the half discs of round caps
    tm_real area = abs(jx.x * jy.y - jx.y * jy.x);
    tm_real firstOffset = -tm_real(0.5) * tm_real(st.lines - 1u) * st.spacing;
    for (int end = 0; end < 2; ++end) {
        uint butt = end == 0 ? kSegButtStart : kSegButtEnd;
        uint round = end == 0 ? kSegRoundStart : kSegRoundEnd;
        bool join = (flags & (butt | round)) == 0u;
        tm_real turn = join ? (end == 0 ? st.joinTurn1 : st.joinTurn2) : tm_real(0);
        if (abs(turn) > TM_SHARP_HALF_TURN) continue;
        bool corner = abs(turn) > TM_SMOOTH_JOIN;
        tm_real xe = end == 0 ? -sh.halfLength : sh.halfLength;
        TM_CurveSample ce = tm_curveAt(sh, xe);
        tm_real2 outward = normalize(tm_real2(tm_real(1), ce.dy)) * (end == 0 ? tm_real(-1) : tm_real(1));
        tm_real2 edgeNormal = tm_real2(-outward.y, outward.x) * (end == 0 ? tm_real(-1) : tm_real(1));
        tm_real2 rel = p - tm_real2(xe, ce.y);
        if (!corner && dot(rel, outward) > tm_real(0) && n.x == xe) {
            // Past the cut the width is measured from the end tangent line, not from the
            // end point: the stroke's edges run on straight to the cut (and, at a join,
            // into the neighbour, whose edges continue them).
            sd = dot(rel, edgeNormal);
            g = edgeNormal;
        }
        tm_real2 cutNormal = corner ? cos(turn) * outward + sin(turn) * tm_real2(-outward.y, outward.x) : outward;
        tm_real ao = abs(dot(jx, cutNormal)), bo = abs(dot(jy, cutNormal));
        tm_real cut = tm_footprintCdf(-dot(rel, cutNormal), ao, bo);
        inside += cut - tm_real(1);
        if ((flags & round) != 0u)
            for (uint k = 0u; k < st.lines; ++k) {
                tm_real offset = firstOffset + tm_real(k) * st.spacing;
                caps += tm_halfDiscCoverage(rel - offset * edgeNormal, outward, cut, st.halfWidth, jx, jy, area);
            }
    }
    tm_real a = abs(dot(jx, g));
    tm_real b = abs(dot(jy, g));
    tm_real band = tm_real(0);
    for (uint k = 0u; k < st.lines; ++k) {
        tm_real d = sd - (firstOffset + tm_real(k) * st.spacing);
        band += tm_footprintCdf(st.halfWidth - d, a, b) - tm_footprintCdf(-st.halfWidth - d, a, b);
    }
    tm_real cover = clamp(band, tm_real(0), tm_real(1)) * max(inside, tm_real(0)) + caps;
    if (st.dashOn > tm_real(0)) {
        tm_real2 tangent = normalize(tm_real2(tm_real(1), n.slope));
        tm_real s = st.arcStart + n.x + sh.halfLength;
        bool openStart = (flags & (kSegButtStart | kSegRoundStart)) != 0u;
        bool openEnd = (flags & (kSegButtEnd | kSegRoundEnd)) != 0u;
        tm_real lo = openStart ? st.arcStart : tm_real(-1e30);
        tm_real hi = openEnd ? st.arcStart + tm_real(2) * sh.halfLength : tm_real(1e30);
        cover *= tm_dashCoverage(s, st.dashOn, st.dashOff, abs(dot(jx, tangent)), abs(dot(jy, tangent)), lo, hi);
    }
    return clamp(cover, tm_real(0), tm_real(1));
}
