#include "scene/gltf_accessors.h"

#include <cstring>

#include "scene/limits.h"
#include "scene/scene.h"

namespace tarmac {

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw InputError(where + ": " + what); }

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const std::string& where) {
    accessorCount(model, index, where);
    return model.accessors[size_t(index)];
}

// Where element 0 starts and how far apart elements are, with every element of `elem`
// bytes checked to lie inside the view and the view inside its buffer.
struct Span {
    const unsigned char* base;
    size_t stride;
};

Span checkedSpan(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t elem, const std::string& where) {
    if (a.bufferView < 0 || size_t(a.bufferView) >= model.bufferViews.size())
        fail(where, "buffer view " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
    if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size())
        fail(where, "buffer " + std::to_string(v.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model.buffers[size_t(v.buffer)].data;
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
        fail(where, "buffer view " + std::to_string(a.bufferView) + " runs past the end of its buffer");
    size_t stride = v.byteStride ? v.byteStride : elem;
    if (stride < elem) fail(where, "byteStride is smaller than one element");
    if (a.count == 0) return {data.data(), stride};
    // Each comparison is arranged so that no intermediate can overflow.
    if (a.count > v.byteLength || a.byteOffset > v.byteLength ||
        (a.count - 1) > (v.byteLength - a.byteOffset) / stride ||
        (a.count - 1) * stride + elem > v.byteLength - a.byteOffset)
        fail(where, "accessor runs past the end of its buffer view");
    return {data.data() + v.byteOffset + a.byteOffset, stride};
}

void refuseSparse(const tinygltf::Accessor& a, const std::string& where) {
    if (a.sparse.isSparse) fail(where, "sparse accessors are not supported");
}

} // namespace

size_t accessorCount(const tinygltf::Model& model, int index, const std::string& where) {
    if (index < 0 || size_t(index) >= model.accessors.size())
        fail(where, "accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (a.count > kMaxScenePoints)
        fail(where, "accessor " + std::to_string(index) + " has " + std::to_string(a.count) +
                        " elements: the scene is too large (limit " + std::to_string(kMaxScenePoints) + ")");
    return a.count;
}

std::vector<glm::dvec3> readVec3(const tinygltf::Model& model, int index, const std::string& where) {
    const tinygltf::Accessor& a = accessorAt(model, index, where);
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(where, "accessor " + std::to_string(index) + " must be VEC3 of FLOAT");
    refuseSparse(a, where);
    std::vector<glm::dvec3> out(a.count);
    if (a.bufferView < 0) return out;
    Span s = checkedSpan(model, a, 12, where);
    for (size_t i = 0; i < a.count; ++i) {
        float v[3];
        std::memcpy(v, s.base + i * s.stride, sizeof v);
        out[i] = glm::dvec3(v[0], v[1], v[2]);
    }
    return out;
}

std::vector<glm::vec2> readTexcoords(const tinygltf::Model& model, int index, const std::string& where) {
    const tinygltf::Accessor& a = accessorAt(model, index, where);
    size_t comp = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? 4
                  : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && a.normalized ? 2
                  : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.normalized ? 1
                                                                                            : 0;
    if (a.type != TINYGLTF_TYPE_VEC2 || comp == 0)
        fail(where, "texture coordinates must be VEC2 of float or normalised unsigned byte/short");
    refuseSparse(a, where);
    std::vector<glm::vec2> out(a.count, glm::vec2(0));
    if (a.bufferView < 0) return out;
    Span s = checkedSpan(model, a, 2 * comp, where);
    for (size_t i = 0; i < a.count; ++i)
        for (int k = 0; k < 2; ++k) {
            const unsigned char* at = s.base + i * s.stride + size_t(k) * comp;
            if (comp == 4) std::memcpy(&out[i][k], at, 4);
            else if (comp == 2) { uint16_t v; std::memcpy(&v, at, 2); out[i][k] = float(v) / 65535.0f; }
            else out[i][k] = float(*at) / 255.0f;
        }
    return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int index, size_t vertexCount, const std::string& where) {
    const tinygltf::Accessor& a = accessorAt(model, index, where + " indices");
    size_t size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                  : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                  : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                              : 0;
    if (a.type != TINYGLTF_TYPE_SCALAR || size == 0) fail(where, "indices must be unsigned byte, short or int scalars");
    if (a.sparse.isSparse || a.bufferView < 0) fail(where, "indices need a buffer view");
    Span s = checkedSpan(model, a, size, where);
    std::vector<uint32_t> out(a.count);
    for (size_t i = 0; i < a.count; ++i) {
        uint32_t v = 0;
        std::memcpy(&v, s.base + i * s.stride, size); // little-endian host
        if (v >= vertexCount)
            fail(where, "index " + std::to_string(v) + " is out of range (" + std::to_string(vertexCount) + " positions)");
        out[i] = v;
    }
    return out;
}

} // namespace tarmac
