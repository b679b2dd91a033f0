#version 460
// The floor under every marking pass: a full-screen pass that writes a constant. What a
// marking pass costs above this is its own work; the rest is rasterising and writing
// every pixel.
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(0.0); } // transparent: blended over, it leaves the ground
