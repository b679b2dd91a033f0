// glTF 2.0 (.gltf with embedded or external buffers, .glb) to a Scene, through tinygltf:
// parsed (gltf_model), walked node by node (gltf_nodes), every accessor read through the
// bounds-checked layer (gltf_accessors), styles and scene data from the extras
// (gltf_extras). A hostile file is refused with one line naming it, never read past a buffer.
#pragma once
#include <string>
#include <vector>

#include "scene/limits.h"
#include "scene/scene.h"

namespace tarmac {

// Throws InputError ("FILE: what is wrong"). Prints one warning line per kind of content
// that it skips.
Scene loadGltf(const std::string& path);
// The same from bytes in memory; `path` names it in messages, `baseDir` resolves external
// buffers and images.
Scene loadGltfFromMemory(const std::vector<unsigned char>& data, const std::string& path, const std::string& baseDir);

} // namespace tarmac
