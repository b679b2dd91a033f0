// A Scene written back as glTF 2.0 (embedded buffers): one LINE_STRIP / LINE_LOOP
// primitive per marking with its style in extras. Used by the default-airport generator
// and by tests that need scene files.
#pragma once
#include <string>

#include "scene.h"

namespace tarmac {

// Throws InputError naming the file when it cannot be written.
void writeGltf(const std::string& path, const Scene& scene);

} // namespace tarmac
