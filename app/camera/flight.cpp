#include "camera/flight.h"

#include <algorithm>
#include <cmath>

#include "scene/scene.h"

namespace tarmac {

namespace {

constexpr double kDegrees = 180 / M_PI;

void keepSane(Flight& f) {
    if (!(std::isfinite(f.eye.x) && std::isfinite(f.eye.y) && std::isfinite(f.eye.z) && std::isfinite(f.yawDeg) &&
          std::isfinite(f.pitchDeg)))
        setFlightCamera(f, f.presets[0]);
    f.eye.z = std::max(f.eye.z, (f.ground ? f.ground(glm::dvec2(f.eye)) : 0.0) + kEyeHeightFloor);
    f.pitchDeg = std::clamp(f.pitchDeg, -89.9, 89.9); // cameraBasis needs a horizon to level with
    f.yawDeg = std::remainder(f.yawDeg, 360.0);
    if (!std::isfinite(f.speed)) f.speed = kFlightSpeed;
    f.speed = std::clamp(f.speed, kMinFlightSpeed, kMaxFlightSpeed);
}

} // namespace

Flight createFlight(const Scene& scene, const std::optional<Camera>& start, const GroundHeight& ground) {
    Flight f;
    f.ground = ground;
    f.approach = approachPath(scene);
    for (Keyframe& k : f.approach.keys) liftCamera(k.camera, ground);
    f.presets[0] = defaultCamera(scene);
    liftCamera(f.presets[0], ground);
    f.presets[1] = f.approach.keys.size() > 3 ? f.approach.keys[3].camera : f.presets[0];
    f.presets[2] = topCamera(scene);
    liftCamera(f.presets[2], ground);
    setFlightCamera(f, start ? *start : f.presets[0]);
    keepSane(f);
    return f;
}

Camera flightCamera(const Flight& f) {
    double y = f.yawDeg / kDegrees, p = f.pitchDeg / kDegrees;
    glm::dvec3 dir{std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p)};
    return Camera{f.eye, f.eye + 100.0 * dir, f.fovDeg};
}

void setFlightCamera(Flight& f, const Camera& c) {
    glm::dvec3 d = glm::normalize(c.target - c.eye);
    f.eye = c.eye;
    f.yawDeg = std::atan2(d.y, d.x) * kDegrees;
    f.pitchDeg = std::asin(std::clamp(d.z, -1.0, 1.0)) * kDegrees;
    f.fovDeg = c.fovDeg;
}

void applyFlightCommand(Flight& f, FlightCommand command) {
    switch (command) {
    case FlightCommand::TouchdownView: setFlightCamera(f, f.presets[0]), f.playing = false; break;
    case FlightCommand::ApproachView: setFlightCamera(f, f.presets[1]), f.playing = false; break;
    case FlightCommand::TopView: setFlightCamera(f, f.presets[2]), f.playing = false; break;
    case FlightCommand::Reset: setFlightCamera(f, f.presets[0]), f.speed = kFlightSpeed, f.playing = false; break;
    case FlightCommand::TogglePlayback: f.playing = !f.playing, f.playTime = 0; break;
    case FlightCommand::Faster: f.speed *= 1.5; break;
    case FlightCommand::Slower: f.speed /= 1.5; break;
    }
    keepSane(f);
}

void dragLook(Flight& f, double dx, double dy) {
    f.yawDeg -= kDegreesPerPixel * dx;
    f.pitchDeg -= kDegreesPerPixel * dy;
    f.playing = false;
    keepSane(f);
}

void scrollSpeed(Flight& f, double clicks) {
    f.speed *= std::pow(1.25, clicks);
    keepSane(f);
}

void advanceFlight(Flight& f, const FlightKeys& keys, double dt) {
    if (f.playing) {
        f.playTime += dt;
        setFlightCamera(f, evaluatePath(f.approach, f.playTime, pathEyeFloor(f.ground)));
        if (f.playTime > f.approach.duration()) f.playing = false;
    } else {
        Camera c = flightCamera(f);
        glm::dvec3 forward = glm::normalize(c.target - c.eye);
        glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
        glm::dvec3 move(0);
        if (keys.forward) move += forward;
        if (keys.back) move -= forward;
        if (keys.right) move += right;
        if (keys.left) move -= right;
        if (keys.up) move.z += 1;
        if (keys.down) move.z -= 1;
        if (glm::length(move) > 0) {
            f.eye += glm::normalize(move) * f.speed * (keys.fast ? kFastFactor : 1.0) * dt;
            f.playing = false;
        }
    }
    keepSane(f);
}

Camera scriptedCamera(const std::optional<CameraPath>& path, const Camera& fixed, int frame, int frames,
                      const GroundHeight& ground) {
    if (!path) return fixed;
    double t = frames > 1 ? double(frame) / (frames - 1) : 1.0;
    return evaluatePath(*path, path->keys.front().time + t * path->duration(), pathEyeFloor(ground));
}

} // namespace tarmac
