// Filled regions in the marking pass (METHOD.md, "Filled regions"): the covered fraction of
// a footprint slice by each region that reaches it, exact for straight boundaries and for
// curved ones to the curve's deviation from its secant across the footprint. Included by
// markings.frag after its buffers (levels, cellTable, cellLists) and before main; it reads
// fillPieces and fillRegions, declared here.
layout(std430, binding = kBindingFillPieces) readonly buffer FillPieceBlock { FillPiece fillPieces[]; };
layout(std430, binding = kBindingFillRegions) readonly buffer FillRegionBlock { FillRegion fillRegions[]; };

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
        if ((head & kFillHeader) == 0u) continue; // a piece without its header: not believed
        // The winding at p0: the reference point's, plus the chords the path from there
        // crosses, plus p0's place between each piece's chord and its secant across the
        // footprint (the polygon whose area is taken: the curve within the footprint is
        // its secant there, and elsewhere it does not matter).
        int winding = int((head >> kFillWindingShift) & 0xFFu) - int(kFillWindingBias);
        vec2 c = l.origin + (cell + tm_fillPoint((head >> kFillPointShift) & 3u)) * l.cellSize;
        vec2 path = p0 - c;
        float shadow = 0.0; // twice the signed area the crossings add or take
        for (; i < end && (cellLists[i] & kFillHeader) == 0u; ++i) {
            uint id = cellLists[i];
            if (id >= uint(fillPieces.length())) continue;
            FillPiece fp = fillPieces[id];
            vec2 chord = fp.p2 - fp.p1;
            float len = length(chord);
            if (!(len > 0.0)) continue;
            vec2 dir = chord / len, n = vec2(-dir.y, dir.x), mid = 0.5 * (fp.p1 + fp.p2);
            float halfLength = 0.5 * len;
            vec2 rel = p0 - mid;
            float x0 = dot(rel, dir), y0 = dot(rel, n);
            bool left = y0 > 0.0;
            // Both ends' sides of the path's line come from the end points themselves, which
            // the neighbouring piece shares bit for bit: a path through a vertex counts once.
            if (left != (dot(c - mid, n) > 0.0)) {
                bool side1 = path.x * (fp.p1.y - c.y) - path.y * (fp.p1.x - c.x) > 0.0;
                bool side2 = path.x * (fp.p2.y - c.y) - path.y * (fp.p2.x - c.x) > 0.0;
                if (side1 != side2) winding += left ? 1 : -1;
            }
            float bulge = halfLength * max(abs(fp.halfTan1), abs(fp.halfTan2));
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
        uint region = head & kFillRegionMask;
        if (region >= uint(fillRegions.length())) continue;
        FillRegion fr = fillRegions[region];
        bool inside = fr.rule == kFillNonZero ? winding != 0 : (winding & 1) != 0;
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


// The same for a footprint too long for the clearance words (it is their coarse bound that
// fails, not the boundary that is near): the walk of p0's list at the level for `reach`.
bool fillsWholeAtLevel(vec2 p0, float reach, out vec4 colour) {
    colour = vec4(0.0);
    uint total = uint(levels.length());
    uint first = min(frame.firstFillLevel, total);
    uint count = min(frame.fillLevelCount, total - first);
    uint level = 0u;
    while (level + 1u < count && levels[first + level].margin < reach) ++level;
    GridLevel l = levels[first + level];
    if (l.margin < reach) return false;
    vec2 g = (p0 - l.origin) / l.cellSize;
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(l.columns) && g.y < float(l.rows))) return true;
    uvec2 range = cellRangeIn(first + level, p0, frame.longestFillList);
    vec2 cell = floor(g);
    uint end = range.x + range.y;
    for (uint i = range.x; i < end;) {
        uint head = cellLists[i++];
        if ((head & kFillHeader) == 0u) continue;
        int winding = int((head >> kFillWindingShift) & 0xFFu) - int(kFillWindingBias);
        vec2 c = l.origin + (cell + tm_fillPoint((head >> kFillPointShift) & 3u)) * l.cellSize;
        vec2 path = p0 - c;
        for (; i < end && (cellLists[i] & kFillHeader) == 0u; ++i) {
            uint id = cellLists[i];
            if (id >= uint(fillPieces.length())) continue;
            FillPiece fp = fillPieces[id];
            vec2 chord = fp.p2 - fp.p1;
            float len = length(chord);
            if (!(len > 0.0)) continue;
            vec2 dir = chord / len, n = vec2(-dir.y, dir.x), mid = 0.5 * (fp.p1 + fp.p2);
            float halfLength = 0.5 * len;
            vec2 rel = p0 - mid;
            float x0 = dot(rel, dir), y0 = dot(rel, n);
            float bulge = halfLength * max(abs(fp.halfTan1), abs(fp.halfTan2));
            if (abs(x0) <= halfLength + reach && abs(y0) <= bulge + reach) return false;
            bool left = y0 > 0.0;
            if (left != (dot(c - mid, n) > 0.0)) {
                bool side1 = path.x * (fp.p1.y - c.y) - path.y * (fp.p1.x - c.x) > 0.0;
                bool side2 = path.x * (fp.p2.y - c.y) - path.y * (fp.p2.x - c.x) > 0.0;
                if (side1 != side2) winding += left ? 1 : -1;
            }
        }
        uint region = head & kFillRegionMask;
        if (region >= uint(fillRegions.length())) continue;
        FillRegion fr = fillRegions[region];
        if (!(fr.rule == kFillNonZero ? winding != 0 : (winding & 1) != 0)) continue;
        colour = vec4(fr.color.rgb * fr.color.a, fr.color.a) + (1.0 - fr.color.a) * colour;
    }
    return true;
}

// Whether no region's boundary comes within `reach` of p0: then every region is wholly in
// or out of the footprint, and `colour` gets those it lies in, composited (premultiplied).
// The finest level's clearance word says so, and its short list gives the windings.
bool fillsWhole(vec2 p0, float reach, out vec4 colour) {
    colour = vec4(0.0);
    uint total = uint(levels.length());
    uint first = min(frame.firstFillLevel, total);
    if (min(frame.fillLevelCount, total - first) == 0u) return true;
    GridLevel l = levels[first];
    vec2 g = (p0 - l.origin) / l.cellSize;
    float farthest = float(kFillClearanceMax) * kFillClearanceStep;
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(l.columns) && g.y < float(l.rows))) return reach < farthest;
    uvec2 range = cellRangeIn(first, p0, frame.longestFillList);
    if (range.y == 0u) return false;
    uint clearanceWord = cellLists[range.x];
    if ((clearanceWord & (kFillHeader | kFillRegionMask)) != (kFillHeader | kFillClearanceRegion)) return false;
    if (!(reach < float((clearanceWord >> kFillClearanceShift) & kFillClearanceMax) * kFillClearanceStep))
        return fillsWholeAtLevel(p0, reach, colour);
    vec2 cell = floor(g);
    uint end = range.x + range.y;
    for (uint i = range.x + 1u; i < end;) {
        uint head = cellLists[i++];
        if ((head & kFillHeader) == 0u) continue;
        int winding = int((head >> kFillWindingShift) & 0xFFu) - int(kFillWindingBias);
        vec2 c = l.origin + (cell + tm_fillPoint((head >> kFillPointShift) & 3u)) * l.cellSize;
        vec2 path = p0 - c;
        for (; i < end && (cellLists[i] & kFillHeader) == 0u; ++i) {
            uint id = cellLists[i];
            if (id >= uint(fillPieces.length())) continue;
            FillPiece fp = fillPieces[id];
            vec2 chord = fp.p2 - fp.p1;
            vec2 n = vec2(-chord.y, chord.x), mid = 0.5 * (fp.p1 + fp.p2);
            // Every piece is farther than the clearance: only the chords the path crosses.
            bool left = dot(p0 - mid, n) > 0.0;
            if (left != (dot(c - mid, n) > 0.0)) {
                bool side1 = path.x * (fp.p1.y - c.y) - path.y * (fp.p1.x - c.x) > 0.0;
                bool side2 = path.x * (fp.p2.y - c.y) - path.y * (fp.p2.x - c.x) > 0.0;
                if (side1 != side2) winding += left ? 1 : -1;
            }
        }
        uint region = head & kFillRegionMask;
        if (region >= uint(fillRegions.length())) continue;
        FillRegion fr = fillRegions[region];
        if (!(fr.rule == kFillNonZero ? winding != 0 : (winding & 1) != 0)) continue;
        colour = vec4(fr.color.rgb * fr.color.a, fr.color.a) + (1.0 - fr.color.a) * colour;
    }
    return true;
}
