#include "scene/gltf_model.h"

#include <stb_image.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "scene/scene.h"

namespace tarmac {

namespace {

std::string limitText() { return std::to_string(kMaxFileBytes >> 20) + " MiB limit"; }

// stb_image rather than tinygltf's own loader, so every texture arrives as 8-bit RGBA.
bool decodeImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                 int size, void*) {
    int w = 0, h = 0, comp = 0;
    stbi_uc* pixels = size > 0 ? stbi_load_from_memory(bytes, size, &w, &h, &comp, 4) : nullptr;
    if (!pixels) return true; // not fatal: the loader leaves this texture out
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    return true;
}

} // namespace

std::vector<unsigned char> readGltfFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a glTF file");
    uintmax_t bytes = fs::file_size(path, ec);
    if (ec) throw InputError(path + ": cannot read: " + ec.message());
    if (bytes > kMaxFileBytes) throw InputError(path + ": file is larger than the " + limitText());
    std::vector<unsigned char> data(bytes);
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(data.data()), std::streamsize(bytes))) throw InputError(path + ": cannot read");
    return data;
}

tinygltf::Model parseGltf(const std::vector<unsigned char>& data, const std::string& path, const std::string& baseDir) {
    if (data.size() > kMaxFileBytes) throw InputError(path + ": larger than the " + limitText());
    bool binary = data.size() >= 4 && std::memcmp(data.data(), "glTF", 4) == 0;
    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(decodeImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    try {
        ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, data.data(), unsigned(data.size()), baseDir)
                    : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data.data()),
                                               unsigned(data.size()), baseDir);
    } catch (const std::bad_alloc&) {
        throw InputError(path + ": not a valid glTF file: it asks for more memory than there is");
    } catch (const std::exception& e) {
        // tinygltf 2.7 lets some malformed files escape as exceptions (found by fuzzing:
        // a GLB buffer without data throws std::out_of_range).
        throw InputError(path + ": not a valid glTF file: " + e.what());
    }
    if (!ok) {
        std::string first = err.substr(0, err.find('\n'));
        while (!first.empty() && (first.back() == '\r' || first.back() == ' ')) first.pop_back();
        throw InputError(path + ": not a valid glTF file: " + (first.empty() ? "parse failed" : first));
    }
    return model;
}

} // namespace tarmac
