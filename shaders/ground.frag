#version 460
// Base colour (factor times texture); raised geometry hides markings by its depth.
// Raised faces get a little sun so their shape reads; flat ground stays as authored.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

layout(set = 1, binding = kBindingMaterialTexture) uniform sampler2D baseColorTexture;
layout(push_constant) uniform PushBlock { GroundPush push; };

layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 position;
layout(location = 0) out vec4 outColor;

const vec3 kSun = vec3(0.42, -0.56, 0.71); // unit: from the south-east, 45 degrees up

void main() {
    // Over the plane z = 0 what lies under it never shows: a box sunk into the ground
    // would otherwise cover the ground in front of it. Per pixel, where the device has no
    // clip distances (ground_clipped.vert cuts per sample).
    if (push.clipBelowGround != 0u && position.z < 0.0) discard;
    vec4 c = push.baseColor;
    if (push.textured != 0u) c *= texture(baseColorTexture, uv);
    if (push.raised != 0u) {
        vec3 n = normalize(cross(dFdx(position), dFdy(position)));
        c.rgb *= 0.55 + 0.45 * abs(dot(n, kSun));
    }
    outColor = vec4(c.rgb, 1.0); // opaque: the marking pass blends over it
}
