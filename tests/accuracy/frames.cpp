#include "accuracy/frames.h"

#include <cmath>
#include <cstdio>

namespace tarmac::accuracy {

namespace {

// The touchdown point of approachPath: aiming point (300 m) plus 150 m for a 3 km runway.
constexpr double kTouchdown = 450;

std::string metres(const char* what, double m) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s %.0f m", what, m);
    return buf;
}

} // namespace

std::vector<Shot> approachShots(const Scene& scene, int count, double fovDeg) {
    std::vector<Shot> shots;
    const double farthest = 10000 + kTouchdown, nearest = 20; // metres to the touchdown point
    for (int i = 0; i < count; ++i) {
        double f = count > 1 ? double(i) / (count - 1) : 0.0;
        double toTouchdown = farthest * std::pow(nearest / farthest, f);
        double before = toTouchdown - kTouchdown;
        shots.push_back({metres("approach", before), approachCameraAt(scene, before, fovDeg)});
    }
    return shots;
}

std::vector<Shot> taxiShots(const Scene& scene, int count, double fovDeg) {
    CameraPath path = taxiPath(scene);
    std::vector<Shot> shots;
    for (int i = 0; i < count; ++i) {
        double t = path.keys.front().time + path.duration() * (i + 0.5) / count;
        Camera c = evaluatePath(path, t);
        if (fovDeg > 0) c.fovDeg = fovDeg;
        shots.push_back({"taxi " + std::to_string(i + 1) + "/" + std::to_string(count), c});
    }
    return shots;
}

std::vector<Shot> flickerShots(const Scene& scene, double beforeThreshold, int frames, double step, double fovDeg) {
    std::vector<Shot> shots;
    for (int i = 0; i < frames; ++i)
        shots.push_back({metres("flicker", beforeThreshold) + " #" + std::to_string(i),
                         approachCameraAt(scene, beforeThreshold - step * i, fovDeg)});
    return shots;
}

} // namespace tarmac::accuracy
