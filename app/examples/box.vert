#version 460
// The example host's own geometry: an axis-aligned box (36 vertices, no buffers), drawn
// with the host's camera. Its ground is a flat box whose top face is z = 0.
layout(push_constant) uniform Push {
    mat4 clipFromWorld;
    vec4 lo, hi;  // corners, world metres
    vec4 color;   // linear
} push;
layout(location = 0) out vec3 shade;

void main() {
    int face = gl_VertexIndex / 6, corner = gl_VertexIndex % 6;
    int axis = face / 2;
    const ivec2 quad[6] = ivec2[](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
    vec3 t;
    t[axis] = float(face % 2);
    t[(axis + 1) % 3] = float(quad[corner].x);
    t[(axis + 2) % 3] = float(quad[corner].y);
    gl_Position = push.clipFromWorld * vec4(mix(push.lo.xyz, push.hi.xyz, t), 1.0);
    shade = push.color.rgb * (0.55 + 0.08 * float(face)); // each face its own shade
}
