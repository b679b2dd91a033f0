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

// The part [t.x, t.y] of the line a + t d's parameter interval t where dot(x, n) <= o.
TM_FN tm_real2 tm_clipInterval(tm_real2 t, tm_real2 a, tm_real2 d, tm_real2 n, tm_real o) {
    tm_real den = dot(d, n), num = o - dot(a, n);
    tm_real r = num / (den != tm_real(0) ? den : tm_real(1));
    if (den > tm_real(0)) t.y = min(t.y, r);
    else if (den < tm_real(0)) t.x = max(t.x, r);
    else if (num < tm_real(0)) t = tm_real2(1, 0); // parallel, wholly outside
    return t;
}

// Whether the edge from v along e lies on the line dot(x, n) = o (n unit), within
// rounding: what treating it so leaves out or keeps twice is a sliver 1e-5 of its size.
TM_FN bool tm_edgeOnLine(tm_real2 v, tm_real2 e, tm_real2 n, tm_real o) {
    tm_real extent = abs(e.x) + abs(e.y); // norms without square roots: this runs often
    return abs(dot(e, n)) <= tm_real(1e-5) * extent &&
           abs(dot(v, n) - o) <= tm_real(1e-5) * (abs(v.x) + abs(v.y) + extent + abs(o));
}

// Twice the area of the convex quad q0..q3 (counter-clockwise) within the four
// half-planes dot(x, n_k) <= o_k (n_k unit, or 0 with o_k > 0 for none), by Green's
// theorem over the boundary of the intersection: the quad's edges where they lie within
// the half-planes, and the half-planes' lines where they lie within the quad and the other
// three. Each piece of a line a + t d adds cross(a, d) times its length in t. A line along
// one of the quad's edges is that edge, counted once, when the quad lies on its inner
// side (and cancels it when the quad lies outside). No arrays and no data-dependent
// loops, so lavapipe keeps it in registers.
TM_FN tm_real tm_quadWithin(tm_real2 q0, tm_real2 q1, tm_real2 q2, tm_real2 q3, tm_real2 n0, tm_real o0,
                            tm_real2 n1, tm_real o1, tm_real2 n2, tm_real o2, tm_real2 n3, tm_real o3) {
    tm_real twice = tm_real(0);
    for (int i = 0; i < 4; ++i) {
        tm_real2 a = i == 0 ? q0 : i == 1 ? q1 : i == 2 ? q2 : q3;
        tm_real2 d = (i == 0 ? q1 : i == 1 ? q2 : i == 2 ? q3 : q0) - a;
        tm_real2 t = tm_real2(0, 1);
        for (int k = 0; k < 4; ++k) {
            tm_real2 n = k == 0 ? n0 : k == 1 ? n1 : k == 2 ? n2 : n3;
            tm_real o = k == 0 ? o0 : k == 1 ? o1 : k == 2 ? o2 : o3;
            if (!tm_edgeOnLine(a, d, n, o)) t = tm_clipInterval(t, a, d, n, o);
        }
        twice += (a.x * d.y - a.y * d.x) * max(t.y - t.x, tm_real(0));
    }
    for (int k = 0; k < 4; ++k) {
        tm_real2 n = k == 0 ? n0 : k == 1 ? n1 : k == 2 ? n2 : n3;
        tm_real o = k == 0 ? o0 : k == 1 ? o1 : k == 2 ? o2 : o3;
        tm_real2 a = o * n, d = tm_real2(-n.y, n.x); // the interior on the left
        tm_real2 t = tm_real2(-1e30, 1e30);
        for (int i = 0; i < 4; ++i) {
            tm_real2 v = i == 0 ? q0 : i == 1 ? q1 : i == 2 ? q2 : q3;
            tm_real2 e = (i == 0 ? q1 : i == 1 ? q2 : i == 2 ? q3 : q0) - v;
            tm_real2 outward = tm_real2(e.y, -e.x);
            if (!tm_edgeOnLine(v, e, n, o)) t = tm_clipInterval(t, a, d, outward, dot(v, outward));
            else if (dot(n, outward) > tm_real(0)) t = tm_real2(1, 0);
        }
        for (int m = 0; m < 4; ++m)
            if (m != k)
                t = tm_clipInterval(t, a, d, m == 0 ? n0 : m == 1 ? n1 : m == 2 ? n2 : n3,
                                    m == 0 ? o0 : m == 1 ? o1 : m == 2 ? o2 : o3);
        twice += (a.x * d.y - a.y * d.x) * max(t.y - t.x, tm_real(0));
    }
    return twice;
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

// Whether the window [s - r, s + r] of arc positions, widened by `margin`, lies inside one
// gap between dashes and inside the segment's own arc positions [arcStart, arcEnd]: there
// tm_dashCoverage is exactly 0 (no dash reaches the window, and the pattern's ends, which
// lie beyond it, add nothing), whatever the segment's ends are. The marking pass's
// pre-test skips such a segment where its arc position is exact (a straight one).
TM_FN bool tm_inDashGap(tm_real s, tm_real r, tm_real on, tm_real off, tm_real arcStart, tm_real arcEnd,
                        tm_real margin) {
    tm_real period = on + off;
    tm_real from = s - r - margin, to = s + r + margin;
    if (!(on > tm_real(0)) || !(off > tm_real(0)) || from < arcStart || to > arcEnd) return false;
    tm_real phase = from - floor(from / period) * period;
    return phase >= on && phase + (to - from) <= period;
}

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
//
// q0..q3 are the footprint's own outline (its corners in order, relative to p): the pixel's
// square projected on the ground, which neighbouring footprints share edges with. The
// parallelogram is its first-order model; where the covered part is cut out exactly
// (below) the outline is used, so that footprints tile the ground and a feature on the
// seam between two of them is counted once, not by both parallelograms' overlap.
TM_FN tm_real tm_segmentCoverageIn(TM_Shape sh, TM_Style st, uint flags, tm_real2 p, tm_real2 jx, tm_real2 jy,
                                   tm_real2 q0, tm_real2 q1, tm_real2 q2, tm_real2 q3) {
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
    // The cuts as half-planes of the footprint, centred on p: dot(X, normal) <= offset
    // (a zero normal for none).
    tm_real2 cutNormal0 = tm_real2(0), cutNormal1 = tm_real2(0);
    tm_real cutOffset0 = tm_real(1), cutOffset1 = tm_real(1);
    tm_real area = abs(jx.x * jy.y - jx.y * jy.x);
    tm_real reach = tm_real(0.5) * (length(jx) + length(jy));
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
        if (dot(rel, outward) > tm_real(0) && n.x == xe) {
            // Past the cut the width is measured from the end tangent line, not from the
            // end point: the stroke's edges run on straight to the cut (and, at a join,
            // into the neighbour, whose edges continue them). At a corner the end point's
            // disc makes the round join close up; but a footprint much wider than the
            // stroke would see that disc's edge as a straight band across its whole
            // width, along the cut (smooth lines at 1 km: 1.07 times their ink, against
            // 1.03 with the line), so there the edges run on straight to the cut too, a
            // mitre that differs from the round join by hw^2 (tan t - t) per corner.
            tm_real line = corner ? smoothstep(st.halfWidth, tm_real(4) * st.halfWidth, reach) : tm_real(1);
            sd = mix(sd, dot(rel, edgeNormal), line);
            g = normalize(mix(g, edgeNormal, line));
        }
        tm_real2 cutNormal = corner ? cos(turn) * outward + sin(turn) * tm_real2(-outward.y, outward.x) : outward;
        tm_real ao = abs(dot(jx, cutNormal)), bo = abs(dot(jy, cutNormal));
        tm_real cut = tm_footprintCdf(-dot(rel, cutNormal), ao, bo);
        inside += cut - tm_real(1);
        if (end == 0) {
            cutNormal0 = cutNormal;
            cutOffset0 = -dot(rel, cutNormal);
        } else {
            cutNormal1 = cutNormal;
            cutOffset1 = -dot(rel, cutNormal);
        }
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
    band = clamp(band, tm_real(0), tm_real(1));
    inside = max(inside, tm_real(0));
    // Where the footprint straddles both a cut and an edge, its parts along and across the
    // stroke are not independent: the product of the two fractions is exact only for a
    // footprint square to the stroke, and an oblique one far away saw a bar's corners
    // counted up to 1.4 times (a threshold stripe 30 degrees from the view, lattice-summed).
    // There the covered part is the footprint cut by both edges and both cuts, exactly.
    tm_real body = band * inside;
    bool degenerate = area <= tm_real(1e-3) * length(jx) * length(jy); // a degenerate footprint: the product's limit
    bool straddles = band > tm_real(0) && band < tm_real(1) && inside > tm_real(0) && inside < tm_real(1) && !degenerate;
    // (On lavapipe this costs every evaluation, taken or not: it runs every instruction
    // for its group of pixels under a mask; a loop that no pixel entered cost the same.
    // The bench's views took 0-23% longer, against the bitmap's time in the same run.)
    if (straddles) {
        tm_real2 d0 = q2 - q0, d1 = q3 - q1;
        tm_real twiceOutline = d0.x * d1.y - d0.y * d1.x;
        if (twiceOutline < tm_real(0)) { // clockwise on the ground: reversed
            tm_real2 swap = q1;
            q1 = q3;
            q3 = swap;
        }
        tm_real covered = tm_real(0);
        for (uint k = 0u; k < st.lines; ++k) {
            tm_real d = sd - (firstOffset + tm_real(k) * st.spacing);
            covered += tm_quadWithin(q0, q1, q2, q3, cutNormal0, cutOffset0, cutNormal1, cutOffset1, g, st.halfWidth - d,
                                     -g, st.halfWidth + d);
        }
        body = clamp(covered / max(abs(twiceOutline), tm_real(1e-30)), tm_real(0), tm_real(1));
    }
    tm_real cover = body + caps;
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

// The same with the footprint's outline the parallelogram itself.
TM_FN tm_real tm_segmentCoverage(TM_Shape sh, TM_Style st, uint flags, tm_real2 p, tm_real2 jx, tm_real2 jy) {
    return tm_segmentCoverageIn(sh, st, flags, p, jx, jy, tm_real(-0.5) * (jx + jy), tm_real(0.5) * (jx - jy),
                                tm_real(0.5) * (jx + jy), tm_real(0.5) * (jy - jx));
}
