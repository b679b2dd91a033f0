// What the reference's rays meet when the scene's ground is a surface (glTF "terrain"):
// its triangles, and those of the other meshes, which stand on it and hide it (an
// aircraft, a building). Each ray is intersected exactly, in double, through a uniform
// grid over the meshes' ground extent. It shares nothing with the GPU's draping: the
// pass reads the rasterised depth, this traces the triangles.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "scene/triangle_grid.h"

namespace tarmac {

// The ground as a function, to measure what a terrain mesh itself costs against the
// surface it was made from: z = height(x, y), its gradient at most maxSlope long, and
// within meshTolerance (vertically) of the scene's terrain triangles. The triangles then
// only guide the trace: raised by the tolerance they lie over the surface, so a ray meets
// them first and the surface within a few steps after.
struct HeightField {
    std::function<double(glm::dvec2)> height;
    double maxSlope = 0;
    double meshTolerance = 0;
};

class RaySurface {
public:
    // Every mesh of the scene: terrain ones are ground, the others hide it. With `field`,
    // the ground is that function instead of the terrain triangles (which must lie within
    // its tolerance: a ray that finds them farther throws std::logic_error).
    explicit RaySurface(const Scene& scene, const HeightField* field = nullptr);
    bool empty() const { return triangles_.empty() && !guide_; }

    // The nearest triangle along eye + t v (t > 0). False when the ray meets none;
    // `ground` false when the nearest one is not terrain (the ray sees no ground).
    bool hit(const glm::dvec3& eye, const glm::dvec3& v, double& t, bool& ground) const;
    // The least and greatest n . p - c over every triangle listed in the grid cells that
    // the ground box [lo, hi] touches (a bound on the surface's offset from the plane
    // n . p = c over the box: a triangle's is extreme at a vertex); false where none is.
    bool offsets(glm::dvec2 lo, glm::dvec2 hi, const glm::dvec3& n, double c, double& low, double& high) const;

private:
    struct Triangle {
        glm::dvec3 a, e1, e2;
        bool ground;
    };
    explicit RaySurface(std::vector<Triangle> triangles);
    void build();
    bool trace(const glm::dvec3& eye, const glm::dvec3& v, double& t, bool& ground) const;
    bool triangleOffsets(glm::dvec2 lo, glm::dvec2 hi, const glm::dvec3& n, double c, double& low, double& high) const;
    bool fieldHit(const glm::dvec3& eye, const glm::dvec3& v, double& t) const;

    HeightField field_;
    std::unique_ptr<RaySurface> guide_; // with a field: its terrain triangles, raised by the tolerance
    std::vector<Triangle> triangles_;
    glm::dvec3 lo_{0}, hi_{0};      // bounds of every triangle
    TriangleGrid grid_;
    std::vector<double> cellTop_;   // per cell, the highest point of its triangles: a ray above it passes
};

} // namespace tarmac
