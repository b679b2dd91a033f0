// Pinhole camera of METHOD.md: eye, target, vertical field of view, up = +Z, square
// pixels, pixel (i, j) covering [i, i+1] x [j, j+1] with row 0 at the top.
#pragma once
#include <glm/glm.hpp>

namespace tarmac {

struct Scene;

struct Camera {
    glm::dvec3 eye{0, -30, 10};
    glm::dvec3 target{0, 0, 0};
    double fovDeg = 45;
};

struct CameraBasis {
    glm::dvec3 forward, right, up; // orthonormal; up has a non-negative z
    double tanHalfFov;
};

// Looking straight down or up has no horizon to level with: +Y is then screen-up
// (north up on a map view).
CameraBasis cameraBasis(const Camera& cam);

// Unnormalised direction of the ray through the continuous pixel position (px, py).
glm::dvec3 pixelRay(const CameraBasis& b, int width, int height, double px, double py);

// Throws InputError when the camera is unusable (non-finite, eye on target, bad fov).
void validateCamera(const Camera& cam);

// The touchdown view of the scene's first runway, else an oblique view of its markings
// from the south-west.
Camera defaultCamera(const Scene& s);

// Straight down over the middle of the scene, high enough to see all of it.
Camera topCamera(const Scene& s);

} // namespace tarmac
