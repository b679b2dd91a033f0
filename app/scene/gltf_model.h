// glTF bytes to a tinygltf model: the file size limit, tinygltf's failures (errors and the
// exceptions it lets escape) as one InputError line, and every image decoded to RGBA8.
// The first step of the loader, and what the fuzzer hands to the accessor layer.
#pragma once
#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "scene/limits.h"

namespace tarmac {

// The file's bytes, refused (InputError) when missing, a directory or over the limit.
std::vector<unsigned char> readGltfFile(const std::string& path);

// `path` names the input in messages; `baseDir` resolves external buffers and images. An
// image that cannot be decoded is left empty (the loader warns and leaves its texture out).
tinygltf::Model parseGltf(const std::vector<unsigned char>& data, const std::string& path, const std::string& baseDir);

} // namespace tarmac
