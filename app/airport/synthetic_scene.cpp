#include "airport/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace tarmac {

Scene syntheticScene(size_t segments, double side, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> position(-0.5 * side, 0.5 * side), heading(0, 2 * M_PI), turn(-0.3, 0.3);
    Scene scene;
    scene.source = "<synthetic>";
    const int perPolyline = 10;
    size_t polylines = std::max<size_t>(1, segments / perPolyline);
    scene.markings.reserve(polylines);
    for (size_t i = 0; i < polylines; ++i) {
        Marking m;
        m.name = "polyline " + std::to_string(i);
        glm::dvec2 p(position(rng), position(rng));
        double a = heading(rng);
        for (int k = 0; k <= perPolyline; ++k) {
            m.points.push_back(p);
            a += turn(rng);
            p += kSyntheticSegmentLength * glm::dvec2(std::cos(a), std::sin(a));
        }
        m.width = 0.15;
        scene.markings.push_back(std::move(m));
    }
    scene.hasExtent = true;
    scene.extentMin = glm::dvec2(-0.5 * side - 60);
    scene.extentMax = glm::dvec2(0.5 * side + 60);
    return scene;
}

} // namespace tarmac
