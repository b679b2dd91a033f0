// libFuzzer target: any bytes given to the loader either load or are refused with an
// InputError; a crash, a sanitizer report, a hang or any other exception is a bug. The
// accessor layer is then driven directly on every accessor of the file, as every kind the
// loader reads, so accessors that no mesh uses (or uses as another kind) are covered too.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/gltf_accessors.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_model.h"

namespace {

template <typename F> void refusedOrRead(F&& read) {
    try {
        read();
    } catch (const tarmac::InputError&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<unsigned char> bytes(data, data + size);
    refusedOrRead([&] { tarmac::loadGltfFromMemory(bytes, "fuzz-input", "/nonexistent-fuzz-dir"); });
    tinygltf::Model model;
    try {
        model = tarmac::parseGltf(bytes, "fuzz-input", "/nonexistent-fuzz-dir");
    } catch (const tarmac::InputError&) {
        return 0;
    }
    for (int i = 0; i < int(model.accessors.size()); ++i) {
        refusedOrRead([&] { tarmac::readVec3(model, i, "fuzz-input"); });
        refusedOrRead([&] { tarmac::readTexcoords(model, i, "fuzz-input"); });
        refusedOrRead([&] { tarmac::readIndices(model, i, 1 << 16, "fuzz-input"); });
    }
    return 0;
}
