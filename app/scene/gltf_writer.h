// A Scene written back as glTF 2.0 (embedded buffers; binary .glb when the path ends so): ground meshes as TRIANGLES with
// their base colour, one LINE_STRIP / LINE_LOOP primitive per marking with its style in
// extras, and the scene's background, extent, runways and taxi route in the scene's
// extras. Used by the default-airport generator and by tests that need scene files.
// Textures are not written.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tarmac {

// Throws InputError naming the file when it cannot be written.
void writeGltf(const std::string& path, const Scene& scene);

} // namespace tarmac
