// The cameras the accuracy harness and the far-field tests measure: frames along the
// built-in approach (10 km to touchdown) and taxi paths, and short slow moves for flicker.
#pragma once
#include <string>
#include <vector>

#include "camera/camera_path.h"

namespace tarmac::accuracy {

struct Shot {
    std::string name; // "approach 8000 m", "taxi 3/8", "flicker 1000 m #2"
    Camera camera;
};

// `count` frames from 10 km before the threshold to just before touchdown, evenly spaced
// in the logarithm of the distance to the touchdown point, so that every distance band
// gets frames (an even spacing in time would spend them all far away).
std::vector<Shot> approachShots(const Scene& scene, int count, double fovDeg);

// `count` frames evenly spaced in time along the taxi path; fovDeg <= 0 keeps the path's
// own (50 degrees: a 4 m eye sees the ground from about 7 m on).
std::vector<Shot> taxiShots(const Scene& scene, int count, double fovDeg);

// `frames` approach cameras starting `beforeThreshold` metres out, each `step` metres
// further along the path than the last.
std::vector<Shot> flickerShots(const Scene& scene, double beforeThreshold, int frames, double step, double fovDeg);

} // namespace tarmac::accuracy
