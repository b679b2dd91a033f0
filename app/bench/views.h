// The views `tarmac bench` measures: what a pilot sees from touchdown, along the approach
// at 8 km, 3 km, 1 km and 300 m, while taxiing, and the whole airport from above.
#pragma once
#include <string>
#include <vector>

#include "camera/camera.h"
#include "scene/scene.h"

namespace tarmac {

struct BenchView {
    std::string name; // "touchdown", "approach 8 km", "taxi", "top"
    Camera camera;
};

// The approach and taxi views need a runway (glTF scene extras, apt.dat, the built-in
// airport); a scene without one gets its default oblique view and the view from above.
std::vector<BenchView> benchViews(const Scene& scene);

} // namespace tarmac
