#version 460
// Help and status text: quads in pixels from stb_easy_font, to clip space.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

layout(push_constant) uniform PushBlock { OverlayPush push; };
layout(location = 0) in vec2 position;

void main() {
    vec2 p = (position + push.offset) / push.viewport * 2.0 - 1.0;
    gl_Position = vec4(p, 0.0, 1.0);
}
