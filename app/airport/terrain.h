// Terrain meshes made from a height function: the ground surface markings drape onto
// (GroundMesh::terrain), for tests and for the built-in `--terrain hill`.
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "scene/scene.h"
#include "scene/triangle_grid.h"

namespace tarmac {

// A grid of triangles over [lo, hi], `spacing` metres apart, at the heights `height` gives.
GroundMesh gridTerrain(glm::dvec2 lo, glm::dvec2 hi, double spacing, const std::function<double(glm::dvec2)>& height,
                       int material);

// The height of a scene's terrain over a point: its highest terrain triangle there, or
// nothing where none lies over it. A uniform grid of the triangles' ground boxes (about two
// triangles a cell), so a query reads a few triangles: the viewer asks once a frame.
class TerrainHeights {
public:
    explicit TerrainHeights(const Scene& scene);
    bool empty() const { return triangles_.empty(); }
    std::optional<double> at(glm::dvec2 p) const;

private:
    struct Triangle {
        glm::dvec3 a, b, c;
    };
    std::vector<Triangle> triangles_;
    glm::dvec2 lo_{0}, hi_{0};
    TriangleGrid grid_;
};

// The built-in terrain (`--terrain hill`): the default airport's ground raised into a
// round hill 40 m high (a Gaussian of 900 m), whose top the runway crosses, over 18 x 8 km
// around it at 40 m, in grass.
Scene hillTerrain();
double hillHeight(glm::dvec2 p);

} // namespace tarmac
