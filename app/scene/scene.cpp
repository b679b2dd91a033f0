#include "scene/scene.h"

#include <cmath>

namespace tarmac {

const char* capName(Cap cap) { return cap == Cap::Round ? "round" : "butt"; }

static bool finite(glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
static bool inRange(double v) { return std::abs(v) <= kMaxCoordinate; }

void sceneBounds(const Scene& scene, glm::dvec2& lo, glm::dvec2& hi) {
    if (scene.hasExtent) {
        lo = scene.extentMin, hi = scene.extentMax;
        return;
    }
    lo = glm::dvec2(1e300), hi = glm::dvec2(-1e300);
    for (const Marking& m : scene.markings)
        for (glm::dvec2 p : m.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    for (const GroundMesh& g : scene.ground)
        for (glm::dvec3 p : g.positions) lo = glm::min(lo, glm::dvec2(p)), hi = glm::max(hi, glm::dvec2(p));
    if (lo.x > hi.x) lo = hi = glm::dvec2(0);
}

void validateScene(const Scene& scene) {
    for (const GroundMesh& g : scene.ground) {
        for (glm::dvec3 p : g.positions)
        {
            if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
                throw InputError(scene.source + ": " + g.name + ": a position is not a finite number");
            if (!(inRange(p.x) && inRange(p.y) && inRange(p.z)))
                throw InputError(scene.source + ": " + g.name + ": a position is outside +-10000 km");
        }
        for (glm::vec2 uv : g.uvs)
            if (!(std::isfinite(uv.x) && std::isfinite(uv.y)))
                throw InputError(scene.source + ": " + g.name + ": a texture coordinate is not a finite number");
    }
    for (const Marking& m : scene.markings) {
        auto fail = [&](const std::string& what) {
            throw InputError(scene.source + ": " + m.name + ": " + what);
        };
        if (m.points.size() < 2) fail("a line needs at least two points");
        for (size_t i = 0; i < m.points.size(); ++i)
            if (!finite(m.points[i])) fail("point " + std::to_string(i) + " is not a finite number");
            else if (!inRange(m.points[i].x) || !inRange(m.points[i].y))
                fail("point " + std::to_string(i) + " is outside +-10000 km");
        for (size_t i = 0; i < m.normals.size(); ++i)
            if (!finite(m.normals[i])) fail("normal " + std::to_string(i) + " is not a finite number");
        if (!m.normals.empty() && m.normals.size() != m.points.size())
            fail("the number of normals differs from the number of points");
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(m.color[k])) fail("colour is not a finite number");
    }
}

} // namespace tarmac
