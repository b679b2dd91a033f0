#version 460
// The bitmap method, what most simulators do: the markings' coverage baked into a
// mipmapped texture over the airport (render/bitmap.h), sampled with trilinear and 16x
// anisotropic filtering. The footprint comes from the pixel's ray, as in markings.frag,
// and sets the filter, so no screen derivatives are involved. Small footprints
// read the fine tiles, whose gutter holds every texel their filter can reach; larger ones
// read the coarse whole-airport texture, so no footprint ever filters across a seam.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "ray.h"

layout(std140, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };
layout(std140, set = 2, binding = kBindingBitmapInfo) uniform BitmapBlock { BitmapInfo bitmap; };
layout(set = 2, binding = kBindingBitmapTiles) uniform sampler2DArray tiles;
layout(set = 2, binding = kBindingBitmapCoarse) uniform sampler2D coarse;
layout(std430, set = 2, binding = kBindingBitmapTable) readonly buffer TableBlock { uint tileLayer[]; };

layout(location = 0) out vec4 outColor;

// The bake stores coverage only, one byte per texel, which favours the bitmap's memory
// (a colour bake would take 4x); every marking is painted in this one colour.
const vec3 kMarkingColor = vec3(1.0);

// 16x anisotropic filtering, done here rather than by the sampler: up to 16 trilinear
// probes spread along the footprint's long axis, each at the level of detail of what it
// covers (the short axis, or a sixteenth of the long one), which is how the hardware
// filter works. lavapipe's sampler anisotropy cost 80 times trilinear at touchdown and
// did not finish some frames far out on the approach, so the sampler is trilinear only.
struct Probes {
    vec2 step; // uv between probes, along the long axis
    int count;
    float lod;
};
Probes anisotropic(vec2 gx, vec2 gy, vec2 texels) {
    float lx = length(gx * texels), ly = length(gy * texels);
    float major = max(lx, ly), minor = min(lx, ly);
    Probes p;
    p.count = int(clamp(ceil(major / max(minor, 1e-6)), 1.0, 16.0));
    p.step = (lx >= ly ? gx : gy) / float(p.count);
    p.lod = log2(max(max(minor, major / float(p.count)), 1e-6));
    return p;
}

float sampleTiles(vec2 uv, float layer, vec2 gx, vec2 gy) {
    Probes p = anisotropic(gx, gy, vec2(float(bitmap.layerTexels)));
    float sum = 0.0;
    for (int i = 0; i < p.count; ++i)
        sum += textureLod(tiles, vec3(uv + (float(i) + 0.5 - 0.5 * float(p.count)) * p.step, layer), p.lod).r;
    return sum / float(p.count);
}

float sampleCoarse(vec2 uv, vec2 gx, vec2 gy) {
    Probes p = anisotropic(gx, gy, vec2(bitmap.coarseSize));
    float sum = 0.0;
    for (int i = 0; i < p.count; ++i)
        sum += textureLod(coarse, uv + (float(i) + 0.5 - 0.5 * float(p.count)) * p.step, p.lod).r;
    return sum / float(p.count);
}

// Coverage of the footprint centred at p (scene-local) with axes jx, jy (metres).
float bitmapCoverage(vec2 p, vec2 jx, vec2 jy) {
    vec2 g = (p - bitmap.origin) / bitmap.texel; // fine texel units
    vec2 tx = jx / bitmap.texel, ty = jy / bitmap.texel;
    vec2 fineSize = vec2(bitmap.columns, bitmap.rows) * float(bitmap.tileTexels);
    bool inside = all(greaterThanEqual(g, vec2(0.0))) && all(lessThan(g, fineSize));
    if (inside && max(length(tx), length(ty)) <= bitmap.fineLimit) {
        uvec2 tile = min(uvec2(g / float(bitmap.tileTexels)), uvec2(bitmap.columns, bitmap.rows) - 1u);
        uint layer = tileLayer[tile.y * bitmap.columns + tile.x];
        if (layer == 0u) return 0.0; // no ink within the tile or its gutter
        float inv = 1.0 / float(bitmap.layerTexels);
        vec2 uv = (g - vec2(tile) * float(bitmap.tileTexels) + float(bitmap.gutter)) * inv;
        return sampleTiles(uv, float(layer - 1u), tx * inv, ty * inv);
    }
    // The coarse texture's border is transparent black: out of the baked area is no ink.
    vec2 scale = 1.0 / (bitmap.coarseTexel * vec2(bitmap.coarseSize));
    return sampleCoarse((p - bitmap.origin) * scale, jx * scale, jy * scale);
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
    // The pixel's square on the ground, from the ray (as markings.frag computes it).
    vec2 jx, jy;
    footprintAxes(frame, h, jx, jy);
    float c = bitmapCoverage(h.p0, jx, jy);
    outColor = passOutput(frame, kMarkingColor * c, c, c); // premultiplied, as markings.frag
}
