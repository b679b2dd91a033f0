#include "camera/camera.h"

#include <algorithm>
#include <cmath>

#include "scene/scene.h"

namespace tarmac {

CameraBasis cameraBasis(const Camera& cam) {
    CameraBasis b{};
    b.forward = glm::normalize(cam.target - cam.eye);
    glm::dvec3 side = glm::cross(b.forward, glm::dvec3(0, 0, 1));
    if (glm::length(side) < 1e-9) side = glm::cross(b.forward, glm::dvec3(0, 1, 0)) * (b.forward.z < 0 ? 1.0 : -1.0);
    b.right = glm::normalize(side);
    b.up = glm::cross(b.right, b.forward);
    b.tanHalfFov = std::tan(0.5 * cam.fovDeg * M_PI / 180.0);
    return b;
}

glm::dvec3 pixelRay(const CameraBasis& b, int width, int height, double px, double py) {
    double step = 2.0 * b.tanHalfFov / height;
    return b.forward + (px - 0.5 * width) * step * b.right - (py - 0.5 * height) * step * b.up;
}

void validateCamera(const Camera& cam) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(cam.eye[i]) || !std::isfinite(cam.target[i]))
            throw InputError("camera: --eye and --target must be finite numbers");
    if (glm::length(cam.target - cam.eye) < 1e-6) throw InputError("camera: --eye and --target are the same point");
    if (!(cam.fovDeg >= 0.01 && cam.fovDeg <= 179)) throw InputError("camera: --fov must be between 0.01 and 179 degrees");
}

Camera defaultCamera(const Scene& s) {
    Camera cam;
    if (!s.runways.empty()) {
        // A scene that says where its runway is: the touchdown view of its first end.
        const Runway& r = s.runways[0];
        glm::dvec2 d = glm::normalize(r.threshold2 - r.threshold1);
        cam.eye = glm::dvec3(r.threshold1 + d * 200.0 - glm::dvec2(-d.y, d.x) * 4.0, 3);
        cam.target = glm::dvec3(r.threshold1 + d * 500.0, 0.5);
        return cam;
    }
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const Marking& m : s.markings)
        for (glm::dvec2 p : m.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (lo.x > hi.x) return cam;
    glm::dvec2 centre = 0.5 * (lo + hi);
    double extent = std::max(10.0, glm::length(hi - lo));
    cam.target = glm::dvec3(centre, 0);
    cam.eye = glm::dvec3(centre + glm::dvec2(-0.45, -0.6) * extent, 0.35 * extent);
    return cam;
}

Camera topCamera(const Scene& s) {
    glm::dvec2 lo, hi;
    sceneBounds(s, lo, hi);
    glm::dvec2 mid = 0.5 * (lo + hi);
    double height = std::max(50.0, 0.6 * std::max(hi.x - lo.x, hi.y - lo.y)); // the whole scene in a 45 degree view
    return Camera{glm::dvec3(mid, height), glm::dvec3(mid, 0), 45};
}

} // namespace tarmac
