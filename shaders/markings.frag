#version 460
// The marking pass: each pixel's ray meets the ground plane z = 0 at p0; the cell holding
// p0 lists the segments whose stroke (widened by the filter margin) can reach it; each of
// those gives a coverage of the pixel's footprint, computed analytically from the ray.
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
layout(binding = kBindingGround) uniform sampler2D groundImage;

layout(location = 0) out vec4 outColor;

// With end angles below 80 degrees the curve stays within 1.35 half lengths of the chord
// midpoint: a cheap reject before the full evaluation.
const float kBulgeReach = 1.35;

// Markings accumulate premultiplied over a transparent start, so the result composites
// over whatever the ground pass left (pavement, texture) in one step.
struct Accum {
    vec3 color;          // premultiplied colour of the markings so far
    float coverage;      // union of all markings so far (their alpha)
    uint marking;        // marking being accumulated
    float markingCoverage;
    TM_Style style;      // its style
};

// Markings composite in file order; within one marking its segments overlap at joins, so
// they combine by max rather than as independent layers.
void flushMarking(inout Accum a) {
    if (a.marking == kEmptyCellKey) return;
    Marking m = markings[a.marking];
    float c = a.markingCoverage * m.color.a;
    a.color = m.color.rgb * c + a.color * (1.0 - c);
    a.coverage = 1.0 - (1.0 - a.coverage) * (1.0 - a.markingCoverage);
}

void addSegment(inout Accum a, uint id, vec2 p0, vec2 jx, vec2 jy, float reach) {
    Segment s = segments[id];
    if (s.marking != a.marking) {
        flushMarking(a);
        a.marking = s.marking;
        a.markingCoverage = 0.0;
        Marking m = markings[s.marking];
        a.style.lines = m.lines;
        a.style.spacing = m.spacing;
        a.style.dashOn = m.dashOn;
        a.style.dashOff = m.dashOff;
    }
    vec2 rel = p0 - s.mid;
    float r = kBulgeReach * s.halfLength + s.reach + reach;
    if (dot(rel, rel) > r * r) return;
    vec2 n = vec2(-s.dir.y, s.dir.x);
    TM_Shape sh;
    sh.halfLength = s.halfLength;
    sh.c1 = s.c1;
    sh.s1 = s.s1;
    sh.c2 = s.c2;
    sh.s2 = s.s2;
    a.style.halfWidth = s.halfWidth;
    a.style.arcStart = s.arcStart;
    float c = tm_segmentCoverage(sh, a.style, s.flags, vec2(dot(rel, s.dir), dot(rel, n)),
                                 vec2(dot(jx, s.dir), dot(jx, n)), vec2(dot(jy, s.dir), dot(jy, n)));
    a.markingCoverage = max(a.markingCoverage, c);
}

// The cell's list in list2, or an empty one.
uvec2 cellRange(vec2 p0) {
    vec2 g = (p0 - frame.gridOrigin) / frame.cellSize;
    if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < float(frame.gridColumns) && g.y < float(frame.gridRows)))
        return uvec2(0u);
    uint key = tm_cellKey(uint(g.x), uint(g.y));
    uint slot = tm_cellHash(key) & frame.hashMask;
    for (uint probe = 0u; probe <= frame.maxProbe; ++probe) {
        uvec2 e = cellTable[slot];
        if (e.x == key) return uvec2(e.y + 1u, cellLists[e.y]);
        if (e.x == kEmptyCellKey) break;
        slot = (slot + 1u) & frame.hashMask;
    }
    return uvec2(0u);
}

void main() {
    vec4 ground = texelFetch(groundImage, ivec2(gl_FragCoord.xy), 0);
    GroundHit h = groundHit(frame, gl_FragCoord.xy);
    Accum a;
    a.color = vec3(0.0);
    a.coverage = 0.0;
    a.marking = kEmptyCellKey;
    a.markingCoverage = 0.0;
    a.style.lines = 1u;
    a.style.spacing = 0.0;
    a.style.dashOn = 0.0;
    a.style.dashOff = 0.0;
    // Raised geometry (ground.a = 1) in front of the ground hides the markings entirely.
    if (h.hit && ground.a < 1.0) {
        float k = frame.eye.w;
        vec3 right = frame.right.xyz * k, up = frame.up.xyz * k;
        // The pixel's square on the ground: derivative of p0 along the pixel axes, from the
        // ray itself (d p0 = t0 (dv - v dv.z / v.z)), not from neighbouring fragments.
        vec2 jx = h.t * (right.xy - h.dir.xy * (right.z / h.dir.z));
        vec2 jy = h.t * (-up.xy + h.dir.xy * (up.z / h.dir.z));
        float reach = 0.5 * (length(jx) + length(jy));
        if (reach > frame.filterMargin) {
            // The grid only lists segments within the margin: filter no wider than that.
            float shrink = frame.filterMargin / reach;
            jx *= shrink;
            jy *= shrink;
            reach = frame.filterMargin;
        }
        if (frame.variant == kVariantBruteForce) {
            for (uint i = 0u; i < frame.segmentCount; ++i) addSegment(a, i, h.p0, jx, jy, reach);
        } else {
            uvec2 range = cellRange(h.p0);
            for (uint i = 0u; i < range.y; ++i) addSegment(a, cellLists[range.x + i], h.p0, jx, jy, reach);
        }
        flushMarking(a);
    }
    float visible = 1.0 - ground.a;
    if (frame.outputKind == kOutputCoverage)
        outColor = vec4(a.coverage * visible, 0.0, 0.0, 1.0);
    else
        outColor = vec4(a.color * visible + ground.rgb * (1.0 - a.coverage * visible), 1.0);
}
