// Filled regions in the marking pass (METHOD.md, "Filled regions"): the covered fraction of
// a footprint slice by each region that reaches it, exact for straight boundaries and for
// curved ones to the curve's deviation from its secant across the footprint. Included by
// markings.frag after its buffers (levels, cellTable, cellLists) and before main; it reads
// fillPieces and fillRegions, declared here.
layout(std430, binding = kBindingFillPieces) readonly buffer FillPieceBlock { FillPiece fillPieces[]; };
layout(std430, binding = kBindingFillRegions) readonly buffer FillRegionBlock { FillRegion fillRegions[]; };

// A piece's chord frame and p0 in it (x along the chord from its midpoint, y along its left
// normal); false for a piece of no length, which the pass skips.
struct TM_PieceFrame {
    vec2 dir, n, mid;
    float halfLength, bulge; // bulge: the larger support arc's sagitta, the curve's reach off the chord
    float x0, y0;
};
bool tm_pieceFrame(FillPiece fp, vec2 p0, out TM_PieceFrame f) {
    vec2 chord = fp.p2 - fp.p1;
    float len = length(chord);
    f.dir = len > 0.0 ? chord / len : vec2(1.0, 0.0);
    f.n = vec2(-f.dir.y, f.dir.x);
    f.mid = 0.5 * (fp.p1 + fp.p2);
    f.halfLength = 0.5 * len;
    f.bulge = f.halfLength * max(abs(fp.halfTan1), abs(fp.halfTan2));
    f.x0 = dot(p0 - f.mid, f.dir);
    f.y0 = dot(p0 - f.mid, f.n);
    return len > 0.0;
}

// The change of winding along the path from c (a cell's reference point) to p0 across one
// piece's chord: p0's side of it is `left` (from the chord frame, as the caller measures
// it); both ends' sides of the path's line come from the end points themselves, which the
// neighbouring piece shares bit for bit, so a path through a vertex counts once.
int tm_chordCrossing(FillPiece fp, vec2 c, vec2 path, vec2 mid, vec2 n, bool left) {
    if (left == (dot(c - mid, n) > 0.0)) return 0;
    bool side1 = path.x * (fp.p1.y - c.y) - path.y * (fp.p1.x - c.x) > 0.0;
    bool side2 = path.x * (fp.p2.y - c.y) - path.y * (fp.p2.x - c.x) > 0.0;
    return side1 == side2 ? 0 : left ? 1 : -1;
}

bool tm_fillInside(uint rule, int winding) { return rule == kFillNonZero ? winding != 0 : (winding & 1) != 0; }

// The cell's reference point that a header names, and the winding the header gives there.
vec2 tm_headerPoint(GridLevel l, vec2 cell, uint head) {
    return l.origin + (cell + tm_fillPoint((head >> kFillPointShift) & 3u)) * l.cellSize;
}
int tm_headerWinding(uint head) { return int((head >> kFillWindingShift) & 0xFFu) - int(kFillWindingBias); }

// Twice the area of the part of the footprint q (relative to its point p0, the origin;
// counter-clockwise) that the path from p0 reaches only across the secant A B: the cone
// from p0 through A and B, beyond their line (m: its unit normal away from p0). With p0 on
// the line the cone is the half-plane beyond it.
float tm_shadowTwice(vec2 q0, vec2 q1, vec2 q2, vec2 q3, vec2 A, vec2 B, vec2 m, float span) {
    float beyond = dot(A, m);
    if (beyond <= 1e-5 * span)
        return tm_quadWithin(q0, q1, q2, q3, -m, -beyond, vec2(0.0), 1.0, vec2(0.0), 1.0, vec2(0.0), 1.0);
    vec2 nA = normalize(vec2(-A.y, A.x)), nB = normalize(vec2(-B.y, B.x));
    if (dot(nA, B) > 0.0) nA = -nA;
    if (dot(nB, A) > 0.0) nB = -nB;
    return tm_quadWithin(q0, q1, q2, q3, nA, 0.0, nB, 0.0, -m, -beyond, vec2(0.0), 1.0);
}

// Every region reaching the footprint, composited in file order under the markings:
// premultiplied linear colour and alpha. `q` is the slice's outline relative to p0.
vec4 fillLayer(vec2 p0, vec2 q[4]) {
    uint total = uint(levels.length());
    uint first = min(frame.firstFillLevel, total);
    uint count = min(frame.fillLevelCount, total - first);
    if (count == 0u) return vec4(0.0);
    // Counter-clockwise, and how far it reaches from p0.
    float twiceArea = 0.0, radius = 0.0;
    for (int k = 0; k < 4; ++k) {
        vec2 a = q[k], b = q[(k + 1) & 3];
        twiceArea += a.x * b.y - a.y * b.x;
        radius = max(radius, length(a));
    }
    if (twiceArea < 0.0) {
        vec2 t = q[1];
        q[1] = q[3];
        q[3] = t;
        twiceArea = -twiceArea;
    }
    if (!(twiceArea > 0.0)) return vec4(0.0);
    // The finest level whose margin holds the whole outline: every piece that meets it is
    // listed in the cell holding p0 (the coarsest lists every piece everywhere).
    uint level = 0u;
    while (level + 1u < count && levels[first + level].margin < radius) ++level;
    GridLevel l = levels[first + level];
    vec2 g = (p0 - l.origin) / l.cellSize;
    // Outside the level's cells lies no region (they cover every piece's box widened).
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(l.columns) && g.y < float(l.rows))) return vec4(0.0);
    uvec2 range = cellRangeIn(first + level, p0, frame.longestFillList);
    vec2 cell = floor(g);
    vec3 color = vec3(0.0);
    float alpha = 0.0;
    uint end = range.x + range.y;
    for (uint i = range.x; i < end;) {
        uint head = cellLists[i++];
        // A piece without its header is not believed; the clearance word (and a region past
        // the buffer) names no region: its pieces, if any, are skipped one by one.
        uint region = head & kFillRegionMask;
        if ((head & kFillHeader) == 0u || region >= uint(fillRegions.length())) continue;
        // The winding at p0: the reference point's, plus the chords the path from there
        // crosses, plus p0's place between each piece's chord and its secant across the
        // footprint (the polygon whose area is taken: the curve within the footprint is
        // its secant there, and elsewhere it does not matter).
        int winding = tm_headerWinding(head);
        vec2 c = tm_headerPoint(l, cell, head);
        vec2 path = p0 - c;
        float shadow = 0.0; // twice the signed area the crossings add or take
        for (; i < end && (cellLists[i] & kFillHeader) == 0u; ++i) {
            uint id = cellLists[i];
            if (id >= uint(fillPieces.length())) continue;
            FillPiece fp = fillPieces[id];
            TM_PieceFrame f;
            if (!tm_pieceFrame(fp, p0, f)) continue;
            vec2 dir = f.dir, n = f.n;
            float halfLength = f.halfLength, bulge = f.bulge, x0 = f.x0, y0 = f.y0;
            bool left = y0 > 0.0;
            winding += tm_chordCrossing(fp, c, path, f.mid, n, left);
            if (abs(x0) > halfLength + radius || abs(y0) > bulge + radius) continue;
            float lo = 1e30, hi = -1e30;
            for (int k = 0; k < 4; ++k) {
                float x = x0 + dot(q[k], dir);
                lo = min(lo, x);
                hi = max(hi, x);
            }
            float xa = max(lo, -halfLength), xb = min(hi, halfLength);
            if (!(xb > xa)) continue;
            TM_Shape sh;
            sh.halfLength = halfLength;
            vec2 circle1 = tm_supportCircle(fp.halfTan1), circle2 = tm_supportCircle(fp.halfTan2);
            sh.c1 = circle1.x;
            sh.s1 = circle1.y;
            sh.c2 = circle2.x;
            sh.s2 = circle2.y;
            float yA = tm_curveAt(sh, xa).y, yB = tm_curveAt(sh, xb).y;
            bool above = y0 > mix(yA, yB, (x0 - xa) / (xb - xa));
            if (abs(x0) < halfLength) winding += int(above) - int(left);
            vec2 A = dir * (xa - x0) + n * (yA - y0), B = dir * (xb - x0) + n * (yB - y0);
            vec2 u = B - A;
            float ul = length(u);
            if (!(ul > 1e-7 * radius)) continue;
            u /= ul;
            // Crossing the secant from p0's side: out of the region from its left, where a
            // ring's inside lies, into it from its right.
            vec2 away = above ? vec2(u.y, -u.x) : vec2(-u.y, u.x);
            float twice = tm_shadowTwice(q[0], q[1], q[2], q[3], A, B, away, ul);
            shadow += above ? -twice : twice;
        }
        FillRegion fr = fillRegions[region];
        bool inside = tm_fillInside(fr.rule, winding);
        float coverage = clamp((inside ? 1.0 : 0.0) + shadow / twiceArea, 0.0, 1.0);
        // In file order, each over the ones before, assuming they overlap as little as
        // their coverages allow: two regions sharing an edge sum to 1 along it (no seam),
        // and one that covers the footprint hides what is under it.
        float a = fr.color.a * coverage;
        float overlap = max(alpha + coverage - 1.0, 0.0);
        float kept = alpha > 0.0 ? 1.0 - fr.color.a * overlap / alpha : 1.0;
        color = fr.color.rgb * a + color * kept;
        alpha = a + alpha * kept;
    }
    return vec4(color, min(alpha, 1.0));
}


// Every region wholly in or out of the footprint of reach `reach` around p0, from the list
// of the level's cell holding p0, its words from `from` on: `colour` gets those it lies in,
// composited (premultiplied). With `test`, a piece near enough to meet the footprint or to
// hold p0 in its lens makes it false (the slices must take it); without, the caller knows
// every piece is farther.
bool tm_wholeFromList(uint level, vec2 p0, float reach, uint from, uint end, bool test, out vec4 colour) {
    colour = vec4(0.0);
    GridLevel l = levels[level];
    vec2 cell = floor((p0 - l.origin) / l.cellSize);
    for (uint i = from; i < end;) {
        uint head = cellLists[i++];
        uint region = head & kFillRegionMask;
        if ((head & kFillHeader) == 0u || region >= uint(fillRegions.length())) continue;
        int winding = tm_headerWinding(head);
        vec2 c = tm_headerPoint(l, cell, head);
        vec2 path = p0 - c;
        for (; i < end && (cellLists[i] & kFillHeader) == 0u; ++i) {
            uint id = cellLists[i];
            if (id >= uint(fillPieces.length())) continue;
            FillPiece fp = fillPieces[id];
            TM_PieceFrame f;
            if (!tm_pieceFrame(fp, p0, f)) continue;
            if (test && abs(f.x0) <= f.halfLength + reach && abs(f.y0) <= f.bulge + reach) return false;
            winding += tm_chordCrossing(fp, c, path, f.mid, f.n, f.y0 > 0.0);
        }
        FillRegion fr = fillRegions[region];
        if (tm_fillInside(fr.rule, winding)) colour = vec4(fr.color.rgb * fr.color.a, fr.color.a) + (1.0 - fr.color.a) * colour;
    }
    return true;
}

// Whether no region's boundary comes within `reach` of p0: then every region is wholly in
// or out of the footprint, and `colour` gets those it lies in (premultiplied). The finest
// level's clearance word says so at once, and its short list gives the windings; where
// its bound is too coarse, the list of the level for `reach` is walked.
bool fillsWhole(vec2 p0, float reach, out vec4 colour) {
    colour = vec4(0.0);
    uint total = uint(levels.length());
    uint first = min(frame.firstFillLevel, total);
    uint count = min(frame.fillLevelCount, total - first);
    if (count == 0u) return true;
    GridLevel l = levels[first];
    vec2 g = (p0 - l.origin) / l.cellSize;
    float farthest = float(kFillClearanceMax) * kFillClearanceStep;
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(l.columns) && g.y < float(l.rows))) return reach < farthest;
    uvec2 range = cellRangeIn(first, p0, frame.longestFillList);
    uint word = range.y > 0u ? cellLists[range.x] : 0u;
    bool clear = (word & (kFillHeader | kFillRegionMask)) == (kFillHeader | kFillClearanceRegion) &&
                 reach < float((word >> kFillClearanceShift) & kFillClearanceMax) * kFillClearanceStep;
    if (clear) return tm_wholeFromList(first, p0, reach, range.x + 1u, range.x + range.y, false, colour);
    uint level = 0u;
    while (level + 1u < count && levels[first + level].margin < reach) ++level;
    l = levels[first + level];
    if (l.margin < reach) return false;
    g = (p0 - l.origin) / l.cellSize;
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(l.columns) && g.y < float(l.rows))) return true;
    range = cellRangeIn(first + level, p0, frame.longestFillList);
    return tm_wholeFromList(first + level, p0, reach, range.x, range.x + range.y, true, colour);
}
