#version 460
#extension GL_GOOGLE_include_directive : require
#include "layout.h"

layout(push_constant) uniform PushBlock { OverlayPush push; };
layout(location = 0) out vec4 outColor;

void main() { outColor = push.color; }
