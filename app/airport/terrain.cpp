#include "airport/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

TerrainHeights::TerrainHeights(const Scene& scene) {
    const double inf = std::numeric_limits<double>::infinity();
    lo_ = glm::dvec2(inf), hi_ = glm::dvec2(-inf);
    std::vector<GroundBox2> boxes;
    for (const GroundMesh& m : scene.ground) {
        if (!m.terrain) continue;
        for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            Triangle t{m.positions[m.indices[i]], m.positions[m.indices[i + 1]], m.positions[m.indices[i + 2]]};
            triangles_.push_back(t);
            boxes.push_back({glm::min(glm::dvec2(t.a), glm::min(glm::dvec2(t.b), glm::dvec2(t.c))),
                             glm::max(glm::dvec2(t.a), glm::max(glm::dvec2(t.b), glm::dvec2(t.c)))});
            lo_ = glm::min(lo_, boxes.back().lo), hi_ = glm::max(hi_, boxes.back().hi);
        }
    }
    grid_ = buildTriangleGrid(boxes, lo_, hi_);
}

std::optional<double> TerrainHeights::at(glm::dvec2 p) const {
    if (triangles_.empty() || !(p.x >= lo_.x && p.y >= lo_.y && p.x <= hi_.x && p.y <= hi_.y)) return std::nullopt;
    const size_t cell = grid_.index(grid_.column(p.x), grid_.row(p.y));
    std::optional<double> top;
    // A point on an edge two triangles share must not fall between them by rounding.
    const double slack = 1e-12;
    for (uint32_t k = grid_.start[cell]; k < grid_.start[cell + 1]; ++k) {
        const Triangle& t = triangles_[grid_.items[k]];
        // Barycentric coordinates of p in the triangle's ground projection.
        double det = (t.b.x - t.a.x) * (t.c.y - t.a.y) - (t.c.x - t.a.x) * (t.b.y - t.a.y);
        if (det == 0) continue;
        double u = ((p.x - t.a.x) * (t.c.y - t.a.y) - (t.c.x - t.a.x) * (p.y - t.a.y)) / det;
        double v = ((t.b.x - t.a.x) * (p.y - t.a.y) - (p.x - t.a.x) * (t.b.y - t.a.y)) / det;
        if (u < -slack || v < -slack || u + v > 1 + slack) continue;
        double z = t.a.z + u * (t.b.z - t.a.z) + v * (t.c.z - t.a.z);
        if (!top || z > *top) top = z;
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
