#include "airport/builtin_scene.h"

#include <cstddef>

#include "scene/gltf_loader.h"

namespace tarmac {

extern const unsigned char kDefaultAirportGltf[];
extern const size_t kDefaultAirportGltfSize;

Scene builtinScene() {
    std::vector<unsigned char> bytes(kDefaultAirportGltf, kDefaultAirportGltf + kDefaultAirportGltfSize);
    return loadGltfFromMemory(bytes, "<default airport>", ".");
}

} // namespace tarmac
