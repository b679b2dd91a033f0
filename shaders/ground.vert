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

void main() {
    outUv = uv;
    outPosition = position;
    gl_Position = frame.clipFromLocal * vec4(position, 1.0);
}
