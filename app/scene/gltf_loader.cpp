#include "scene/gltf_loader.h"

#include <cstdio>
#include <filesystem>
#include <numeric>
#include <set>

#include "scene/gltf_accessors.h"
#include "scene/gltf_extras.h"
#include "scene/gltf_model.h"
#include "scene/gltf_nodes.h"

namespace tarmac {

namespace {

bool isLines(int mode) { return mode >= TINYGLTF_MODE_LINE && mode <= TINYGLTF_MODE_LINE_STRIP; }
bool isTriangles(int mode) { return mode >= TINYGLTF_MODE_TRIANGLES && mode <= TINYGLTF_MODE_TRIANGLE_FAN; }

// The accessors a primitive is read from (-1: none): lines take their normals, triangles
// their texture coordinates.
struct PrimitiveInputs {
    int position = -1, normal = -1, texcoord = -1, indices = -1;
};

PrimitiveInputs inputsOf(const tinygltf::Primitive& prim) {
    auto attribute = [&](const char* name) {
        auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    bool lines = isLines(prim.mode);
    return {attribute("POSITION"), lines ? attribute("NORMAL") : -1, lines ? -1 : attribute("TEXCOORD_0"), prim.indices};
}

// Strips and fans are stored as triangle lists: three indices per triangle.
size_t storedIndexCount(int mode, size_t n) {
    bool listed = mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN;
    return listed ? 3 * (n < 2 ? 0 : n - 2) : n;
}

glm::vec4 baseColor(const tinygltf::Material& material) {
    const std::vector<double>& f = material.pbrMetallicRoughness.baseColorFactor;
    return f.size() == 4 ? glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3])) : glm::vec4(1);
}

// glTF index -> scene index, made on first use: primitives share materials and textures,
// the scene holds each once.
struct IndexMemo {
    static constexpr int kNotYet = -2;
    std::vector<int> map;

    template <typename Make> int get(int index, size_t count, Make&& make) {
        if (map.empty()) map.assign(count, kNotYet);
        if (map[size_t(index)] == kNotYet) map[size_t(index)] = make();
        return map[size_t(index)];
    }
};

struct Geometry {
    std::vector<glm::dvec3> positions;
    std::vector<uint32_t> indices; // the file's, range-checked, or 0..n-1
};

struct SceneBuilder {
    const tinygltf::Model& model;
    const std::string& path;
    Scene& scene;
    std::set<std::string> warned;
    IndexMemo materials, textures;
    int instanceRegion = -1; // the filled region of the mesh instance being added, if any

    [[noreturn]] void fail(const std::string& what) const { throw InputError(path + ": " + what); }

    void warnOnce(const std::string& kind) {
        if (warned.insert(kind).second) std::fprintf(stderr, "warning: %s: %s\n", path.c_str(), kind.c_str());
    }

    void warnAboutIgnoredContent() {
        if (!model.animations.empty()) warnOnce("animations are ignored");
        if (!model.skins.empty()) warnOnce("skins are ignored");
        if (!model.cameras.empty()) warnOnce("cameras are ignored");
        if (!model.lights.empty()) warnOnce("lights are ignored");
        for (const std::string& ext : model.extensionsUsed)
            if (ext != "KHR_materials_unlit") warnOnce("extension " + ext + " is ignored");
    }

    static std::string primitiveName(int meshIndex, const tinygltf::Mesh& mesh, size_t primitive) {
        return "mesh " + std::to_string(meshIndex) + (mesh.name.empty() ? "" : " '" + mesh.name + "'") + " primitive " +
               std::to_string(primitive);
    }

    // Every element the primitives will read or store (each instance of a mesh again),
    // counted from the accessors' counts before anything is allocated: a tiny file cannot
    // ask for gigabytes (an accessor without a buffer view is all zeros, however many it
    // says). Texture coordinates count even where no texture will use them.
    void checkBudget(const std::vector<MeshInstance>& instances) const {
        size_t total = 0;
        for (const MeshInstance& inst : instances) {
            int meshIndex = model.nodes[size_t(inst.node)].mesh;
            const tinygltf::Mesh& mesh = model.meshes[size_t(meshIndex)];
            for (size_t i = 0; i < mesh.primitives.size(); ++i) {
                const tinygltf::Primitive& prim = mesh.primitives[i];
                if (!isLines(prim.mode) && !isTriangles(prim.mode)) continue;
                std::string where = path + ": " + primitiveName(meshIndex, mesh, i);
                PrimitiveInputs in = inputsOf(prim);
                auto count = [&](int accessor, const char* what) {
                    return accessor < 0 ? 0 : accessorCount(model, accessor, where + what);
                };
                size_t positions = count(in.position, " POSITION");
                size_t indices = in.indices >= 0 ? count(in.indices, " indices") : positions;
                total += positions + count(in.normal, " NORMAL") + count(in.texcoord, " TEXCOORD_0") +
                         storedIndexCount(prim.mode, indices);
                if (total > kMaxScenePoints)
                    throw InputError(where + ": the scene is too large: more than the limit of " +
                                     std::to_string(kMaxScenePoints) +
                                     " positions, normals, texture coordinates and indices in all");
            }
        }
    }

    const tinygltf::Material* material(int index, const std::string& where) const {
        if (index < 0) return nullptr;
        if (size_t(index) >= model.materials.size())
            throw InputError(where + ": material " + std::to_string(index) + " does not exist");
        return &model.materials[size_t(index)];
    }

    int sceneTexture(int index, const std::string& where) {
        if (index < 0) return -1;
        if (size_t(index) >= model.textures.size())
            throw InputError(where + ": texture " + std::to_string(index) + " does not exist");
        return textures.get(index, model.textures.size(), [&] {
            const tinygltf::Texture& t = model.textures[size_t(index)];
            if (t.source < 0 || size_t(t.source) >= model.images.size())
                throw InputError(where + ": texture " + std::to_string(index) + " has no image");
            const tinygltf::Image& img = model.images[size_t(t.source)];
            if (img.image.empty() || img.width <= 0 || img.height <= 0 || img.component != 4 || img.bits != 8) {
                warnOnce("an image could not be decoded; its texture is left out");
                return -1;
            }
            Texture tex;
            tex.width = img.width;
            tex.height = img.height;
            tex.rgba = img.image;
            if (t.sampler >= 0) {
                if (size_t(t.sampler) >= model.samplers.size())
                    throw InputError(where + ": sampler " + std::to_string(t.sampler) + " does not exist");
                const tinygltf::Sampler& s = model.samplers[size_t(t.sampler)];
                if (s.magFilter > 0) tex.magFilter = s.magFilter;
                if (s.minFilter > 0) tex.minFilter = s.minFilter;
                tex.wrapS = s.wrapS;
                tex.wrapT = s.wrapT;
            }
            scene.textures.push_back(std::move(tex));
            return int(scene.textures.size() - 1);
        });
    }

    int sceneMaterial(int index, const std::string& where) {
        const tinygltf::Material* m = material(index, where);
        if (!m) return -1;
        return materials.get(index, model.materials.size(), [&] {
            const tinygltf::PbrMetallicRoughness& pbr = m->pbrMetallicRoughness;
            GroundMaterial out;
            out.color = baseColor(*m);
            if (pbr.baseColorTexture.index >= 0) {
                if (pbr.baseColorTexture.texCoord != 0) warnOnce("texture coordinate sets other than 0 are ignored");
                out.texture = pbr.baseColorTexture.texCoord == 0 ? sceneTexture(pbr.baseColorTexture.index, where) : -1;
            }
            if (pbr.metallicRoughnessTexture.index >= 0 || m->normalTexture.index >= 0 ||
                m->occlusionTexture.index >= 0 || m->emissiveTexture.index >= 0)
                warnOnce("material properties beyond the base colour are ignored");
            scene.materials.push_back(out);
            return int(scene.materials.size() - 1);
        });
    }

    Geometry readGeometry(const PrimitiveInputs& in, const std::string& where, const char* kind) const {
        if (in.position < 0) throw InputError(where + ": " + kind + " primitive without POSITION");
        Geometry g;
        g.positions = readVec3(model, in.position, where + " POSITION");
        if (in.indices >= 0) {
            g.indices = readIndices(model, in.indices, g.positions.size(), where);
        } else {
            g.indices.resize(g.positions.size());
            std::iota(g.indices.begin(), g.indices.end(), 0u);
        }
        return g;
    }

    void addLines(const tinygltf::Primitive& prim, const tinygltf::Mesh& mesh, const tinygltf::Node& node,
                  const glm::dmat4& xf, const std::string& name) {
        std::string where = path + ": " + name;
        PrimitiveInputs in = inputsOf(prim);
        Geometry g = readGeometry(in, where, "line");
        std::vector<glm::dvec3> nrm;
        if (in.normal >= 0) {
            nrm = readVec3(model, in.normal, where + " NORMAL");
            if (nrm.size() != g.positions.size()) fail(name + ": NORMAL and POSITION counts differ");
        }
        glm::dmat3 normalXf = glm::transpose(glm::inverse(glm::dmat3(xf)));
        auto toWorld = [&](glm::dvec3 v) { glm::dvec3 w = glm::dvec3(xf * glm::dvec4(v, 1)); return glm::dvec2(w.x, -w.z); };
        auto toWorldNormal = [&](glm::dvec3 v) { glm::dvec3 w = normalXf * v; return glm::dvec2(w.x, -w.z); };

        Marking base;
        if (const tinygltf::Material* m = material(prim.material, where)) base.color = baseColor(*m);
        applyMarkingExtras(base, {&prim.extras, &mesh.extras, &node.extras}, where);

        const std::vector<uint32_t>& idx = g.indices;
        Region fill;
        if (applyFillExtras(fill, {&prim.extras, &mesh.extras, &node.extras}, where)) {
            if (prim.mode != TINYGLTF_MODE_LINE_LOOP)
                fail(name + ": extras.fill needs a LINE_LOOP primitive (mode 2), not mode " + std::to_string(prim.mode));
            Ring ring;
            ring.smooth = base.smooth;
            for (uint32_t k : idx) {
                ring.points.push_back(toWorld(g.positions[k]));
                if (!nrm.empty()) ring.normals.push_back(toWorldNormal(nrm[k]));
            }
            std::vector<double> t = fillTangents(prim.extras, idx.size(), where);
            auto toWorldDirection = [&](double x, double y) {
                glm::dvec3 w = glm::dmat3(xf) * glm::dvec3(x, 0, -y);
                glm::dvec2 d(w.x, -w.z);
                if (!(glm::length(d) > 0)) fail(name + ": extras.tangents has a zero tangent");
                return glm::normalize(d);
            };
            for (size_t k = 0; k + 3 < t.size(); k += 4) {
                ring.leaving.push_back(toWorldDirection(t[k], t[k + 1]));
                ring.arriving.push_back(toWorldDirection(t[k + 2], t[k + 3]));
            }
            if (instanceRegion < 0) {
                fill.name = name;
                fill.color = base.color;
                instanceRegion = int(scene.regions.size());
                scene.regions.push_back(std::move(fill));
            }
            scene.regions[size_t(instanceRegion)].rings.push_back(std::move(ring));
            return;
        }
        auto emit = [&](size_t first, size_t count, bool closed, const std::string& markingName) {
            Marking m = base;
            m.name = markingName;
            m.closed = closed;
            for (size_t k = first; k < first + count; ++k) {
                m.points.push_back(toWorld(g.positions[idx[k]]));
                if (!nrm.empty()) m.normals.push_back(toWorldNormal(nrm[idx[k]]));
            }
            scene.markings.push_back(std::move(m));
        };
        if (idx.size() < 2) fail(name + ": a line needs at least two points, it has " + std::to_string(idx.size()));
        if (prim.mode == TINYGLTF_MODE_LINE) {
            if (idx.size() % 2) fail(name + ": LINES needs an even number of points, it has " + std::to_string(idx.size()));
            for (size_t k = 0; k < idx.size(); k += 2) emit(k, 2, false, name + " line " + std::to_string(k / 2));
        } else {
            emit(0, idx.size(), prim.mode == TINYGLTF_MODE_LINE_LOOP, name);
        }
    }

    void addTriangles(const tinygltf::Primitive& prim, const tinygltf::Mesh& gltfMesh, const tinygltf::Node& node,
                      const glm::dmat4& xf, const std::string& name) {
        std::string where = path + ": " + name;
        PrimitiveInputs in = inputsOf(prim);
        Geometry g = readGeometry(in, where, "triangle");
        GroundMesh mesh;
        mesh.name = name;
        mesh.terrain = terrainExtra({&prim.extras, &gltfMesh.extras, &node.extras}, where);
        mesh.material = sceneMaterial(prim.material, where);
        bool textured = mesh.material >= 0 && scene.materials[size_t(mesh.material)].texture >= 0;
        if (in.texcoord >= 0 && textured) {
            mesh.uvs = readTexcoords(model, in.texcoord, where + " TEXCOORD_0");
            if (mesh.uvs.size() != g.positions.size()) fail(name + ": TEXCOORD_0 and POSITION counts differ");
        }
        // Strips and fans become lists; the spec's winding does not matter (no culling).
        const std::vector<uint32_t>& idx = g.indices;
        if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
            if (idx.size() % 3) fail(name + ": TRIANGLES needs a multiple of 3 indices, it has " + std::to_string(idx.size()));
            mesh.indices = std::move(g.indices);
        } else {
            if (idx.size() < 3) fail(name + ": a triangle strip or fan needs at least 3 indices");
            mesh.indices.reserve(storedIndexCount(prim.mode, idx.size()));
            for (size_t i = 2; i < idx.size(); ++i) {
                if (prim.mode == TINYGLTF_MODE_TRIANGLE_FAN) mesh.indices.insert(mesh.indices.end(), {idx[0], idx[i - 1], idx[i]});
                else mesh.indices.insert(mesh.indices.end(), {idx[i - 2], idx[i - 1], idx[i]});
            }
        }
        mesh.positions.reserve(g.positions.size());
        for (glm::dvec3 v : g.positions) {
            glm::dvec3 w = glm::dvec3(xf * glm::dvec4(v, 1));
            mesh.positions.push_back({w.x, -w.z, w.y});
        }
        scene.ground.push_back(std::move(mesh));
    }

    void addMesh(const MeshInstance& inst) {
        const tinygltf::Node& node = model.nodes[size_t(inst.node)];
        const tinygltf::Mesh& mesh = model.meshes[size_t(node.mesh)];
        instanceRegion = -1;
        for (size_t i = 0; i < mesh.primitives.size(); ++i) {
            const tinygltf::Primitive& prim = mesh.primitives[i];
            std::string name = primitiveName(node.mesh, mesh, i);
            if (prim.mode == TINYGLTF_MODE_POINTS) warnOnce("point primitives are skipped");
            else if (isTriangles(prim.mode)) addTriangles(prim, mesh, node, inst.world, name);
            else if (isLines(prim.mode)) addLines(prim, mesh, node, inst.world, name);
            else fail(name + ": unknown primitive mode " + std::to_string(prim.mode));
        }
    }
};

} // namespace

Scene loadGltf(const std::string& path) {
    std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return loadGltfFromMemory(readGltfFile(path), path, dir.empty() ? "." : dir.string());
}

Scene loadGltfFromMemory(const std::vector<unsigned char>& data, const std::string& path, const std::string& baseDir) {
    tinygltf::Model model = parseGltf(data, path, baseDir);
    Scene scene;
    scene.source = path;
    SceneBuilder builder{model, path, scene, {}, {}, {}};
    builder.warnAboutIgnoredContent();
    const tinygltf::Scene* root = defaultScene(model, path);
    if (root) applySceneExtras(root->extras, scene, path);
    std::vector<MeshInstance> instances = meshInstances(model, root, path);
    builder.checkBudget(instances);
    for (const MeshInstance& inst : instances) builder.addMesh(inst);
    validateScene(scene);
    return scene;
}

} // namespace tarmac
