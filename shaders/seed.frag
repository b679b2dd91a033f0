#version 460
// The seed: the published method as written (METHOD.md, "The original pipeline"), kept
// as the benchmark's baseline, defects included. One ray through the pixel centre, the
// cell holding its ground hit (level 0 of a chord-only grid, marking/seed_grid.h), and
// for each listed segment the paper's binary predicates: the slab between the chord's end
// perpendiculars (sign test), end discs, the two support circles' short arcs blended
// linearly along the chord, and the offset measured along the perpendicular to the chord
// (not the true distance: strokes thin out on curves). Inside is coverage 1, else 0: no
// anti-aliasing. Do not fix these here; tarmac's pass (markings.frag) is the fixed one.
//
// Not in the paper, added so that its images are comparable with the others': the
// marking's style as binary tests. Dashes by chord arc length from Segment.arcStart,
// parallel copies offset along the chord's perpendicular (discs along the end normal),
// and butt ends (kSegButt*) have no disc, cut flush by the slab. Marking colours are
// composited in file order by opacity, as markings.frag does.
//
// Guards, and only these (each would otherwise be a division by zero or a NaN):
// - s_k == 0 exactly (a straight end): circle k's centre is at infinity (h c/s, h/|s|
//   divide by zero), so its offset is taken as 0, the chord.
// - R^2 - x^2 < 0 under the square root (rounding at the slab's ends, where |x| = h and R
//   may be h): clamped to 0.
// Nearly straight ends (tiny s_k != 0) are NOT guarded: R and the centre are huge and the
// offset is their difference in float, the cancellation METHOD.md describes, so such
// segments come out wrong or vanish. Where |s_k| is so small that R^2 overflows, the
// difference is inf - inf = NaN; every inside test with it compares false, so the pixel
// reads "outside" and no NaN reaches the output.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "ray.h"

layout(std140, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };
layout(std430, binding = kBindingSegments) readonly buffer SegmentBlock { Segment segments[]; };
layout(std430, binding = kBindingMarkings) readonly buffer MarkingBlock { Marking markings[]; };
layout(std430, binding = kBindingCellTable) readonly buffer CellTableBlock { uvec2 cellTable[]; };
layout(std430, binding = kBindingCellLists) readonly buffer CellListBlock { uint cellLists[]; };
layout(std430, binding = kBindingLevels) readonly buffer LevelBlock { GridLevel levels[]; };
layout(std430, binding = kBindingStats) buffer StatsBlock { PassStats stats; };

layout(location = 0) out vec4 outColor;

// The list of the level's cell holding p0: (first id's offset, count), or an empty one
// (the same lookup as markings.frag's).
uvec2 cellRange(uint level, vec2 p0) {
    GridLevel l = levels[level];
    vec2 g = (p0 - l.origin) / l.cellSize;
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(l.columns) && g.y < float(l.rows))) return uvec2(0u);
    uint key = tm_cellKey(uint(g.x), uint(g.y));
    uint slot = tm_cellHash(key) & l.hashMask;
    // Offsets and counts from the buffers are bounded by them (markings.frag's reasons).
    uint slots = uint(cellTable.length()), words = uint(cellLists.length());
    if (l.tableOffset >= slots || l.hashMask >= slots - l.tableOffset) return uvec2(0u);
    for (uint probe = 0u; probe <= min(l.maxProbe, l.hashMask); ++probe) {
        uvec2 e = cellTable[l.tableOffset + slot];
        if (e.x == key) return e.y < words ? uvec2(e.y + 1u, min(min(cellLists[e.y], words - e.y - 1u), frame.longestCellList)) : uvec2(0u);
        if (e.x == kEmptyCellKey) break;
        slot = (slot + 1u) & l.hashMask;
    }
    return uvec2(0u);
}

// Circle k's short arc at chord position x, from the chord, as the paper computes it:
// centre (0, h c / s) on the perpendicular bisector (where the end's normal line meets
// it), radius h / |s|, and the root of the circle nearer the chord.
float arcOffset(float h, float c, float s, float x) {
    if (s == 0.0) return 0.0; // guard: the centre is at infinity
    float yc = h * c / s;
    float r = h / abs(s);
    return yc - sign(s) * sqrt(max(r * r - x * x, 0.0)); // guard: negative from rounding
}

bool onDash(float s, float on, float period) { return s - floor(s / period) * period < on; }

// Whether the ground point p is inside segment s's stroke (any of its parallel copies).
bool insideSegment(Segment s, Marking m, vec2 p) {
    float h = s.halfLength;
    vec2 n = vec2(-s.dir.y, s.dir.x);
    vec2 p1 = s.mid - s.dir * h, p2 = s.mid + s.dir * h;
    // Chord frame: x along the chord from its midpoint, y along its left normal.
    float x = dot(p - s.mid, s.dir), y = dot(p - s.mid, n);
    // The slab: the point's signs on the two end perpendiculars equal the midpoint's.
    bool slab = sign(dot(p - p1, s.dir)) == sign(dot(s.mid - p1, s.dir)) &&
                sign(dot(p - p2, s.dir)) == sign(dot(s.mid - p2, s.dir));
    vec2 circle1 = tm_supportCircle(s.halfTan1), circle2 = tm_supportCircle(s.halfTan2);
    float c1 = circle1.x, s1 = circle1.y, c2 = circle2.x, s2 = circle2.y;
    float yCurve = 0.0;
    if (slab) {
        float t = (x / h + 1.0) * 0.5;
        yCurve = (1.0 - t) * arcOffset(h, c1, s1, x) + t * arcOffset(h, c2, s2, x);
    }
    // End normals of the curve (left of the tangents (c1, -s1) and (c2, s2)), for copies'
    // discs.
    vec2 n1 = s1 * s.dir + c1 * n, n2 = -s2 * s.dir + c2 * n;
    bool disc1 = (s.flags & kSegButtStart) == 0u, disc2 = (s.flags & kSegButtEnd) == 0u;
    float first = -0.5 * float(m.lines - 1u) * m.spacing;
    bool inside = false;
    for (uint k = 0u; k < min(m.lines, kMaxLinesPerMarking); ++k) {
        float o = first + float(k) * m.spacing;
        if (slab && abs(y - yCurve - o) < s.halfWidth) inside = true;
        if (disc1 && length(p - (p1 + o * n1)) < s.halfWidth) inside = true;
        if (disc2 && length(p - (p2 + o * n2)) < s.halfWidth) inside = true;
    }
    if (inside && m.dashOn > 0.0) inside = onDash(s.arcStart + clamp(x, -h, h) + h, m.dashOn, m.dashOn + m.dashOff);
    return inside;
}

void main() {
    GroundHit h = groundHit(frame, gl_FragCoord.xy);
    if (!h.hit) {
        if (frame.paintSky == 0u) discard;
        gl_FragDepth = frame.depthFar;
        outColor = skyOutput(frame);
        return;
    }
    gl_FragDepth = groundDepth(frame, h); // the host's nearer geometry hides the markings
    vec3 color = vec3(0.0); // premultiplied, markings in file order
    float alpha = 0.0, coverage = 0.0;
    uint evaluated = 0u;
    bool looked = true;
    if (looked) {
        uvec2 range = cellRange(0u, h.p0);
        uint current = kEmptyCellKey;
        bool covered = false;
        // Ids ascend within a cell, so each marking's segments are consecutive; one
        // marking covers the point if any of its segments does.
        for (uint j = 0u; j <= range.y; ++j) {
            Segment s;
            if (j < range.y) {
                uint id = cellLists[range.x + j];
                if (id >= uint(segments.length())) continue;
                s = segments[id];
                if (s.marking >= uint(markings.length())) continue;
            }
            if (j == range.y || s.marking != current) {
                if (covered) {
                    float a = markings[current].color.a;
                    color = markings[current].color.rgb * a + color * (1.0 - a);
                    alpha = 1.0 - (1.0 - alpha) * (1.0 - a);
                    coverage = 1.0;
                }
                if (j == range.y) break;
                current = s.marking;
                covered = false;
            }
            // Every listed segment is evaluated, as the paper does (no early out once
            // covered), so the figure is the list's length.
            ++evaluated;
            covered = insideSegment(s, markings[s.marking], h.p0) || covered;
        }
    }
    if (frame.collectStats != 0u && looked) {
        TM_ATOMIC_ADD64(stats.evaluatedLo, stats.evaluatedHi, evaluated)
        atomicMax(stats.maxPerPixel, evaluated);
        TM_ATOMIC_ADD64(stats.pixelsLo, stats.pixelsHi, 1u)
        TM_ATOMIC_ADD64(stats.slicesLo, stats.slicesHi, 1u)
        TM_ATOMIC_ADD64(stats.listedLo, stats.listedHi, evaluated)
        atomicMax(stats.maxListedPerPixel, evaluated);
    }
    outColor = passOutput(frame, color, alpha, coverage); // premultiplied, as markings.frag
}
