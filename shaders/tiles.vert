#version 460
// The marking pass as screen tiles of kScreenTile pixels, each one point (kPointTiles)
// or six vertices (two triangles): tile k of the view is tileLists[tileListOffset + k]
// where the CPU listed them (render/screen_tiles.h: the first reachedTiles some marking
// may reach), and the rest follow as rectangles of tiles (kRectTiles). The whole pass
// draws the reached ones, its variant without lookups the rest.
// Where they are not listed, the whole pass is one triangle over the view, as before tiles.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

layout(constant_id = kSpecPointTiles) const bool kPointTiles = false;
layout(constant_id = kSpecRectTiles) const bool kRectTiles = false;
layout(constant_id = kSpecSkyRects) const bool kSkyRects = false;

layout(std140, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };
layout(std430, binding = kBindingTileLists) readonly buffer TileBlock { uint tileLists[]; };

void main() {
    if (frame.tilesListed == 0u) {
        vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
        gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
        return;
    }
    uint k = kPointTiles ? uint(gl_VertexIndex) : uint(gl_VertexIndex) / 6u, v = uint(gl_VertexIndex) % 6u;
    // The list comes from a buffer: an entry past it draws nothing.
    uint at = kRectTiles ? frame.tileListOffset + frame.reachedTiles + 2u * k : frame.tileListOffset + k;
    uint words = uint(tileLists.length());
    bool inList = at >= frame.tileListOffset && at < words && (!kRectTiles || at + 1u < words);
    uint first = inList ? tileLists[at] : 0xFFFFFFFFu;
    uvec2 tile = uvec2(first & 0xFFFFu, first >> 16u);
    uint last = kRectTiles && inList ? tileLists[at + 1u] : first + 0x10001u;
    vec2 lo = vec2(tile * kScreenTile);
    vec2 hi = min(vec2(uvec2(last & 0xFFFFu, last >> 16u) * kScreenTile), vec2(frame.imageSize));
    if (any(greaterThanEqual(lo, hi))) {
        gl_Position = vec4(-2.0, -2.0, 0.0, 1.0); // past the view: outside the clip volume, and one point
        gl_PointSize = 1.0;
        return;
    }
    // Two triangles: (0,0) (1,0) (0,1) and (0,1) (1,0) (1,1).
    vec2 corner = vec2(v == 1u || v == 4u || v == 5u ? 1.0 : 0.0, v == 2u || v == 3u || v == 5u ? 1.0 : 0.0);
    vec2 pixel = mix(lo, hi, corner);
    if (kPointTiles) {
        // A whole tile (the CPU sends no other): its square is [lo, lo + kScreenTile]. The
        // point's centre stays inside the view, so it is not clipped away.
        pixel = lo + 0.5 * float(kScreenTile);
        gl_PointSize = float(kScreenTile);
    }
    gl_Position = vec4(pixel / vec2(frame.imageSize) * 2.0 - 1.0, kSkyRects ? frame.depthFar : 0.0, 1.0);
}
