// The host's ground under a pixel, for the draped pass (GLSL only, after ray.h): the point
// its depth shows at the pixel's centre, and the surface's normal there, from the depths
// around it. No screen derivatives: neighbours are read, and chosen, explicitly.

layout(set = 2, binding = kBindingSurfaceDepth) uniform sampler2D surfaceDepth;

// The eye-relative point the depth z shows through framebuffer pixel q's centre; false
// where the host drew nothing there (its depth at infinity).
bool surfacePoint(FrameUniforms frame, ivec2 q, float z, out vec3 r) {
    vec3 d = frame.rayBase.xyz + (float(q.x) + 0.5) * frame.rayDx.xyz + (float(q.y) + 0.5) * frame.rayDy.xyz;
    float s = frame.depthRow2.w / (z * dot(frame.depthRow3.xyz, d) - dot(frame.depthRow2.xyz, d));
    r = s * d;
    return z != frame.depthFar && s > 0.0 && !isinf(s);
}

bool inView(FrameUniforms frame, ivec2 q) {
    ivec2 lo = ivec2(frame.viewOrigin);
    return all(greaterThanEqual(q, lo)) && all(lessThan(q, lo + ivec2(frame.imageSize)));
}

// The surface's step from the centre to the next pixel along `step`, taken on the side
// that lies on the centre's surface. A plane's depth is affine in screen position under
// any perspective, so of the two sides the one whose next two depths continue the
// centre's in a straight line lies on its plane; across a depth edge (an aircraft's
// outline, a cliff's rim) the other side does. False when neither side has ground.
bool surfaceStep(FrameUniforms frame, ivec2 q, ivec2 step, float z0, vec3 r0, out vec3 along) {
    float best = 1e30;
    bool found = false;
    for (int side = -1; side <= 1; side += 2) {
        ivec2 q1 = q + side * step, q2 = q + 2 * side * step;
        if (!inView(frame, q1)) continue;
        float z1 = texelFetch(surfaceDepth, q1, 0).r;
        vec3 r1;
        if (!surfacePoint(frame, q1, z1, r1)) continue;
        // Without a second neighbour (the view's edge) the side is taken only if it is alone.
        float bend = inView(frame, q2) ? abs(2.0 * z1 - texelFetch(surfaceDepth, q2, 0).r - z0) : 1e29;
        if (bend < best) {
            best = bend;
            along = float(side) * (r1 - r0);
            found = true;
        }
    }
    return found;
}

// Sets drapePlane to the tangent plane of the surface at the pixel's centre; false where
// the host drew no ground there.
bool drapeOnSurface(FrameUniforms frame, vec2 fragCoord) {
    ivec2 q = ivec2(floor(fragCoord));
    drapePlane.normal = vec3(0.0, 0.0, 1.0);
    drapePlane.height = 0.0; // no ray meets it: groundHit reports no hit
    float z0 = texelFetch(surfaceDepth, q, 0).r;
    vec3 r0;
    if (!surfacePoint(frame, q, z0, r0)) return false;
    vec3 tx, ty, n = vec3(0.0, 0.0, 1.0);
    // A lone pixel of ground (both neighbours on either axis off it) keeps the level plane.
    if (surfaceStep(frame, q, ivec2(1, 0), z0, r0, tx) && surfaceStep(frame, q, ivec2(0, 1), z0, r0, ty)) {
        vec3 c = cross(tx, ty);
        if (dot(c, c) > 0.0) n = normalize(c);
    }
    if (dot(n, r0) > 0.0) n = -n; // facing the eye
    drapePlane.normal = n;
    drapePlane.height = -dot(n, r0);
    return drapePlane.height > 0.0;
}
