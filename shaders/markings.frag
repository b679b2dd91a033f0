#version 460
// The marking pass: each pixel's square is a footprint on the ground z = 0. A long
// footprint is cut into slices along its long screen axis, each with its own ray, so
// perspective stays exact and each slice is roughly as wide as it is long. Each slice
// looks up the finest pyramid level whose margin covers it; the cell holding its centre
// lists every segment that can reach it, and each of those gives the covered fraction of
// the slice, computed analytically. The pixel is the mean of its slices.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#define tm_real float
#define tm_real2 vec2
#include "segment_eval.h"
#include "ray.h"

layout(std140, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };
layout(std430, binding = kBindingSegments) readonly buffer SegmentBlock { Segment segments[]; };
layout(std430, binding = kBindingMarkings) readonly buffer MarkingBlock { Marking markings[]; };
layout(std430, binding = kBindingCellTable) readonly buffer CellTableBlock { uvec2 cellTable[]; };
layout(std430, binding = kBindingCellLists) readonly buffer CellListBlock { uint cellLists[]; };
layout(std430, binding = kBindingLevels) readonly buffer LevelBlock { GridLevel levels[]; };
layout(std430, binding = kBindingStats) buffer StatsBlock { PassStats stats; };

layout(location = 0) out vec4 outColor;
#ifdef TM_DRAPE
#include "surface.h"
#endif

// False in the variant drawn over the screen tiles that no marking reaches (tiles.vert):
// there every list is empty, so the whole block below would add nothing.
layout(constant_id = kSpecEvaluateMarkings) const bool kEvaluateMarkings = true;
// True in the fills-only variant, drawn over the tiles where no marking reaches and every
// pixel finds the regions whole (render/screen_tiles.h's filled tiles): there the whole
// pass paints fillsWhole's colour alone, which this computes by the same code.
layout(constant_id = kSpecFillsOnly) const bool kFillsOnly = false;
// True over the reached tiles where every pixel is proven to find the regions whole: the
// whole pass would find that too (fillsWhole before the slices, none of them cut), so the
// slices' fill code is left out and the result is the same.
layout(constant_id = kSpecFillsWhole) const bool kFillsWhole = false;

// How markings under one footprint combine. Close up they overlap only where they cross,
// and crossing strokes are independent layers, painted in file order. Far away a
// footprint holds many disjoint markings (a row of bars, both sides of a runway), whose
// coverages add. The two models blend by the slice's reach (metres); both agree when
// one marking covers the slice, so the blend is continuous.
const float kNearReach = 0.5;
const float kFarReach = 4.0;

struct Accum {
    vec3 overColor;      // independent layers in file order: premultiplied colour
    float overAlpha;
    float overCoverage;  // their union
    vec3 sumColor;       // disjoint markings: sums
    float sumAlpha;
    float sumCoverage;
    uint marking;        // marking being accumulated
    float markingCoverage;
    TM_Style style;      // its style
    uint evaluated;      // segment evaluations, for PassStats
    bool stopWhenOpaque; // the slice is near (layers alone): stop under an opaque layer
    float farWeight;     // how far the slice uses the sum model: 0 layers alone, 1 sums alone
};

// Alpha at which what lies under a layer no longer shows in 16 bits.
const float kOpaque = 1.0 - 1.0 / 131072.0;

// Within one marking the segments partition the stroke (joins are cuts), so their
// coverages add. Lists ascend in file order and are walked from their end, so each
// marking goes under those already met (front to back): once they are opaque, nothing
// further down shows, and a pixel close up stops there.
void flushMarking(inout Accum a) {
    if (a.marking == kEmptyCellKey) return;
    Marking m = markings[a.marking];
    float c = min(a.markingCoverage, 1.0);
    float ca = c * m.color.a;
    // A core on its rim (a bordered line's yellow on its black, which lies further down the
    // list) adds only what it changes on the rim: its colour over the rim's, the alpha the
    // rim lacks, and no coverage, since the rim's counts it. Painted on the rim, that is
    // exact in both models for an opaque rim (the core's region shows the core, the rest
    // the rim); independent layers or a plain sum would count the core's area twice.
    // Without a rim (alpha 0) these are the plain layer and sum.
    vec4 rim = unpackUnorm4x8(m.rimColor);
    bool onRim = rim.a > 0.0;
    vec3 colour = (m.color.rgb - rim.rgb * rim.a) * ca;
    float alphaGain = ca * (1.0 - rim.a);
    a.overColor += colour * (1.0 - a.overAlpha);
    a.overAlpha += alphaGain * (1.0 - a.overAlpha);
    a.overCoverage = onRim ? a.overCoverage : 1.0 - (1.0 - a.overCoverage) * (1.0 - c);
    a.sumColor += colour;
    a.sumAlpha += alphaGain;
    a.sumCoverage += onRim ? 0.0 : c;
    a.marking = kEmptyCellKey;
}

void addSegment(inout Accum a, uint id, vec2 p0, vec2 jx, vec2 jy, vec2 outline[4], float reach) {
    // Ids come from a buffer: one past its end is skipped, never read (robustBufferAccess
    // may be off on the host's device).
    if (id >= uint(segments.length())) return;
    Segment s = segments[id];
    if (s.marking >= uint(markings.length())) return;
    vec2 rel = p0 - s.mid;
    vec2 n = vec2(-s.dir.y, s.dir.x);
    vec2 p = vec2(dot(rel, s.dir), dot(rel, n));
    // A cell lists every segment whose widened stroke reaches any of it, but a pixel's
    // footprint is far smaller than a cell: reject, before the full evaluation, the
    // segments whose stroke lies beyond the footprint. The curve stays within the larger
    // of its support arcs' sagittas, (L/2) |s| / (1 + c), of the chord, and within their
    // end tangents' triangles (tm_chordSlope): a point within `pad` of the curve at x lies
    // within the offset the curve may have at |x| - pad (a long curved segment's band
    // would otherwise hold every pixel beside it, its ends' too).
    float bulge = s.halfLength * max(abs(s.halfTan1), abs(s.halfTan2));
    float pad = kPastEndReach * s.reach + reach;
    float offset = min(bulge, 1.001 * tm_chordSlope(s.halfTan1, s.halfTan2) * max(s.halfLength - abs(p.x) + pad, 0.0));
    if (abs(p.x) > s.halfLength + pad || abs(p.y) > offset + pad) return;
    // On a straight segment the arc position is the chord's (segment_eval.h's nearest
    // point is p.x clamped, exactly), so a footprint within one of its gaps is known to
    // add nothing: beside a dashed centre line close up, most pixels are in a gap.
    if (s.halfTan1 == 0.0 && s.halfTan2 == 0.0) {
        vec2 dash = vec2(markings[s.marking].dashOn, markings[s.marking].dashOff);
        float arc = s.arcStart + clamp(p.x, -s.halfLength, s.halfLength) + s.halfLength;
        float along = 0.5 * (abs(dot(jx, s.dir)) + abs(dot(jy, s.dir)));
        if (tm_inDashGap(arc, along, dash.x, dash.y, s.arcStart, s.arcStart + 2.0 * s.halfLength, kDashGapMargin))
            return;
    }
    if (s.marking != a.marking) {
        flushMarking(a);
        if (a.stopWhenOpaque && a.overAlpha >= kOpaque) return;
        a.marking = s.marking;
        a.markingCoverage = 0.0;
        Marking m = markings[s.marking];
        a.style.lines = clamp(m.lines, 1u, kMaxLinesPerMarking);
        a.style.spacing = m.spacing;
        a.style.dashOn = m.dashOn;
        a.style.dashOff = m.dashOff;
    }
    ++a.evaluated;
    TM_Shape sh;
    sh.halfLength = s.halfLength;
    vec2 circle1 = tm_supportCircle(s.halfTan1), circle2 = tm_supportCircle(s.halfTan2);
    sh.c1 = circle1.x;
    sh.s1 = circle1.y;
    sh.c2 = circle2.x;
    sh.s2 = circle2.y;
    vec2 joinTurns = unpackHalf2x16(s.joinTurns);
    a.style.halfWidth = s.halfWidth;
    a.style.arcStart = s.arcStart;
    a.style.joinTurn1 = joinTurns.x;
    a.style.joinTurn2 = joinTurns.y;
    vec2 fx = vec2(dot(jx, s.dir), dot(jx, n)), fy = vec2(dot(jy, s.dir), dot(jy, n));
    vec2 q[4];
    for (int k = 0; k < 4; ++k) q[k] = vec2(dot(outline[k], s.dir), dot(outline[k], n));
    uint caps = s.flags & 0xFu;
    // Where coverages are summed (far away) a segment adds only what later markings leave
    // showing; as layers (close up) all of it, since the layers resolve the overlap.
    float scale = ((s.flags >> kSegDensityShift) != 0u ? unpackHalf2x16(s.flags >> kSegDensityShift).x : 1.0) *
                  mix(1.0, s.farShare, a.farWeight);
    // Beside a sharp corner the two strokes overlap and are not cut (segment_eval.h):
    // close up, where the overlap is resolved, the larger coverage wins; far away, where
    // ink must add up, each stroke is cut flush at its own end, as a butt end would be.
    // Both are the one evaluation below, run once or twice: pixels run in lockstep, and
    // one call site costs a group its longest loop, not every branch any pixel takes.
    bool sharp = (s.flags & kSegSharpJoin) != 0u;
    float far = sharp ? a.farWeight : 0.0;
    uint flush = caps | (abs(joinTurns.x) > TM_SHARP_HALF_TURN ? kSegButtStart : 0u) |
                 (abs(joinTurns.y) > TM_SHARP_HALF_TURN ? kSegButtEnd : 0u);
    float near = 0.0, cut = 0.0;
    for (uint pass = far < 1.0 ? 0u : 1u; pass < (far > 0.0 ? 2u : 1u); ++pass) {
        float c = tm_segmentCoverageIn(sh, a.style, pass == 0u ? caps : flush, p, fx, fy, q[0], q[1], q[2], q[3]);
        if (pass == 0u) near = c;
        else cut = c;
    }
    a.markingCoverage = sharp ? mix(max(a.markingCoverage, scale * near), a.markingCoverage + scale * cut, far)
                              : a.markingCoverage + scale * near;
}

// The list whose head is at cellLists[at]: (first id's offset, count). Offsets and counts
// come from a buffer, so both are bounded: a head past it is an empty list, a count is
// clamped to the buffer's end and to `longest` (the longest list the CPU built), so a bad
// count costs at most the worst real pixel, never 2^31 iterations.
uvec2 listAt(uint at, uint longest) {
    uint words = uint(cellLists.length());
    if (at >= words) return uvec2(0u);
    return uvec2(at + 1u, min(min(cellLists[at], words - at - 1u), longest));
}

// The list of the level's cell holding p0: (first id's offset, count), or an empty one;
// a count above `longest` is not believed.
uvec2 cellRangeIn(uint level, vec2 p0, uint longest) {
    GridLevel l = levels[level];
    vec2 g = (p0 - l.origin) / l.cellSize;
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(l.columns) && g.y < float(l.rows))) return uvec2(0u);
    uint key = tm_cellKey(uint(g.x), uint(g.y));
    uint slot = tm_cellHash(key) & l.hashMask;
    uint slots = uint(cellTable.length());
    if (l.tableOffset >= slots || l.hashMask >= slots - l.tableOffset) return uvec2(0u);
    // The probe finds the key's slot and nothing else: lavapipe runs a loop's whole body
    // for a group of pixels as often as its longest probe, so what follows a match runs
    // once, after the loop (inside it, the pass took 2-6% longer on the bench's views).
    bool found = false;
    uint at = 0u;
    for (uint probe = 0u; probe <= min(l.maxProbe, l.hashMask); ++probe) {
        uvec2 e = cellTable[l.tableOffset + slot];
        if (e.x == key) {
            found = true;
            at = e.y;
            break;
        }
        if (e.x == kEmptyCellKey) break;
        slot = (slot + 1u) & l.hashMask;
    }
    uint words = uint(cellLists.length());
    if (!found || at >= words) return uvec2(0u);
    // A dense cell is split into n x n children: the one holding p0.
    uint head = cellLists[at];
    if (head >= kCellSplit) {
        if ((head & 0xFu) > kMaxSplitLog2) return uvec2(0u);
        uint n = 1u << (head & 0xFu);
        uvec2 c = min(uvec2((g - floor(g)) * float(n)), uvec2(n - 1u));
        uint child = 1u + c.y * n + c.x;
        if (child >= words - at) return uvec2(0u);
        uint offset = cellLists[at + child];
        if (offset >= words - at) return uvec2(0u);
        at += offset;
        if (cellLists[at] >= kCellSplit) return uvec2(0u); // children are not split
    }
    return listAt(at, longest);
}

uvec2 cellRange(uint level, vec2 p0) { return cellRangeIn(level, p0, frame.longestCellList); }

// The finest level whose margin covers `reach`, or levelCount when none does.
uint levelFor(float reach) {
    uint level = 0u;
    uint count = min(frame.levelCount, uint(levels.length()));
    while (level < count && levels[level].margin < reach) ++level;
    return level;
}

// The segments that can cover a footprint centred at p0 reaching `reach` metres: the
// finest level whose margin covers it, else (larger than the coarsest margin) all of the
// coarsest level, when the footprint meets the scene at all.
uvec2 footprintList(vec2 p0, vec2 jx, vec2 jy, float reach) {
    if (frame.variant == kVariantBruteForce) return listAt(frame.sceneList, frame.segmentCount);
    uint level = levelFor(reach);
    if (level < min(frame.levelCount, uint(levels.length()))) return cellRange(level, p0);
    vec2 extent = 0.5 * (abs(jx) + abs(jy));
    if (any(lessThan(p0 + extent, frame.sceneLo)) || any(greaterThan(p0 - extent, frame.sceneHi))) return uvec2(0u);
    return listAt(frame.coarsestList, frame.longestCellList);
}

#include "fills.h"

void main() {
#ifdef TM_DRAPE
    // The host drew no ground here: as where a ray misses the plane.
    bool onSurface = drapeOnSurface(frame, gl_FragCoord.xy);
#else
    const bool onSurface = true;
#endif
    GroundHit h = groundHit(frame, gl_FragCoord.xy);
    if (!onSurface || !h.hit) {
        if (frame.paintSky == 0u) discard;
        gl_FragDepth = frame.depthFar;
        outColor = skyOutput(frame);
        return;
    }
    // Whatever the host drew in front of the ground (raised geometry, an aircraft) hides
    // the markings: the depth test against its depth buffer (draped on a multisampled
    // target, the ground's stencil bits instead, sample by sample).
    gl_FragDepth = groundDepth(frame, h);
    if (kFillsOnly) {
        vec2 jx, jy;
        footprintAxes(frame, h, jx, jy);
        vec4 whole;
        fillsWhole(h.p0, length(jx) + length(jy), whole);
        outColor = passOutput(frame, whole.rgb, whole.a, 0.0);
        return;
    }
    vec3 color = vec3(0.0); // premultiplied, mean over the slices
    float alpha = 0.0, coverage = 0.0;
    uint evaluated = 0u, sliceCount = 0u, listed = 0u;
    uint grounded = 0u; // slices whose ray meets the ground
    if (kEvaluateMarkings) {
        vec2 jx, jy;
        footprintAxes(frame, h, jx, jy);
        bool alongX = length(jx) >= length(jy);
        float major = max(length(jx), length(jy)), minor = min(length(jx), length(jy));
        // Slices about as long as the footprint is wide (slicing even 1.2:1 footprints
        // halves the straight-edge model's p99 error on tight curves at grazing views).
        uint n = uint(clamp(ceil(major / max(minor, kMinSliceLength)), 1.0, float(kMaxSlices)));
        // One lookup for the whole pixel first: where nothing is near, skip the slices. The
        // footprint is a trapezoid, longer on its far side than the parallelogram at its
        // centre; doubling the reach covers it while the far edge's ray meets the ground
        // at most twice as far as the centre's (checked; near the horizon, no early-out).
        // Filled regions are taken slice by slice, unless no boundary comes near the pixel:
        // then they are the same all over it, found once.
        bool fillSlices = frame.fillLevelCount > 0u && !kFillsWhole;
        vec4 wholeFill = vec4(0.0);
        if (kFillsWhole) fillsWhole(h.p0, length(jx) + length(jy), wholeFill);
        bool marksNear = true; // as without regions: the markings' image does not depend on them
        if (n > 1u || fillSlices) {
            GroundHit farEdge = groundHit(frame, gl_FragCoord.xy + (alongX ? vec2(0.5, 0.0) : vec2(0.0, -0.5)));
            GroundHit nearEdge = groundHit(frame, gl_FragCoord.xy - (alongX ? vec2(0.5, 0.0) : vec2(0.0, -0.5)));
            float tFar = max(farEdge.hit ? farEdge.t : 1e30, nearEdge.hit ? nearEdge.t : 1e30);
            bool bounded = tFar <= 2.0 * h.t;
            if (fillSlices && bounded && fillsWhole(h.p0, length(jx) + length(jy), wholeFill)) fillSlices = false;
            if (n > 1u && bounded && footprintList(h.p0, 2.0 * jx, 2.0 * jy, length(jx) + length(jy)).y == 0u)
                marksNear = false;
            if (!marksNear && !fillSlices) n = 0u;
        }
        sliceCount = n;
        for (uint i = 0u; i < n; ++i) {
            // Slice i of the pixel square, along its long axis: its own ray and Jacobian.
            float offset = (float(i) + 0.5) / float(n) - 0.5;
            GroundHit s = n == 1u ? h : groundHit(frame, gl_FragCoord.xy + (alongX ? vec2(offset, 0.0) : vec2(0.0, offset)));
            if (!s.hit) continue; // this part of the pixel sees the sky
            ++grounded;
            vec2 sx, sy;
            footprintAxes(frame, s, sx, sy);
            if (alongX) sx /= float(n); else sy /= float(n);
            float reach = 0.5 * (length(sx) + length(sy));
            // A slice within 6 degrees of level whose first-order footprint reaches back
            // more than half its range towards the eye lies at the horizon (its height on
            // screen exceeds its angle below it, so its far edge sees ground many times
            // farther, or the sky): the model means nothing there, and such a footprint
            // would gather markings from anywhere along its azimuth, even under the eye.
            // It reads none, which bounds every slice there that reads
            // (render/screen_tiles.cpp skips the horizon's tiles so). Steeper, a footprint
            // as large as its range is only a wide pixel, and is right.
            float rayLength = length(s.dir);
            if (rayDescent(s.dir) < kHorizonSine * rayLength && 2.0 * reach > s.t * rayLength) continue;
            Accum a;
            a.overColor = vec3(0.0);
            a.overAlpha = 0.0;
            a.overCoverage = 0.0;
            a.sumColor = vec3(0.0);
            a.sumAlpha = 0.0;
            a.sumCoverage = 0.0;
            a.marking = kEmptyCellKey;
            a.markingCoverage = 0.0;
            a.style.lines = 1u;
            a.style.spacing = 0.0;
            a.style.dashOn = 0.0;
            a.style.dashOff = 0.0;
            a.evaluated = 0u;
            uvec2 range = marksNear ? footprintList(s.p0, sx, sy, reach) : uvec2(0u);
            listed += range.y;
            a.stopWhenOpaque = reach <= kNearReach;
            a.farWeight = smoothstep(kNearReach, kFarReach, reach);
            // The slice's own outline on the ground, from its corners' rays: neighbouring
            // slices and pixels share its edges, where the parallelogram overlaps them by
            // its first-order error (segment_eval.h). Near the horizon, where a corner
            // misses the ground or lies much farther, the parallelogram.
            vec2 outline[4];
            outline[0] = -0.5 * (sx + sy);
            outline[1] = 0.5 * (sx - sy);
            outline[2] = 0.5 * (sx + sy);
            outline[3] = 0.5 * (sy - sx);
            // Only where there is something to cut (a region's boundary may be anywhere).
            if (range.y > 0u || fillSlices) {
                float lo = offset - 0.5 / float(n), hi = offset + 0.5 / float(n);
                vec2 corner[4];
                bool usable = true;
                for (int k = 0; k < 4; ++k) {
                    vec2 along = vec2(k == 1 || k == 2 ? hi : lo, k < 2 ? -0.5 : 0.5);
                    GroundHit c = groundHit(frame, gl_FragCoord.xy + (alongX ? along : along.yx));
                    usable = usable && c.hit && c.t <= 4.0 * s.t;
                    corner[k] = c.p0 - s.p0;
                }
                if (usable)
                    for (int k = 0; k < 4; ++k) outline[k] = corner[k];
            }
            for (uint j = range.y; j > 0u; --j) {
                addSegment(a, cellLists[range.x + j - 1u], s.p0, sx, sy, outline, reach);
                if (a.stopWhenOpaque && a.marking == kEmptyCellKey && a.overAlpha >= kOpaque) break;
            }
            flushMarking(a);
            evaluated += a.evaluated;
            float sumScale = a.sumAlpha > 1.0 ? 1.0 / a.sumAlpha : 1.0;
            vec3 sliceColor = mix(a.overColor, a.sumColor * sumScale, a.farWeight);
            float sliceAlpha = mix(a.overAlpha, min(a.sumAlpha, 1.0), a.farWeight);
            // The markings lie on the filled regions, over them. Slice by slice: a
            // region's area within a slice's outline is its covered fraction of the slice
            // only where the slice is nearly affine, as the slices are made to be (the whole
            // pixel's outline, taken at once, weighs its far part by its ground area: at
            // 1 km on the approach its mean error was 0.03 against 0.002 by slices).
            if (!kFillsWhole && fillSlices) {
                vec4 fill = fillLayer(s.p0, outline);
                sliceColor += (1.0 - sliceAlpha) * fill.rgb;
                sliceAlpha += (1.0 - sliceAlpha) * fill.a;
            }
            color += sliceColor;
            alpha += sliceAlpha;
            coverage += mix(a.overCoverage, min(a.sumCoverage, 1.0), a.farWeight);
        }
        // The mean over the slices, those seeing sky counting nothing; draped on one sample
        // of a multisampled ground, over those seeing ground: the stencil already keeps
        // the pixel's sky samples out, and the resolve weighs by the rest.
        uint slicesOver = kDrape && frame.surfaceOneSample != 0u && grounded > 0u ? grounded : n;
        float inv = n > 0u ? 1.0 / float(slicesOver) : 0.0;
        color = max(color, vec3(0.0)) * inv; // a core's rim correction is negative where its rim is not listed
        alpha *= inv;
        coverage *= inv;
        if (frame.fillLevelCount > 0u && (kFillsWhole || !fillSlices)) {
            color += (1.0 - alpha) * wholeFill.rgb;
            alpha += (1.0 - alpha) * wholeFill.a;
        }
    }
    if (!kEvaluateMarkings && frame.showSkippedTiles != 0u) {
        color = vec3(0.0, 0.05, 0.25);
        alpha = 0.25;
        coverage = 1.0;
    }
    if (frame.collectStats != 0u && sliceCount > 0u) {
        TM_ATOMIC_ADD64(stats.evaluatedLo, stats.evaluatedHi, evaluated)
        atomicMax(stats.maxPerPixel, evaluated);
        TM_ATOMIC_ADD64(stats.pixelsLo, stats.pixelsHi, 1u)
        TM_ATOMIC_ADD64(stats.slicesLo, stats.slicesHi, sliceCount)
        TM_ATOMIC_ADD64(stats.listedLo, stats.listedHi, listed)
        atomicMax(stats.maxListedPerPixel, listed);
    }
    // Premultiplied: blended over what the host drew (ONE, ONE_MINUS_SRC_ALPHA), or
    // written for the host to compose.
    outColor = passOutput(frame, color, alpha, coverage);
}
