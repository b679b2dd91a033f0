// The bounds-checked accessor layer: every glTF accessor is read through here, checked to
// exist, to have the type the caller needs and to lie inside its buffer view and buffer
// before a byte is read. Messages start with `where` ("FILE: mesh 0 primitive 1 POSITION").
// The fuzzer calls these on every accessor of a file, used by a mesh or not.
#pragma once
#include <tiny_gltf.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace tarmac {

// The accessor's element count, refused when the accessor does not exist or holds more
// than a whole scene may (kMaxScenePoints). Allocates nothing: budgets are checked with it.
size_t accessorCount(const tinygltf::Model& model, int accessor, const std::string& where);

// VEC3 of FLOAT (POSITION, NORMAL). Without a buffer view every element is zero (glTF 2.0
// 3.6.2.1); sparse accessors are refused.
std::vector<glm::dvec3> readVec3(const tinygltf::Model& model, int accessor, const std::string& where);

// TEXCOORD_n: VEC2 of float, or of normalised unsigned byte / short (glTF 2.0 3.7.2.1).
std::vector<glm::vec2> readTexcoords(const tinygltf::Model& model, int accessor, const std::string& where);

// Unsigned byte, short or int scalars, each checked to be below `vertexCount`.
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor, size_t vertexCount,
                                  const std::string& where);

} // namespace tarmac
