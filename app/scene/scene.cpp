#include "scene/scene.h"

#include <cmath>

namespace tarmac {

const char* capName(Cap cap) { return cap == Cap::Round ? "round" : "butt"; }

bool hasTerrain(const Scene& scene) {
    for (const GroundMesh& g : scene.ground)
        if (g.terrain) return true;
    return false;
}

static bool finite(glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
static bool inRange(double v) { return std::abs(v) <= kMaxCoordinate; }

// Points of a closed ring that differ from the one before (the last compared with the first).
static size_t distinctCount(const std::vector<glm::dvec2>& pts) {
    size_t n = 0;
    for (size_t i = 0; i < pts.size(); ++i) n += pts[i] != pts[(i + pts.size() - 1) % pts.size()] ? 1 : 0;
    return n;
}

void sceneBounds(const Scene& scene, glm::dvec2& lo, glm::dvec2& hi) {
    if (scene.hasExtent) {
        lo = scene.extentMin, hi = scene.extentMax;
        return;
    }
    lo = glm::dvec2(1e300), hi = glm::dvec2(-1e300);
    for (const Marking& m : scene.markings)
        for (glm::dvec2 p : m.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    for (const Region& r : scene.regions)
        for (const Ring& ring : r.rings)
            for (glm::dvec2 p : ring.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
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
    for (const Region& r : scene.regions) {
        auto fail = [&](const std::string& what) { throw InputError(scene.source + ": " + r.name + ": " + what); };
        if (r.rings.empty()) fail("a filled region needs at least one ring");
        for (size_t k = 0; k < r.rings.size(); ++k) {
            const Ring& ring = r.rings[k];
            const std::string which = "ring " + std::to_string(k) + " ";
            if (distinctCount(ring.points) < 3) fail(which + "needs at least three distinct points");
            for (size_t i = 0; i < ring.points.size(); ++i)
                if (!finite(ring.points[i])) fail(which + "point " + std::to_string(i) + " is not a finite number");
                else if (!inRange(ring.points[i].x) || !inRange(ring.points[i].y))
                    fail(which + "point " + std::to_string(i) + " is outside +-10000 km");
            if (!ring.normals.empty() && ring.normals.size() != ring.points.size())
                fail(which + "has a different number of normals than points");
            for (glm::dvec2 n : ring.normals)
                if (!finite(n)) fail(which + "has a normal that is not a finite number");
            if (ring.leaving.size() != ring.arriving.size() || (!ring.leaving.empty() && ring.leaving.size() != ring.points.size()))
                fail(which + "needs one leaving and one arriving tangent per point, or none");
            for (size_t i = 0; i < ring.leaving.size(); ++i)
                if (!finite(ring.leaving[i]) || !finite(ring.arriving[i]) || glm::length(ring.leaving[i]) < 0.5 ||
                    glm::length(ring.arriving[i]) < 0.5)
                    fail(which + "tangent " + std::to_string(i) + " is not a finite unit vector");
        }
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(r.color[k])) fail("colour is not a finite number");
    }
}

} // namespace tarmac
