// Scenes for render tests, described in code and written as glTF for the binary to load.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tarmac::test {

Scene straightScene();  // lines at several angles and widths, round caps, a hard corner
Scene curvedScene();    // a circle from eight points, an S-curve, a smoothed bend
Scene roundCapScene();  // short thick strokes: the caps dominate
Scene buttCapScene();   // bars cut flush, at several angles
Scene styledScene();    // dashes and parallel copies, straight and curved
// A concrete pad on grass, a marking across it, and a 6 m block standing on part of it.
Scene buildingScene();

// Issue 10's synthetic scenes: random smoothed polylines of 5 m segments (ten to a
// polyline, 15 cm wide), about `segments` of them in a square of `side` metres centred on
// the origin; the same seed gives the same scene. (The generator of the scaling runs.)
Scene syntheticScene(size_t segments, double side, unsigned seed = 1);

// A box of triangles (for raised geometry) and a flat quad.
GroundMesh boxMesh(glm::dvec3 lo, glm::dvec3 hi, int material);
GroundMesh quadMesh(glm::dvec2 lo, glm::dvec2 hi, int material);

// Writes the scene under the test output directory and returns the file's path.
std::string sceneFile(const std::string& name, const Scene& scene);

} // namespace tarmac::test
