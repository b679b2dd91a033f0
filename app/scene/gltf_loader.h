// glTF 2.0 (.gltf with embedded or external buffers, .glb) to a Scene, through tinygltf.
// Every index and byte range is checked here before it is read: a hostile file is refused
// with one line naming it, never read past a buffer.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tarmac {

// Limits on what one scene may hold (stated in --help).
constexpr size_t kMaxFileBytes = 256u << 20;
constexpr size_t kMaxScenePoints = 4u << 20;

// Throws InputError ("FILE: what is wrong"). Prints one warning line per kind of content
// that it skips.
Scene loadGltf(const std::string& path);
// The same from bytes in memory; `path` names it in messages, `baseDir` resolves external
// buffers and images.
Scene loadGltfFromMemory(const std::vector<unsigned char>& data, const std::string& path, const std::string& baseDir);

} // namespace tarmac
