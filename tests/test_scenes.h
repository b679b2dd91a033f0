// Scenes for render tests, described in code and written as glTF for the binary to load.
#pragma once
#include <string>

#include "scene.h"

namespace tarmac::test {

Scene straightScene();  // lines at several angles and widths, round caps, a hard corner
Scene curvedScene();    // a circle from eight points, an S-curve, a smoothed bend
Scene roundCapScene();  // short thick strokes: the caps dominate
Scene buttCapScene();   // bars cut flush, at several angles
Scene styledScene();    // dashes and parallel copies, straight and curved

// Writes the scene under the test output directory and returns the file's path.
std::string sceneFile(const std::string& name, const Scene& scene);

} // namespace tarmac::test
