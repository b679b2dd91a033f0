// What the reference's rays meet when the scene's ground is a surface (glTF "terrain"):
// its triangles, and those of the other meshes, which stand on it and hide it (an
// aircraft, a building). Each ray is intersected exactly, in double, through a uniform
// grid over the meshes' ground extent. It shares nothing with the GPU's draping: the
// pass reads the rasterised depth, this traces the triangles.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tarmac {

class RaySurface {
public:
    // Every mesh of the scene: terrain ones are ground, the others hide it.
    explicit RaySurface(const Scene& scene);
    bool empty() const { return triangles_.empty(); }

    // The nearest triangle along eye + t v (t > 0). False when the ray meets none;
    // `ground` false when the nearest one is not terrain (the ray sees no ground).
    bool hit(const glm::dvec3& eye, const glm::dvec3& v, double& t, bool& ground) const;
    // The least and greatest n . p - c over every triangle listed in the grid cells that
    // the ground box [lo, hi] touches (a bound on the surface's offset from the plane
    // n . p = c over the box: a triangle's is extreme at a vertex); false where none is.
    bool offsets(glm::dvec2 lo, glm::dvec2 hi, const glm::dvec3& n, double c, double& low, double& high) const;
    // The terrain's lowest and highest points.
    double minHeight() const { return lo_.z; }
    double maxHeight() const { return hi_.z; }

private:
    struct Triangle {
        glm::dvec3 a, e1, e2;
        bool ground;
    };
    std::vector<Triangle> triangles_;
    glm::dvec3 lo_{0}, hi_{0};      // bounds of every triangle
    double cell_ = 1;               // grid cell size, metres
    int columns_ = 0, rows_ = 0;
    std::vector<uint32_t> start_;   // per cell, its first entry in items_ (columns * rows + 1)
    std::vector<uint32_t> items_;   // triangle indices, cell by cell
    std::vector<double> cellTop_;   // per cell, the highest point of its triangles: a ray above it passes
};

} // namespace tarmac
