// Camera paths: timed keyframes (eye, target, fov) interpolated C1-smoothly, the built-in
// `approach` and `taxi` paths defined against the scene, and a small text file format.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "scene/scene.h"

namespace tarmac {

struct Keyframe {
    double time; // seconds from the start
    Camera camera;
};

struct CameraPath {
    std::string name;
    std::vector<Keyframe> keys; // strictly increasing times
    double duration() const { return keys.empty() ? 0 : keys.back().time - keys.front().time; }
};

// The eye never comes closer to the ground than this on a path (metres).
constexpr double kEyeHeightFloor = 0.5;

// Cubic Hermite interpolation with tangents from the neighbouring keyframes (one-sided at
// the ends): C1 in time, exact at every keyframe, eye height clamped to `eyeFloor` (over
// terrain, whose ground is not z = 0, the caller passes -infinity: the keys say where).
// Times outside the path hold its ends.
Camera evaluatePath(const CameraPath& path, double time, double eyeFloor = kEyeHeightFloor);

// The height of the ground under a point, over terrain (airport/terrain.h's heights); null
// where the ground is z = 0.
using GroundHeight = std::function<double(glm::dvec2)>;
// A camera placed over z = 0 (a scene's default, the approach and taxi paths), placed over
// `ground`: its eye keeps its height above the ground under it, and its target sits as
// high over the ground under that.
void liftCamera(Camera& c, const GroundHeight& ground);
// evaluatePath's eye floor for a path over `ground`: over terrain its keys say where the
// eye is (-infinity), else kEyeHeightFloor.
double pathEyeFloor(const GroundHeight& ground);

// `approach`: a 3 degree glide slope from 10 km to the aiming point, flare, touchdown and
// rollout to taxi speed on the scene's first runway (else along the long axis of its
// bounds). `taxi`: the scene's taxi route (else across its bounds) at taxi speed.
CameraPath approachPath(const Scene& scene);
CameraPath taxiPath(const Scene& scene);
// The approach path's camera where the eye is `beforeThreshold` metres before the first
// runway's threshold (negative: past it), with the field of view replaced.
Camera approachCameraAt(const Scene& scene, double beforeThreshold, double fovDeg);

// NAME (approach, taxi) or a path file. Throws InputError for an unknown name or a bad file.
CameraPath pathByName(const std::string& nameOrFile, const Scene& scene);

// Path file: one keyframe per line, `TIME EX,EY,EZ TX,TY,TZ [FOV]`, times increasing;
// blank lines and lines starting with '#' are ignored.
CameraPath readPathFile(const std::string& path);
void writePathFile(const std::string& path, const CameraPath& p);

} // namespace tarmac
