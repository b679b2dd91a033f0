#include "airport/terrain.h"

#include <cmath>

namespace tarmac {

GroundMesh gridTerrain(glm::dvec2 lo, glm::dvec2 hi, double spacing, const std::function<double(glm::dvec2)>& height,
                       int material) {
    GroundMesh m;
    m.name = "terrain";
    m.terrain = true;
    m.material = material;
    const int nx = int(std::lround((hi.x - lo.x) / spacing)) + 1, ny = int(std::lround((hi.y - lo.y) / spacing)) + 1;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            glm::dvec2 p = lo + glm::dvec2(i, j) * spacing;
            m.positions.emplace_back(p, height(p));
        }
    for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            uint32_t a = uint32_t(j * nx + i), b = a + 1, c = a + uint32_t(nx), d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    return m;
}

std::optional<double> terrainHeightAt(const Scene& scene, glm::dvec2 p) {
    std::optional<double> top;
    for (const GroundMesh& m : scene.ground) {
        if (!m.terrain) continue;
        for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            const glm::dvec3 &a = m.positions[m.indices[i]], &b = m.positions[m.indices[i + 1]], &c = m.positions[m.indices[i + 2]];
            // Barycentric coordinates of p in the triangle's ground projection.
            double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
            if (det == 0) continue;
            double u = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
            double v = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
            if (u < 0 || v < 0 || u + v > 1) continue;
            double z = a.z + u * (b.z - a.z) + v * (c.z - a.z);
            if (!top || z > *top) top = z;
        }
    }
    return top;
}

double hillHeight(glm::dvec2 p) { return 40 * std::exp(-glm::dot(p, p) / (2 * 900.0 * 900.0)); }

Scene hillTerrain() {
    Scene s;
    s.source = "<hill>";
    s.materials.push_back({{0.05f, 0.09f, 0.04f, 1}, -1});
    s.ground.push_back(gridTerrain({-12000, -4000}, {6000, 4000}, 40, hillHeight, 0));
    return s;
}

} // namespace tarmac
