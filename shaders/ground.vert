#version 460
// Ground geometry in scene-local metres, projected with the same camera as the marking
// pass's rays.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

layout(std140, set = 0, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };

layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv;
layout(location = 0) out vec2 outUv;
layout(location = 1) out vec3 outPosition;
#ifdef TM_CLIP_BELOW
// Raised geometry over the plane z = 0: what lies under it is cut away, per sample.
out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[1];
};
#endif

void main() {
    outUv = uv;
    outPosition = position;
    gl_Position = frame.clipFromLocal * vec4(position, 1.0);
#ifdef TM_CLIP_BELOW
    gl_ClipDistance[0] = position.z; // a vertex on z = 0 is kept: d = 0 is inside
#endif
}
