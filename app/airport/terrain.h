// Terrain meshes made from a height function: the ground surface markings drape onto
// (GroundMesh::terrain), for tests and for the built-in `--terrain hill`.
#pragma once
#include <functional>
#include <optional>

#include "scene/scene.h"

namespace tarmac {

// A grid of triangles over [lo, hi], `spacing` metres apart, at the heights `height` gives.
GroundMesh gridTerrain(glm::dvec2 lo, glm::dvec2 hi, double spacing, const std::function<double(glm::dvec2)>& height,
                       int material);

// The height of the scene's terrain over p (its highest terrain triangle there), or
// nothing where no terrain triangle lies over it.
std::optional<double> terrainHeightAt(const Scene& scene, glm::dvec2 p);

// The built-in terrain (`--terrain hill`): the default airport's ground raised into a
// round hill 40 m high (a Gaussian of 900 m), whose top the runway crosses, over 18 x 8 km
// around it at 40 m, in grass.
Scene hillTerrain();
double hillHeight(glm::dvec2 p);

} // namespace tarmac
