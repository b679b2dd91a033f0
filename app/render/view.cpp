#include "render/view.h"

#include <cmath>

#include "scene/scene.h"

namespace tarmac {

namespace {

glm::dvec3 row3(const glm::dmat4& m, int i) { return {m[0][i], m[1][i], m[2][i]}; }
double rowW(const glm::dmat4& m, int i) { return m[3][i]; }

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Depth of the eye-space point at distance d along -Z.
double depthAt(const glm::dmat4& p, double d) {
    glm::dvec4 clip = p * glm::dvec4(0, 0, -d, 1);
    return clip.z / clip.w;
}

} // namespace

ViewSetup viewSetup(const Renderer& r, const ViewMatrices& v, uint32_t outputKind, uint32_t variant, bool paintSky) {
    if (!finite(v.view) || !finite(v.projection)) throw InputError("view: the view or projection matrix is not finite");
    if (v.viewport.extent.width == 0 || v.viewport.extent.height == 0) throw InputError("view: the viewport is empty");
    const glm::dmat4& P = v.projection;
    // A perspective projection puts the eye at the origin: clip x, y and w vanish there.
    if (rowW(P, 0) != 0 || rowW(P, 1) != 0 || rowW(P, 3) != 0)
        throw InputError("view: the projection is not a perspective one with its eye at the origin (orthographic?)");
    // The pixel at NDC (nx, ny) sees the eye-space points where clip x - nx w and
    // clip y - ny w vanish: two planes through the eye, whose line is the ray
    // a x b - nx (c x b) - ny (a x c) (c x c = 0 makes it linear in nx, ny).
    glm::dvec3 a = row3(P, 0), b = row3(P, 1), c = row3(P, 3);
    glm::dvec3 A = glm::cross(a, b), X = glm::cross(c, b), Y = glm::cross(a, c);
    double facing = glm::dot(A, c); // w along the ray, the same sign for every pixel
    if (!(std::abs(facing) > 0)) throw InputError("view: the projection is degenerate");
    if (facing < 0) A = -A, X = -X, Y = -Y;

    glm::dmat3 toEye(v.view);
    double det = glm::determinant(toEye);
    if (!(std::abs(det) > 1e-12)) throw InputError("view: the view matrix is singular");
    glm::dmat3 toWorld = glm::inverse(toEye);
    glm::dvec3 eyeWorld = -(toWorld * glm::dvec3(v.view[3]));
    A = toWorld * A, X = toWorld * X, Y = toWorld * Y;

    // Framebuffer position f: nx = 2 (f.x - x0) / w - 1, ny = 2 (f.y - y0) / h - 1.
    const double x0 = v.viewport.offset.x, y0 = v.viewport.offset.y;
    const double w = v.viewport.extent.width, h = v.viewport.extent.height;
    glm::dvec3 dx = -2.0 / w * X, dy = -2.0 / h * Y;
    glm::dvec3 base = A + X * (1 + 2 * x0 / w) + Y * (1 + 2 * y0 / h);
    glm::dvec3 centre = base + dx * (x0 + 0.5 * w) + dy * (y0 + 0.5 * h);
    double scale = 1.0 / glm::length(centre); // unit length at the viewport's centre

    ViewSetup out;
    gpu::FrameUniforms& u = out.uniforms;
    u = r.sceneUniforms;
    glm::dvec3 eyeLocal = eyeWorld - glm::dvec3(r.localOrigin, 0);
    u.eye = glm::vec4(glm::vec3(eyeLocal), 0);
    u.rayBase = glm::vec4(glm::vec3(base * scale), 0);
    u.rayDx = glm::vec4(glm::vec3(dx * scale), 0);
    u.rayDy = glm::vec4(glm::vec3(dy * scale), 0);
    // Scene-local points relative to the eye in double, then to clip: P [R | -R eye].
    glm::dmat4 eyeFromLocal(toEye);
    eyeFromLocal[3] = glm::dvec4(-(toEye * eyeLocal), 1);
    u.clipFromLocal = glm::mat4(P * eyeFromLocal);
    // The projection's depth and w rows on scene-local directions: the draped pass finds
    // where a depth lies along a pixel's ray from them (layout.h).
    u.depthRow2 = glm::vec4(glm::vec3(glm::transpose(toEye) * row3(P, 2)), float(P[3][2]));
    u.depthRow3 = glm::vec4(glm::vec3(glm::transpose(toEye) * row3(P, 3)), 0);
    u.surfaceSample = glm::vec2(0.5f); // the pixel's centre, unless the host's depth says otherwise
    u.imageSize = glm::uvec2(v.viewport.extent.width, v.viewport.extent.height);
    u.outputKind = outputKind;
    u.variant = variant;
    u.paintSky = paintSky ? 1u : 0u;
    u.viewOrigin = glm::vec2(float(v.viewport.offset.x), float(v.viewport.offset.y));
    u.tilesListed = 1u; // asked for: writeView lists the tiles where it can
    out.reversedDepth = depthAt(P, 2.0) < depthAt(P, 1.0);
    // Depth at infinity: the limit of clip z / w along the axis.
    double far = row3(P, 3).z != 0 ? row3(P, 2).z / row3(P, 3).z : (out.reversedDepth ? 0.0 : 1.0);
    u.depthFar = float(std::clamp(far, 0.0, 1.0));
    return out;
}

glm::dmat4 lookAtView(const Camera& cam) {
    CameraBasis b = cameraBasis(cam);
    glm::dmat4 m(1.0);
    const glm::dvec3 rows[3] = {b.right, b.up, -b.forward};
    for (int i = 0; i < 3; ++i) {
        for (int c = 0; c < 3; ++c) m[c][i] = rows[i][c];
        m[3][i] = -glm::dot(rows[i], cam.eye);
    }
    return m;
}

glm::dmat4 frustumProjection(double l, double r, double b, double t, double near, bool reversedDepth) {
    glm::dmat4 p(0.0);
    // x: (x / -z - (r + l) / 2) 2 / (r - l); y flipped for Vulkan's downward clip y.
    p[0][0] = 2 / (r - l);
    p[2][0] = (r + l) / (r - l);
    p[1][1] = -2 / (t - b);
    p[2][1] = -(t + b) / (t - b);
    p[2][3] = -1; // w = -z, the distance along the axis
    if (reversedDepth) {
        p[3][2] = near; // depth = near / distance: 1 at the near plane, 0 at infinity
    } else {
        p[2][2] = -1;    // depth = 1 - near / distance: 0 at the near plane, 1 at infinity
        p[3][2] = -near;
    }
    return p;
}

ViewMatrices cameraView(const Camera& cam, VkExtent2D extent, bool reversedDepth) {
    ViewMatrices v;
    v.view = lookAtView(cam);
    double t = std::tan(glm::radians(cam.fovDeg) / 2), aspect = double(extent.width) / extent.height;
    v.projection = frustumProjection(-t * aspect, t * aspect, -t, t, kNearPlane, reversedDepth);
    v.viewport = {{0, 0}, extent};
    return v;
}

} // namespace tarmac
