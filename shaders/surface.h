// The host's ground under a pixel, for the draped pass (GLSL only, after ray.h): the point
// its depth shows at the pixel's centre, and the surface's tangent plane and bend there,
// from the depths around it. No screen derivatives: neighbours are read, and chosen,
// explicitly.

layout(set = 2, binding = kBindingSurfaceDepth) uniform sampler2D surfaceDepth;

// The eye-relative point the depth z shows through framebuffer pixel q (at the position
// in it where the host's depth was taken: its centre, or a resolve's sample 0); false
// where the host drew nothing there (its depth at infinity).
bool surfacePoint(FrameUniforms frame, ivec2 q, float z, out vec3 r) {
    vec2 f = vec2(q) + frame.surfaceSample;
    vec3 d = frame.rayBase.xyz + f.x * frame.rayDx.xyz + f.y * frame.rayDy.xyz;
    float s = frame.depthRow2.w / (z * dot(frame.depthRow3.xyz, d) - dot(frame.depthRow2.xyz, d));
    r = s * d;
    return z != frame.depthFar && s > 0.0 && !isinf(s);
}

bool inView(FrameUniforms frame, ivec2 q) {
    ivec2 lo = ivec2(frame.viewOrigin);
    return all(greaterThanEqual(q, lo)) && all(lessThan(q, lo + ivec2(frame.imageSize)));
}

// The surface along one screen axis at the pixel's centre r0: the parabola through r0 and
// the next two pixels' points r1, r2 on one side, fitted in their own plane (the chord to
// r1 and the offset of r2 from it), so its tangent and bend are the surface's whatever
// the perspective spacing of the points. On a parabolic cylinder seen at 8 km that left a
// pixel's far edge under 1 mm off, where the tangent plane alone put it up to 6.4 m short
// and a bend from the points' differences in screen position 5.6 m (METHOD.md). An offset
// within the depth's rounding (6e-8 of the distance per point) is no bend: across a far
// view's narrow axis the points are metres apart and their offset is all noise.
// `tangent` is a unit tangent in the direction of r1 - r0; `second` the parabola's second
// derivative along its chord (the curve's by arc length, but for the square of the
// chord's angle to the tangent), zero on a straight line.
void surfaceParabola(vec3 r0, vec3 r1, vec3 r2, out vec3 tangent, out vec3 second) {
    vec3 chord = r1 - r0;
    float u1 = length(chord);
    vec3 uhat = u1 > 0.0 ? chord / u1 : vec3(0.0);
    vec3 w = r2 - r0;
    float u2 = dot(w, uhat);
    vec3 off = w - u2 * uhat;
    float v2 = length(off), span = u2 * (u2 - u1);
    // v = a u + b u^2 through (u1, 0) and (u2, v2).
    float b = v2 > 4e-7 * length(r0) && abs(span) > 0.0 ? v2 / span : 0.0;
    vec3 vhat = b != 0.0 ? off / v2 : vec3(0.0);
    vec3 along = uhat - b * u1 * vhat;
    tangent = dot(along, along) > 0.0 ? normalize(along) : vec3(0.0);
    second = 2.0 * b * vhat;
}

// The surface's step from the centre along `step`, taken on the side that lies on the
// centre's surface. A plane's depth is affine in screen position under any perspective,
// so of the two sides the one whose next two depths continue the centre's in a straight
// line lies on its plane; across a depth edge (an aircraft's outline, a cliff's rim) the
// other side does, and bends by about as much as it steps. On the chosen side, the
// parabola through the centre and its next two points (above); with no second point there
// (the view's edge, a depth edge), the chord to the first. `beyond` is the farthest
// neighbour's point with ground (`farGround`). False when neither side has ground.
bool surfaceStep(FrameUniforms frame, ivec2 q, ivec2 step, float z0, vec3 r0, out vec3 along, out vec3 second,
                 inout vec3 beyond, inout bool farGround) {
    along = second = vec3(0.0);
    vec3 near[2];
    float bend[2], second2[2];
    bool ground[2], steady[2];
    for (int k = 0; k < 2; ++k) {
        int side = 2 * k - 1;
        ivec2 q1 = q + side * step, q2 = q + 2 * side * step;
        near[k] = r0;
        ground[k] = inView(frame, q1);
        bend[k] = 1e30;
        second2[k] = frame.depthFar;
        steady[k] = false;
        if (!ground[k]) continue;
        float z1 = texelFetch(surfaceDepth, q1, 0).r;
        ground[k] = surfacePoint(frame, q1, z1, near[k]) && near[k] != r0;
        if (!ground[k]) continue;
        if (!farGround || dot(near[k], near[k]) > dot(beyond, beyond)) {
            beyond = near[k];
            farGround = true;
        }
        // Without a second neighbour (the view's edge) the side is taken only if it is alone.
        if (!inView(frame, q2)) {
            bend[k] = 1e29;
            continue;
        }
        second2[k] = texelFetch(surfaceDepth, q2, 0).r;
        bend[k] = abs(2.0 * z1 - second2[k] - z0);
        // The floor: along a row of level ground an upright view's depth does not change.
        steady[k] = bend[k] <= 0.5 * max(abs(z1 - z0), 1e-6 * abs(z0));
    }
    if (!ground[0] && !ground[1]) return false;
    int k = ground[1] && (!ground[0] || bend[1] < bend[0]) ? 1 : 0;
    float side = float(2 * k - 1);
    along = side * normalize(near[k] - r0);
    // The second point only on the chosen side, and only where its depths do not jump.
    vec3 past;
    if (steady[k] && surfacePoint(frame, q + 2 * (2 * k - 1) * step, second2[k], past)) {
        surfaceParabola(r0, near[k], past, along, second);
        along *= side;
    }
    return true;
}

// Sets drapePlane to the surface at the pixel's centre: its tangent plane there and its
// bend along the screen's axes; false where the host drew no ground there.
bool drapeOnSurface(FrameUniforms frame, vec2 fragCoord) {
    ivec2 q = ivec2(floor(fragCoord));
    drapePlane.normal = vec3(0.0, 0.0, 1.0);
    drapePlane.height = 0.0; // no ray meets it: groundHit reports no hit
    drapePlane.origin = vec3(0.0);
    drapePlane.coordX = vec3(1.0, 0.0, 0.0);
    drapePlane.coordY = vec3(0.0, 1.0, 0.0);
    drapePlane.bend = vec2(0.0);
    drapePlane.beyond = vec3(0.0);
    drapePlane.farGround = false;
    float z0 = texelFetch(surfaceDepth, q, 0).r;
    vec3 r0;
    if (!surfacePoint(frame, q, z0, r0)) {
        // The one sample missed the ground but the pixel's others need not have (a horizon,
        // the terrain's edge; the stencil keeps the markings off those that did): the
        // surface is then the nearest neighbour's that has ground, below it first.
        if (frame.surfaceOneSample == 0u) return false;
        const ivec2 around[4] = ivec2[4](ivec2(0, 1), ivec2(0, -1), ivec2(1, 0), ivec2(-1, 0));
        bool found = false;
        for (int k = 0; k < 4 && !found; ++k) {
            ivec2 n = q + around[k];
            if (!inView(frame, n)) continue;
            z0 = texelFetch(surfaceDepth, n, 0).r;
            found = surfacePoint(frame, n, z0, r0);
            if (found) q = n;
        }
        if (!found) return false;
    }
    vec3 tx, ty, sx, sy, n = vec3(0.0, 0.0, 1.0);
    // A lone pixel of ground (both neighbours on either axis off it) keeps the level plane.
    bool bends = false;
    if (surfaceStep(frame, q, ivec2(1, 0), z0, r0, tx, sx, drapePlane.beyond, drapePlane.farGround) &&
        surfaceStep(frame, q, ivec2(0, 1), z0, r0, ty, sy, drapePlane.beyond, drapePlane.farGround)) {
        vec3 c = cross(tx, ty);
        if (dot(c, c) > 0.0) {
            n = normalize(c);
            bends = true;
        }
    }
    if (dot(n, r0) > 0.0) n = -n; // facing the eye
    drapePlane.normal = n;
    drapePlane.height = -dot(n, r0);
    drapePlane.origin = r0;
    if (bends) {
        // The dual basis of the tangents: coordX.tx = 1, coordX.ty = 0, and so on.
        vec3 cx = cross(ty, n), cy = cross(n, tx);
        drapePlane.coordX = cx / dot(cx, tx);
        drapePlane.coordY = cy / dot(cy, ty);
        // The bend along each tangent: the height over the tangent plane of the parabola's
        // second derivative.
        drapePlane.bend = vec2(dot(n, sx), dot(n, sy));
    }
    return drapePlane.height > 0.0;
}
