#include "bench/views.h"

#include "camera/camera_path.h"

namespace tarmac {

std::vector<BenchView> benchViews(const Scene& scene) {
    std::vector<BenchView> views;
    bool runway = !scene.runways.empty();
    views.push_back({runway ? "touchdown" : "oblique", defaultCamera(scene)});
    if (runway) {
        const double fov = approachPath(scene).keys.front().camera.fovDeg;
        for (auto [name, metres] : {std::pair{"approach 8 km", 8000.0}, {"approach 3 km", 3000.0},
                                    {"approach 1 km", 1000.0}, {"approach 300 m", 300.0}})
            views.push_back({name, approachCameraAt(scene, metres, fov)});
        CameraPath taxi = taxiPath(scene);
        views.push_back({"taxi", evaluatePath(taxi, taxi.keys.front().time + 0.5 * taxi.duration())});
    }
    views.push_back({"top", topCamera(scene)});
    return views;
}

} // namespace tarmac
