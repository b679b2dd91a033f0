#include "camera.h"

#include <cmath>

#include "scene.h"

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

} // namespace tarmac
