// libFuzzer target: any bytes given to the loader either load or are refused with an
// InputError; a crash, a sanitizer report, a hang or any other exception is a bug.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<unsigned char> bytes(data, data + size);
    try {
        tarmac::loadGltfFromMemory(bytes, "fuzz-input", "/nonexistent-fuzz-dir");
    } catch (const tarmac::InputError&) {
    }
    return 0;
}
