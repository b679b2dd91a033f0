#version 460
// The marking pass over the screen tiles where every ray misses the ground (tiles.vert's
// sky rectangles, drawn only where the view paints the sky): what markings.frag writes
// there, with its depth, depthFar, from the vertices rather than gl_FragDepth, so the
// depth test runs before the shader and the shader is a constant.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "ray.h"

layout(std140, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };

layout(location = 0) out vec4 outColor;

void main() { outColor = skyOutput(frame); }
