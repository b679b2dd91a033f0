#version 460
// Help and status text: quads in pixels from stb_easy_font, to clip space.
layout(push_constant) uniform Push { vec2 viewport; vec2 offset; vec4 color; } push;
layout(location = 0) in vec2 position;

void main() {
    vec2 p = (position + push.offset) / push.viewport * 2.0 - 1.0;
    gl_Position = vec4(p, 0.0, 1.0);
}
