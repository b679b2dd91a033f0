#version 460
// The ground pass's first draw: sky where the pixel's ray misses the ground, the scene's
// ground colour where it hits (outside every polygon). Alpha 0: nothing raised.
#extension GL_GOOGLE_include_directive : require
#include "layout.h"
#include "ray.h"

layout(std140, set = 0, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };

layout(location = 0) out vec4 outColor;

void main() {
    GroundHit h = groundHit(frame, gl_FragCoord.xy);
    outColor = vec4(h.hit ? frame.groundColor.rgb : frame.skyColor.rgb, 0.0);
}
