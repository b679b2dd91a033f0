#version 460
layout(push_constant) uniform Push { vec2 viewport; vec2 offset; vec4 color; } push;
layout(location = 0) out vec4 outColor;

void main() { outColor = push.color; }
