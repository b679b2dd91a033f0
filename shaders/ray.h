// A pixel's ray and where it meets the ground plane z = 0 (GLSL only).

// kMaxRange (layout.h): rays meeting the ground farther than it are the horizon.

// Draped (markings.frag built with TM_DRAPE, for a host's ground): the pixel's ground is
// the host's surface around the point its centre's depth shows: its tangent plane there,
// bent along the screen's axes as the depths around it bend (surface.h sets drapePlane per
// pixel), and every ray of the pixel (its slices', its corners') meets that surface.
// Otherwise the ground is z = 0. A separate build, not a specialisation: the flat pass
// then reads no surface image at all.
#ifdef TM_DRAPE
const bool kDrape = true;
#else
const bool kDrape = false;
#endif
// Eye-relative: the points w with n.(w - o) = (bend.x u^2 + bend.y v^2) / 2, where o is
// the origin and (u, v) = (coordX.(w - o), coordY.(w - o)) are w's coordinates along the
// two screen axes' tangents (their dual basis in the tangent plane: the tangents are not
// perpendicular off the view's centre, and each bend was measured along its own). A plane
// where bend is zero.
struct GroundPlane {
    vec3 normal;  // unit, facing the eye
    float height; // of the eye above the tangent plane, along normal (> 0)
    vec3 origin;  // the point the pixel's centre sees
    vec3 coordX, coordY;
    vec2 bend;    // the surface's curvature along the tangents (> 0: bending towards the eye)
    vec3 beyond;  // the farthest of the neighbouring pixels' points, where farGround
    bool farGround;
};
GroundPlane drapePlane;

// How fast a ray nears the ground per unit of its parameter (-dir.z on z = 0; draped, the
// tangent plane's).
float rayDescent(vec3 dir) { return kDrape ? -dot(drapePlane.normal, dir) : -dir.z; }

struct GroundHit {
    bool hit;
    vec3 dir;    // unnormalised ray direction
    float t;     // ray parameter of the hit
    vec2 p0;     // scene-local hit point
    bool beyond; // draped: on the plane through the farthest neighbour (drapedHit)
};

// Draped: the ray's parameter where it meets the bent surface, the root of
// n.(t d - o) = sum bend (coord.(t d - o))^2 / 2 nearest the tangent plane's (or, for a
// ray that does not descend towards that plane, nearest the centre's point): the bent
// surface is a model of the ground near the pixel only, so of its two sheets the one the
// pixel sees. A ray that meets it nowhere ahead (beyond a crest's silhouette, or grazing a
// crest's far side) meets what the farthest neighbour sees: the plane parallel to the
// tangent plane through that neighbour's point (`beyond`); nothing where no neighbour has
// ground (the sky beyond a silhouette). Negative: no hit.
float drapedHit(vec3 d, float descent, out bool beyond) {
    vec2 alpha = vec2(dot(drapePlane.coordX, d), dot(drapePlane.coordY, d));
    vec2 beta = vec2(dot(drapePlane.coordX, drapePlane.origin), dot(drapePlane.coordY, drapePlane.origin));
    vec2 k = drapePlane.bend;
    float a = -0.5 * dot(k, alpha * alpha);
    float b = -descent + dot(k, alpha * beta);
    float c = drapePlane.height - 0.5 * dot(k, beta * beta);
    float near = descent > 0.0 ? drapePlane.height / descent : dot(drapePlane.origin, d) / dot(d, d);
    float disc = b * b - 4.0 * a * c;
    float t = -1.0;
    if (disc >= 0.0) {
        // The roots c / q and q / a, without cancellation.
        float q = -0.5 * (b + (b >= 0.0 ? sqrt(disc) : -sqrt(disc)));
        float t1 = q != 0.0 ? c / q : -1.0, t2 = a != 0.0 ? q / a : -1.0;
        t = t1 > 0.0 && (t2 <= 0.0 || abs(t1 - near) <= abs(t2 - near)) ? t1 : t2;
    }
    beyond = !(t > 0.0);
    if (beyond) t = drapePlane.farGround && descent > 0.0 ? -dot(drapePlane.normal, drapePlane.beyond) / descent : -1.0;
    return t;
}

GroundHit groundHit(FrameUniforms frame, vec2 fragCoord) {
    GroundHit h;
    h.dir = frame.rayBase.xyz + fragCoord.x * frame.rayDx.xyz + fragCoord.y * frame.rayDy.xyz;
    h.beyond = false;
    vec3 eye = frame.eye.xyz;
    if (kDrape) {
        h.t = drapedHit(h.dir, rayDescent(h.dir), h.beyond);
        h.hit = h.t > 0.0 && h.t * length(h.dir) < kMaxRange;
        if (!h.hit) h.t = 0.0;
    } else {
        h.hit = eye.z > 0.0 && -h.dir.z * kMaxRange > eye.z * length(h.dir);
        h.t = h.hit ? eye.z / -h.dir.z : 0.0;
    }
    h.p0 = eye.xy + h.dir.xy * h.t;
    return h;
}

// The pixel's square on the ground: the derivatives of the hit point along the
// framebuffer's x and y, from the ray itself (d p0 = t (dv - v dv.z / v.z)), not from
// neighbouring fragments. Draped, the square on the surface's tangent plane at the hit
// (d p = t (dv - v (n.dv) / (n.v)), n the bent surface's normal there, or the tangent
// plane's on the plane beyond and where the ray grazes the bent surface), mapped to x, y:
// the markings drape vertically.
void footprintAxes(FrameUniforms frame, GroundHit h, out vec2 jx, out vec2 jy) {
    vec3 dx = frame.rayDx.xyz, dy = frame.rayDy.xyz;
    if (kDrape) {
        vec3 w = h.t * h.dir - drapePlane.origin;
        vec3 n = drapePlane.normal - drapePlane.bend.x * dot(drapePlane.coordX, w) * drapePlane.coordX -
                 drapePlane.bend.y * dot(drapePlane.coordY, w) * drapePlane.coordY;
        float nv = dot(n, h.dir);
        if (h.beyond || abs(nv) <= 1e-6 * length(n) * length(h.dir)) {
            n = drapePlane.normal;
            nv = dot(n, h.dir);
        }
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
