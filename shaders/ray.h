// A pixel's ray and where it meets the ground plane z = 0 (GLSL only).

// Rays meeting the ground farther than this are treated as the horizon.
const float kMaxRange = 1.0e7;

struct GroundHit {
    bool hit;
    vec3 dir;  // unnormalised ray direction
    float t;   // ray parameter of the hit
    vec2 p0;   // scene-local hit point
};

GroundHit groundHit(FrameUniforms frame, vec2 fragCoord) {
    float k = frame.eye.w;
    vec2 c = fragCoord - 0.5 * vec2(frame.imageSize);
    GroundHit h;
    h.dir = frame.forward.xyz + c.x * k * frame.right.xyz - c.y * k * frame.up.xyz;
    vec3 eye = frame.eye.xyz;
    h.hit = eye.z > 0.0 && -h.dir.z * kMaxRange > eye.z * length(h.dir);
    h.t = h.hit ? eye.z / -h.dir.z : 0.0;
    h.p0 = eye.xy + h.dir.xy * h.t;
    return h;
}
