#include "scene/gltf_loader.h"

#include <stb_image.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <set>

namespace tarmac {

namespace {

struct Loader {
    const std::string& path;
    const tinygltf::Model& model;
    Scene& scene;
    std::set<std::string> warned;
    size_t totalPoints = 0;

    [[noreturn]] void fail(const std::string& what) const { throw InputError(path + ": " + what); }

    void warnOnce(const std::string& kind) {
        if (warned.insert(kind).second) std::fprintf(stderr, "warning: %s: %s\n", path.c_str(), kind.c_str());
    }

    // The accessor, checked to exist and to be no larger than a scene may be, before
    // anything is allocated for it.
    const tinygltf::Accessor& accessor(int accessorIndex, const std::string& where) const {
        if (accessorIndex < 0 || size_t(accessorIndex) >= model.accessors.size())
            fail(where + ": accessor " + std::to_string(accessorIndex) + " does not exist");
        const tinygltf::Accessor& a = model.accessors[size_t(accessorIndex)];
        if (a.count > kMaxScenePoints)
            fail(where + ": accessor " + std::to_string(accessorIndex) + " has " + std::to_string(a.count) +
                 " elements: the scene is too large (limit " + std::to_string(kMaxScenePoints) + ")");
        return a;
    }

    // Bytes of one accessor element, checked to lie inside its view and buffer.
    std::vector<glm::dvec3> readVec3(int accessorIndex, const std::string& where) const {
        const tinygltf::Accessor& a = accessor(accessorIndex, where);
        if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            fail(where + ": accessor " + std::to_string(accessorIndex) + " must be VEC3 of FLOAT");
        std::vector<glm::dvec3> out(a.count);
        if (a.sparse.isSparse) fail(where + ": sparse accessors are not supported");
        if (a.bufferView < 0) return out; // all zeros, as the spec says
        const unsigned char* base = checkedRange(a, 12, where);
        size_t stride = strideOf(a, 12);
        for (size_t i = 0; i < a.count; ++i) {
            float v[3];
            std::memcpy(v, base + i * stride, sizeof v);
            out[i] = glm::dvec3(v[0], v[1], v[2]);
        }
        return out;
    }

    // TEXCOORD_n: float, or normalised unsigned byte / short (glTF 2.0 3.7.2.1).
    std::vector<glm::vec2> readTexcoords(int accessorIndex, const std::string& where) const {
        const tinygltf::Accessor& a = accessor(accessorIndex, where);
        size_t comp = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? 4
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && a.normalized ? 2
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.normalized ? 1
                                                                                                : 0;
        if (a.type != TINYGLTF_TYPE_VEC2 || comp == 0)
            fail(where + ": texture coordinates must be VEC2 of float or normalised unsigned byte/short");
        if (a.sparse.isSparse) fail(where + ": sparse accessors are not supported");
        std::vector<glm::vec2> out(a.count, glm::vec2(0));
        if (a.bufferView < 0) return out;
        const unsigned char* base = checkedRange(a, 2 * comp, where);
        size_t stride = strideOf(a, 2 * comp);
        for (size_t i = 0; i < a.count; ++i)
            for (int k = 0; k < 2; ++k) {
                const unsigned char* at = base + i * stride + size_t(k) * comp;
                if (comp == 4) std::memcpy(&out[i][k], at, 4);
                else if (comp == 2) { uint16_t v; std::memcpy(&v, at, 2); out[i][k] = float(v) / 65535.0f; }
                else out[i][k] = float(*at) / 255.0f;
            }
        return out;
    }

    std::vector<uint32_t> readIndices(int accessorIndex, const std::string& where) const {
        const tinygltf::Accessor& a = accessor(accessorIndex, where + " indices");
        size_t size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                  : 0;
        if (a.type != TINYGLTF_TYPE_SCALAR || size == 0)
            fail(where + ": indices must be unsigned byte, short or int scalars");
        if (a.sparse.isSparse || a.bufferView < 0) fail(where + ": indices need a buffer view");
        const unsigned char* base = checkedRange(a, size, where);
        size_t stride = strideOf(a, size);
        std::vector<uint32_t> out(a.count);
        for (size_t i = 0; i < a.count; ++i) {
            uint32_t v = 0;
            std::memcpy(&v, base + i * stride, size); // little-endian host
            out[i] = v;
        }
        return out;
    }

    size_t strideOf(const tinygltf::Accessor& a, size_t elem) const {
        const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
        return v.byteStride ? v.byteStride : elem;
    }

    const unsigned char* checkedRange(const tinygltf::Accessor& a, size_t elem, const std::string& where) const {
        if (size_t(a.bufferView) >= model.bufferViews.size())
            fail(where + ": buffer view " + std::to_string(a.bufferView) + " does not exist");
        const tinygltf::BufferView& v = model.bufferViews[size_t(a.bufferView)];
        if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size())
            fail(where + ": buffer " + std::to_string(v.buffer) + " does not exist");
        const std::vector<unsigned char>& data = model.buffers[size_t(v.buffer)].data;
        if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
            fail(where + ": buffer view " + std::to_string(a.bufferView) + " runs past the end of its buffer");
        size_t stride = v.byteStride ? v.byteStride : elem;
        if (stride < elem) fail(where + ": byteStride is smaller than one element");
        if (a.count == 0) return data.data();
        if (a.count > v.byteLength || a.byteOffset > v.byteLength ||
            (a.count - 1) > (v.byteLength - a.byteOffset) / stride ||
            (a.count - 1) * stride + elem > v.byteLength - a.byteOffset)
            fail(where + ": accessor runs past the end of its buffer view");
        return data.data() + v.byteOffset + a.byteOffset;
    }

    // extras lookup: primitive, else mesh, else node.
    const tinygltf::Value* extra(const std::vector<const tinygltf::Value*>& chain, const char* key) const {
        for (const tinygltf::Value* v : chain)
            if (v->IsObject() && v->Has(key)) return &v->Get(key);
        return nullptr;
    }

    void applyStyle(Marking& m, const std::vector<const tinygltf::Value*>& chain, const std::string& where) const {
        if (const tinygltf::Value* w = extra(chain, "width")) {
            if (!w->IsNumber()) fail(where + ": extras.width must be a number of metres");
            m.width = w->GetNumberAsDouble();
            if (!(std::isfinite(m.width) && m.width > 0)) fail(where + ": extras.width must be positive and finite");
        }
        if (const tinygltf::Value* c = extra(chain, "cap")) {
            std::string cap = c->IsString() ? c->Get<std::string>() : std::string("(not a string)");
            if (cap == "round") m.cap = Cap::Round;
            else if (cap == "butt") m.cap = Cap::Butt;
            else fail(where + ": unknown cap '" + cap + "' (expected \"round\" or \"butt\")");
        }
        if (const tinygltf::Value* s = extra(chain, "smooth")) {
            if (!s->IsBool()) fail(where + ": extras.smooth must be true or false");
            m.smooth = s->Get<bool>();
        }
        if (const tinygltf::Value* d = extra(chain, "dash")) {
            if (!d->IsArray() || d->ArrayLen() != 2 || !d->Get(0).IsNumber() || !d->Get(1).IsNumber())
                fail(where + ": extras.dash must be [on, off] in metres");
            m.dashOn = d->Get(0).GetNumberAsDouble();
            m.dashOff = d->Get(1).GetNumberAsDouble();
            if (!(m.dashOn > 0 && m.dashOff >= 0 && std::isfinite(m.dashOn + m.dashOff)))
                fail(where + ": extras.dash needs on > 0 and off >= 0 (a zero period is refused)");
        }
        if (const tinygltf::Value* l = extra(chain, "lines")) {
            double n = l->IsNumber() ? l->GetNumberAsDouble() : -1;
            if (n != std::floor(n) || n < 1 || n > kMaxParallelLines)
                fail(where + ": extras.lines must be a whole number from 1 to " + std::to_string(kMaxParallelLines));
            m.lines = int(n);
        }
        if (const tinygltf::Value* sp = extra(chain, "spacing")) {
            if (!sp->IsNumber()) fail(where + ": extras.spacing must be a number of metres");
            m.spacing = sp->GetNumberAsDouble();
        }
        if (m.lines > 1 && !(std::isfinite(m.spacing) && m.spacing >= m.width))
            fail(where + ": extras.spacing must be at least the width when lines > 1");
    }

    void addPrimitive(const tinygltf::Primitive& prim, const tinygltf::Mesh& mesh, const tinygltf::Node& node,
                      const glm::dmat4& xf, const std::string& where) {
        if (prim.mode == TINYGLTF_MODE_POINTS) {
            warnOnce("point primitives are skipped");
            return;
        }
        if (prim.mode >= TINYGLTF_MODE_TRIANGLES && prim.mode <= TINYGLTF_MODE_TRIANGLE_FAN) {
            addGround(prim, xf, where);
            return;
        }
        if (prim.mode < TINYGLTF_MODE_LINE || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN)
            fail(where + ": unknown primitive mode " + std::to_string(prim.mode));
        auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) fail(where + ": line primitive without POSITION");
        std::vector<glm::dvec3> p = readVec3(pos->second, where + " POSITION");
        std::vector<glm::dvec3> nrm;
        if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
            nrm = readVec3(it->second, where + " NORMAL");
            if (nrm.size() != p.size()) fail(where + ": NORMAL and POSITION counts differ");
        }
        std::vector<uint32_t> idx;
        if (prim.indices >= 0) {
            idx = readIndices(prim.indices, where);
            for (uint32_t i : idx)
                if (i >= p.size()) fail(where + ": index " + std::to_string(i) + " is out of range (" +
                                        std::to_string(p.size()) + " positions)");
        } else {
            for (uint32_t i = 0; i < p.size(); ++i) idx.push_back(i);
        }
        totalPoints += idx.size();
        if (totalPoints > kMaxScenePoints)
            fail("more than " + std::to_string(kMaxScenePoints) + " line points: the scene is too large");

        glm::dmat3 normalXf = glm::transpose(glm::inverse(glm::dmat3(xf)));
        auto toWorld = [&](glm::dvec3 v) { glm::dvec3 w = glm::dvec3(xf * glm::dvec4(v, 1)); return glm::dvec2(w.x, -w.z); };
        auto toWorldNormal = [&](glm::dvec3 v) { glm::dvec3 w = normalXf * v; return glm::dvec2(w.x, -w.z); };

        Marking base;
        if (prim.material >= 0 && size_t(prim.material) < model.materials.size()) {
            const std::vector<double>& f = model.materials[size_t(prim.material)].pbrMetallicRoughness.baseColorFactor;
            if (f.size() == 4) base.color = glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3]));
        } else if (prim.material >= 0) {
            fail(where + ": material " + std::to_string(prim.material) + " does not exist");
        }
        applyStyle(base, {&prim.extras, &mesh.extras, &node.extras}, where);

        auto emit = [&](size_t first, size_t count, bool closed, const std::string& name) {
            Marking m = base;
            m.name = name;
            m.closed = closed;
            for (size_t k = first; k < first + count; ++k) {
                m.points.push_back(toWorld(p[idx[k]]));
                if (!nrm.empty()) m.normals.push_back(toWorldNormal(nrm[idx[k]]));
            }
            scene.markings.push_back(std::move(m));
        };
        if (idx.size() < 2) fail(where + ": a line needs at least two points, it has " + std::to_string(idx.size()));
        if (prim.mode == TINYGLTF_MODE_LINE) {
            if (idx.size() % 2) fail(where + ": LINES needs an even number of points, it has " + std::to_string(idx.size()));
            for (size_t k = 0; k < idx.size(); k += 2) emit(k, 2, false, where + " line " + std::to_string(k / 2));
        } else {
            emit(0, idx.size(), prim.mode == TINYGLTF_MODE_LINE_LOOP, where);
        }
    }

    std::vector<int> materialMap, textureMap; // glTF index -> scene index (-2: not yet)

    int sceneTexture(int gltfTexture, const std::string& where) {
        if (gltfTexture < 0) return -1;
        if (size_t(gltfTexture) >= model.textures.size()) fail(where + ": texture " + std::to_string(gltfTexture) + " does not exist");
        if (textureMap.empty()) textureMap.assign(model.textures.size(), -2);
        int& mapped = textureMap[size_t(gltfTexture)];
        if (mapped != -2) return mapped;
        const tinygltf::Texture& t = model.textures[size_t(gltfTexture)];
        if (t.source < 0 || size_t(t.source) >= model.images.size())
            fail(where + ": texture " + std::to_string(gltfTexture) + " has no image");
        const tinygltf::Image& img = model.images[size_t(t.source)];
        if (img.image.empty() || img.width <= 0 || img.height <= 0 || img.component != 4 || img.bits != 8) {
            warnOnce("an image could not be decoded; its texture is left out");
            return mapped = -1;
        }
        Texture tex;
        tex.width = img.width;
        tex.height = img.height;
        tex.rgba = img.image;
        if (t.sampler >= 0) {
            if (size_t(t.sampler) >= model.samplers.size()) fail(where + ": sampler " + std::to_string(t.sampler) + " does not exist");
            const tinygltf::Sampler& s = model.samplers[size_t(t.sampler)];
            if (s.magFilter > 0) tex.magFilter = s.magFilter;
            if (s.minFilter > 0) tex.minFilter = s.minFilter;
            tex.wrapS = s.wrapS;
            tex.wrapT = s.wrapT;
        }
        scene.textures.push_back(std::move(tex));
        return mapped = int(scene.textures.size() - 1);
    }

    int sceneMaterial(int gltfMaterial, const std::string& where) {
        if (gltfMaterial < 0) return -1;
        if (size_t(gltfMaterial) >= model.materials.size()) fail(where + ": material " + std::to_string(gltfMaterial) + " does not exist");
        if (materialMap.empty()) materialMap.assign(model.materials.size(), -2);
        int& mapped = materialMap[size_t(gltfMaterial)];
        if (mapped != -2) return mapped;
        const tinygltf::Material& m = model.materials[size_t(gltfMaterial)];
        const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
        GroundMaterial out;
        if (pbr.baseColorFactor.size() == 4)
            out.color = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                  float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
        if (pbr.baseColorTexture.index >= 0) {
            if (pbr.baseColorTexture.texCoord != 0) warnOnce("texture coordinate sets other than 0 are ignored");
            out.texture = pbr.baseColorTexture.texCoord == 0 ? sceneTexture(pbr.baseColorTexture.index, where) : -1;
        }
        if (pbr.metallicRoughnessTexture.index >= 0 || m.normalTexture.index >= 0 || m.occlusionTexture.index >= 0 ||
            m.emissiveTexture.index >= 0)
            warnOnce("material properties beyond the base colour are ignored");
        scene.materials.push_back(out);
        return mapped = int(scene.materials.size() - 1);
    }

    void addGround(const tinygltf::Primitive& prim, const glm::dmat4& xf, const std::string& where) {
        auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) fail(where + ": triangle primitive without POSITION");
        std::vector<glm::dvec3> p = readVec3(pos->second, where + " POSITION");
        GroundMesh mesh;
        mesh.name = where;
        mesh.material = sceneMaterial(prim.material, where);
        bool textured = mesh.material >= 0 && scene.materials[size_t(mesh.material)].texture >= 0;
        if (auto uv = prim.attributes.find("TEXCOORD_0"); uv != prim.attributes.end() && textured) {
            mesh.uvs = readTexcoords(uv->second, where + " TEXCOORD_0");
            if (mesh.uvs.size() != p.size()) fail(where + ": TEXCOORD_0 and POSITION counts differ");
        }
        std::vector<uint32_t> idx;
        if (prim.indices >= 0) {
            idx = readIndices(prim.indices, where);
            for (uint32_t i : idx)
                if (i >= p.size())
                    fail(where + ": index " + std::to_string(i) + " is out of range (" + std::to_string(p.size()) + " positions)");
        } else {
            for (uint32_t i = 0; i < p.size(); ++i) idx.push_back(i);
        }
        // Strips and fans become lists; the spec's winding does not matter (no culling).
        if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
            if (idx.size() % 3) fail(where + ": TRIANGLES needs a multiple of 3 indices, it has " + std::to_string(idx.size()));
            mesh.indices = idx;
        } else {
            if (idx.size() < 3) fail(where + ": a triangle strip or fan needs at least 3 indices");
            for (size_t i = 2; i < idx.size(); ++i) {
                if (prim.mode == TINYGLTF_MODE_TRIANGLE_FAN) mesh.indices.insert(mesh.indices.end(), {idx[0], idx[i - 1], idx[i]});
                else mesh.indices.insert(mesh.indices.end(), {idx[i - 2], idx[i - 1], idx[i]});
            }
        }
        totalPoints += mesh.indices.size();
        if (totalPoints > kMaxScenePoints)
            fail("more than " + std::to_string(kMaxScenePoints) + " points and indices: the scene is too large");
        for (glm::dvec3 v : p) {
            glm::dvec3 w = glm::dvec3(xf * glm::dvec4(v, 1));
            mesh.positions.push_back({w.x, -w.z, w.y});
        }
        scene.ground.push_back(std::move(mesh));
    }

    void visit(int nodeIndex, const glm::dmat4& parent, int depth) {
        if (nodeIndex < 0 || size_t(nodeIndex) >= model.nodes.size())
            fail("node " + std::to_string(nodeIndex) + " does not exist");
        if (depth > 64) fail("node hierarchy deeper than 64 (a cycle?)");
        const tinygltf::Node& node = model.nodes[size_t(nodeIndex)];
        glm::dmat4 local(1.0);
        if (node.matrix.size() == 16) {
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) local[c][r] = node.matrix[size_t(c * 4 + r)];
        } else {
            if (node.translation.size() == 3)
                local = glm::translate(local, {node.translation[0], node.translation[1], node.translation[2]});
            if (node.rotation.size() == 4)
                local *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
            if (node.scale.size() == 3) local = glm::scale(local, {node.scale[0], node.scale[1], node.scale[2]});
        }
        glm::dmat4 xf = parent * local;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(xf[c][r])) fail("node " + std::to_string(nodeIndex) + " has a non-finite transform");
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model.meshes.size()) fail("mesh " + std::to_string(node.mesh) + " does not exist");
            const tinygltf::Mesh& mesh = model.meshes[size_t(node.mesh)];
            for (size_t i = 0; i < mesh.primitives.size(); ++i) {
                std::string where = "mesh " + std::to_string(node.mesh) + (mesh.name.empty() ? "" : " '" + mesh.name + "'") +
                                    " primitive " + std::to_string(i);
                addPrimitive(mesh.primitives[i], mesh, node, xf, where);
            }
        }
        for (int child : node.children) visit(child, xf, depth + 1);
    }
};

// Decodes every image to 8-bit RGBA with stb_image. A file whose image cannot be decoded
// still loads: the texture is left out with a warning.
bool decodeImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                 int size, void*) {
    int w = 0, h = 0, comp = 0;
    stbi_uc* pixels = size > 0 ? stbi_load_from_memory(bytes, size, &w, &h, &comp, 4) : nullptr;
    if (!pixels) return true;
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    return true;
}

glm::vec3 colorExtra(const tinygltf::Value& v, const char* key, glm::vec3 fallback, const std::string& path) {
    if (!v.Has(key)) return fallback;
    const tinygltf::Value& c = v.Get(key);
    if (!c.IsArray() || c.ArrayLen() != 3) throw InputError(path + ": scene extras." + key + " must be [r, g, b]");
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!c.Get(i).IsNumber()) throw InputError(path + ": scene extras." + key + " must be [r, g, b]");
        out[i] = float(c.Get(i).GetNumberAsDouble());
        if (!(out[i] >= 0 && out[i] <= 1)) throw InputError(path + ": scene extras." + key + " values must be 0 to 1");
    }
    return out;
}

std::vector<double> numbersExtra(const tinygltf::Value& v, const std::string& what, const std::string& path) {
    std::vector<double> out;
    if (!v.IsArray()) throw InputError(path + ": scene extras." + what + " must be an array of numbers");
    for (size_t i = 0; i < v.ArrayLen(); ++i) {
        const tinygltf::Value& x = v.Get(int(i));
        if (!x.IsNumber() || !std::isfinite(x.GetNumberAsDouble()))
            throw InputError(path + ": scene extras." + what + " must be an array of finite numbers");
        out.push_back(x.GetNumberAsDouble());
    }
    return out;
}

// Scene extras: "sky"/"ground" colours (linear), "extent" [xmin, ymin, xmax, ymax], and
// "runways" / "taxiRoute" in world metres (Z-up, as tarmac writes them).
void readSceneExtras(const tinygltf::Value& e, Scene& scene, const std::string& path) {
    if (!e.IsObject()) return;
    scene.skyColor = colorExtra(e, "sky", scene.skyColor, path);
    scene.groundColor = colorExtra(e, "ground", scene.groundColor, path);
    if (e.Has("extent")) {
        std::vector<double> x = numbersExtra(e.Get("extent"), "extent", path);
        if (x.size() != 4 || !(x[0] < x[2] && x[1] < x[3]))
            throw InputError(path + ": scene extras.extent must be [xmin, ymin, xmax, ymax]");
        scene.hasExtent = true;
        scene.extentMin = {x[0], x[1]};
        scene.extentMax = {x[2], x[3]};
    }
    if (e.Has("runways")) {
        const tinygltf::Value& r = e.Get("runways");
        if (!r.IsArray()) throw InputError(path + ": scene extras.runways must be an array");
        for (size_t i = 0; i < r.ArrayLen(); ++i) {
            const tinygltf::Value& rw = r.Get(int(i));
            if (!rw.IsObject() || !rw.Has("ends")) throw InputError(path + ": scene extras.runways[" + std::to_string(i) + "] needs ends");
            std::vector<double> ends = numbersExtra(rw.Get("ends"), "runways.ends", path);
            if (ends.size() != 4) throw InputError(path + ": scene extras.runways ends must be [x1, y1, x2, y2]");
            Runway run;
            run.threshold1 = {ends[0], ends[1]};
            run.threshold2 = {ends[2], ends[3]};
            if (rw.Has("name") && rw.Get("name").IsString()) run.name = rw.Get("name").Get<std::string>();
            if (rw.Has("width") && rw.Get("width").IsNumber()) run.width = rw.Get("width").GetNumberAsDouble();
            scene.runways.push_back(run);
        }
    }
    if (e.Has("taxiRoute")) {
        std::vector<double> pts = numbersExtra(e.Get("taxiRoute"), "taxiRoute", path);
        if (pts.size() % 2) throw InputError(path + ": scene extras.taxiRoute must be [x, y, x, y, ...]");
        for (size_t i = 0; i + 1 < pts.size(); i += 2) scene.taxiRoute.push_back({pts[i], pts[i + 1]});
    }
}

} // namespace

Scene loadGltf(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a glTF file");
    uintmax_t bytes = fs::file_size(path, ec);
    if (ec) throw InputError(path + ": cannot read: " + ec.message());
    if (bytes > kMaxFileBytes) throw InputError(path + ": file is larger than the " + std::to_string(kMaxFileBytes >> 20) + " MiB limit");
    std::vector<unsigned char> data(bytes);
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(data.data()), std::streamsize(bytes))) throw InputError(path + ": cannot read");
    fs::path dir = fs::path(path).parent_path();
    return loadGltfFromMemory(data, path, dir.empty() ? "." : dir.string());
}

Scene loadGltfFromMemory(const std::vector<unsigned char>& data, const std::string& path, const std::string& baseDir) {
    if (data.size() > kMaxFileBytes) throw InputError(path + ": larger than the " + std::to_string(kMaxFileBytes >> 20) + " MiB limit");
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

    Scene scene;
    scene.source = path;
    Loader loader{path, model, scene, {}, 0};
    if (!model.animations.empty()) loader.warnOnce("animations are ignored");
    if (!model.skins.empty()) loader.warnOnce("skins are ignored");
    if (!model.cameras.empty()) loader.warnOnce("cameras are ignored");
    if (!model.lights.empty()) loader.warnOnce("lights are ignored");
    for (const std::string& ext : model.extensionsUsed)
        if (ext != "KHR_materials_unlit") loader.warnOnce("extension " + ext + " is ignored");
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        size_t s = model.defaultScene >= 0 ? size_t(model.defaultScene) : 0;
        if (s >= model.scenes.size()) loader.fail("default scene " + std::to_string(s) + " does not exist");
        roots = model.scenes[s].nodes;
        readSceneExtras(model.scenes[s].extras, scene, path);
    } else {
        std::vector<bool> child(model.nodes.size(), false);
        for (const tinygltf::Node& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
        for (size_t i = 0; i < model.nodes.size(); ++i)
            if (!child[i]) roots.push_back(int(i));
    }
    for (int r : roots) loader.visit(r, glm::dmat4(1.0), 0);
    validateScene(scene);
    return scene;
}

} // namespace tarmac
