// A pixel's ray and where it meets the ground plane z = 0 (GLSL only).

// kMaxRange (layout.h): rays meeting the ground farther than it are the horizon.

// Draped (markings.frag built with TM_DRAPE, for a host's ground): the pixel's ground is
// the plane tangent to the host's surface at the point its centre's depth shows
// (surface.h sets drapePlane per pixel), and every ray of the pixel (its slices', its
// corners') meets that plane. Otherwise the ground is z = 0. A separate build, not a
// specialisation: the flat pass then reads no surface image at all.
#ifdef TM_DRAPE
const bool kDrape = true;
#else
const bool kDrape = false;
#endif
struct GroundPlane {
    vec3 normal;  // unit, facing the eye
    float height; // of the eye above the plane, along normal (> 0)
};
GroundPlane drapePlane;

// How fast a ray nears the ground per unit of its parameter (-dir.z on z = 0).
float rayDescent(vec3 dir) { return kDrape ? -dot(drapePlane.normal, dir) : -dir.z; }

struct GroundHit {
    bool hit;
    vec3 dir;  // unnormalised ray direction
    float t;   // ray parameter of the hit
    vec2 p0;   // scene-local hit point
};

GroundHit groundHit(FrameUniforms frame, vec2 fragCoord) {
    GroundHit h;
    h.dir = frame.rayBase.xyz + fragCoord.x * frame.rayDx.xyz + fragCoord.y * frame.rayDy.xyz;
    vec3 eye = frame.eye.xyz;
    if (kDrape) {
        float descent = rayDescent(h.dir);
        h.hit = descent * kMaxRange > drapePlane.height * length(h.dir);
        h.t = h.hit ? drapePlane.height / descent : 0.0;
    } else {
        h.hit = eye.z > 0.0 && -h.dir.z * kMaxRange > eye.z * length(h.dir);
        h.t = h.hit ? eye.z / -h.dir.z : 0.0;
    }
    h.p0 = eye.xy + h.dir.xy * h.t;
    return h;
}

// The pixel's square on the ground: the derivatives of the hit point along the
// framebuffer's x and y, from the ray itself (d p0 = t (dv - v dv.z / v.z)), not from
// neighbouring fragments. Draped, the square on the tangent plane (d p = t (dv - v
// (n.dv) / (n.v))), mapped to x, y: the markings drape vertically.
void footprintAxes(FrameUniforms frame, GroundHit h, out vec2 jx, out vec2 jy) {
    vec3 dx = frame.rayDx.xyz, dy = frame.rayDy.xyz;
    if (kDrape) {
        vec3 n = drapePlane.normal;
        float nv = dot(n, h.dir);
        jx = h.t * (dx.xy - h.dir.xy * (dot(n, dx) / nv));
        jy = h.t * (dy.xy - h.dir.xy * (dot(n, dy) / nv));
        return;
    }
    jx = h.t * (dx.xy - h.dir.xy * (dx.z / h.dir.z));
    jy = h.t * (dy.xy - h.dir.xy * (dy.z / h.dir.z));
}

// What a marking pass writes at its ground hit goes to the depth test against what the
// host drew: the hit point, pulled towards the eye by this fraction of its distance so a
// host ground drawn at z = 0 (whose rasterised depth differs in its last bits) never hides
// it, while anything standing on the ground (an aircraft's wheel, a box) does.
const float kDepthPull = 1.0 / 4096.0;

float groundDepth(FrameUniforms frame, GroundHit h) {
    vec3 p = frame.eye.xyz + h.dir * (h.t * (1.0 - kDepthPull));
    vec4 clip = frame.clipFromLocal * vec4(p, 1.0);
    return clamp(clip.z / clip.w, 0.0, 1.0);
}

// The pass's output from premultiplied linear colour, alpha and coverage.
vec4 passOutput(FrameUniforms frame, vec3 color, float alpha, float coverage) {
    return frame.outputKind == kOutputCoverage ? vec4(coverage, 0.0, 0.0, 1.0) : vec4(color, alpha);
}

// The sky, where the ray misses the ground (only when the view paints it).
vec4 skyOutput(FrameUniforms frame) {
    return frame.outputKind == kOutputCoverage ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(frame.skyColor.rgb, 1.0);
}
