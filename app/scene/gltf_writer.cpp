#include "scene/gltf_writer.h"

#include <tiny_gltf.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <sstream>

#include "scene/atomic_file.h"
#include "scene/gltf_extras.h"

namespace tarmac {

namespace {

struct ModelBuilder {
    tinygltf::Model model;
    std::map<std::tuple<float, float, float, float>, int> materials;

    ModelBuilder() {
        model.asset.version = "2.0";
        model.asset.generator = "tarmac";
        model.buffers.emplace_back();
        model.scenes.emplace_back();
        model.defaultScene = 0;
    }

    // Appends the bytes as a buffer view with one accessor over them; returns the accessor.
    int addAccessor(const void* bytes, size_t size, int target, int componentType, int type, size_t count,
                    std::vector<double> min = {}, std::vector<double> max = {}) {
        std::vector<unsigned char>& data = model.buffers[0].data;
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data.size();
        view.byteLength = size;
        view.target = target;
        const auto* b = static_cast<const unsigned char*>(bytes);
        data.insert(data.end(), b, b + size);
        tinygltf::Accessor acc;
        acc.bufferView = int(model.bufferViews.size());
        acc.componentType = componentType;
        acc.type = type;
        acc.count = count;
        acc.minValues = std::move(min);
        acc.maxValues = std::move(max);
        model.bufferViews.push_back(view);
        model.accessors.push_back(acc);
        return int(model.accessors.size() - 1);
    }

    // Float VEC3 data, world Z-up converted to glTF Y-up (with the bounds POSITION needs).
    int addVec3(const std::vector<glm::dvec3>& values, bool withBounds) {
        std::vector<float> f;
        std::vector<double> lo(3, 1e300), hi(3, -1e300);
        for (const glm::dvec3& v : values) {
            float xyz[3] = {float(v.x), float(v.z), float(-v.y)};
            for (int k = 0; k < 3; ++k) {
                f.push_back(xyz[k]);
                lo[size_t(k)] = std::min(lo[size_t(k)], double(xyz[k]));
                hi[size_t(k)] = std::max(hi[size_t(k)], double(xyz[k]));
            }
        }
        if (!withBounds) lo.clear(), hi.clear();
        return addAccessor(f.data(), f.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_FLOAT,
                           TINYGLTF_TYPE_VEC3, values.size(), lo, hi);
    }

    int addIndices(const std::vector<uint32_t>& idx) {
        return addAccessor(idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
    }

    void addNode(tinygltf::Mesh mesh, const std::string& name) {
        mesh.name = name;
        model.meshes.push_back(std::move(mesh));
        tinygltf::Node node;
        node.mesh = int(model.meshes.size() - 1);
        node.name = name;
        model.nodes.push_back(node);
        model.scenes[0].nodes.push_back(int(model.nodes.size() - 1));
    }

    void addGround(const GroundMesh& g, const Scene& scene) {
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.attributes["POSITION"] = addVec3(g.positions, true);
        prim.indices = addIndices(g.indices);
        prim.material = material(g.material >= 0 ? scene.materials[size_t(g.material)].color : glm::vec4(1));
        if (g.terrain) {
            tinygltf::Value::Object e;
            e["terrain"] = tinygltf::Value(true);
            prim.extras = tinygltf::Value(e);
        }
        tinygltf::Mesh mesh;
        mesh.primitives.push_back(prim);
        addNode(mesh, g.name);
    }

    int material(glm::vec4 c) {
        auto key = std::make_tuple(c.x, c.y, c.z, c.w);
        if (auto it = materials.find(key); it != materials.end()) return it->second;
        tinygltf::Material m;
        m.pbrMetallicRoughness.baseColorFactor = {double(c.x), double(c.y), double(c.z), double(c.w)};
        m.pbrMetallicRoughness.metallicFactor = 0;
        model.materials.push_back(m);
        return materials[key] = int(model.materials.size() - 1);
    }

    // One mesh per region, a LINE_LOOP per ring: the loader makes one region of them.
    void addRegion(const Region& r) {
        tinygltf::Mesh mesh;
        for (const Ring& ring : r.rings) {
            std::vector<glm::dvec3> pts;
            for (glm::dvec2 p : ring.points) pts.emplace_back(p, 0);
            tinygltf::Primitive prim;
            prim.mode = TINYGLTF_MODE_LINE_LOOP;
            prim.attributes["POSITION"] = addVec3(pts, true);
            if (!ring.normals.empty()) {
                std::vector<glm::dvec3> n;
                for (glm::dvec2 v : ring.normals) n.emplace_back(v, 0);
                prim.attributes["NORMAL"] = addVec3(n, false);
            }
            prim.material = material(r.color);
            prim.extras = fillExtras(r, ring);
            mesh.primitives.push_back(prim);
        }
        addNode(mesh, r.name);
    }

    void addMarking(const Marking& m) {
        std::vector<glm::dvec3> pts;
        for (glm::dvec2 p : m.points) pts.emplace_back(p, 0);
        tinygltf::Primitive prim;
        prim.mode = m.closed ? TINYGLTF_MODE_LINE_LOOP : TINYGLTF_MODE_LINE_STRIP;
        prim.attributes["POSITION"] = addVec3(pts, true);
        if (!m.normals.empty()) {
            std::vector<glm::dvec3> n;
            for (glm::dvec2 v : m.normals) n.emplace_back(v, 0);
            prim.attributes["NORMAL"] = addVec3(n, false);
        }
        prim.material = material(m.color);
        prim.extras = markingExtras(m);
        tinygltf::Mesh mesh;
        mesh.primitives.push_back(prim);
        addNode(mesh, m.name);
    }
};

} // namespace

void writeGltf(const std::string& path, const Scene& scene) {
    ModelBuilder b;
    for (const GroundMesh& g : scene.ground) b.addGround(g, scene);
    for (const Region& r : scene.regions) b.addRegion(r);
    for (const Marking& m : scene.markings) b.addMarking(m);
    b.model.scenes[0].extras = sceneExtras(scene);
    tinygltf::TinyGLTF gltf;
    std::ostringstream json;
    // A .glb path gets the binary container (the buffer in its BIN chunk), others JSON
    // with the buffer embedded as base64.
    bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    if (!gltf.WriteGltfSceneToStream(&b.model, json, !binary, binary)) throw InputError(path + ": cannot encode glTF");
    std::string text = json.str();
    writeFileAtomically(path, [&](FILE* f, std::string& err) {
        if (std::fwrite(text.data(), 1, text.size(), f) == text.size()) return true;
        err = std::strerror(errno);
        return false;
    });
}

} // namespace tarmac
