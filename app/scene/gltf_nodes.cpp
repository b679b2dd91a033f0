#include "scene/gltf_nodes.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/scene.h"

namespace tarmac {

namespace {

std::string nodeName(int index) { return "node " + std::to_string(index); }

glm::dmat4 localTransform(const tinygltf::Node& node) {
    glm::dmat4 local(1.0);
    if (node.matrix.size() == 16) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) local[c][r] = node.matrix[size_t(c * 4 + r)];
        return local;
    }
    if (node.translation.size() == 3)
        local = glm::translate(local, {node.translation[0], node.translation[1], node.translation[2]});
    if (node.rotation.size() == 4)
        local *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.scale.size() == 3) local = glm::scale(local, {node.scale[0], node.scale[1], node.scale[2]});
    return local;
}

struct Walk {
    const tinygltf::Model& model;
    const std::string& path;
    std::vector<MeshInstance> out;

    void visit(int index, const glm::dmat4& parent, int depth) {
        auto fail = [&](const std::string& what) { throw InputError(path + ": " + nodeName(index) + " " + what); };
        if (index < 0 || size_t(index) >= model.nodes.size()) throw InputError(path + ": " + nodeName(index) + " does not exist");
        if (depth > kMaxNodeDepth) throw InputError(path + ": node hierarchy deeper than 64 (a cycle?)");
        const tinygltf::Node& node = model.nodes[size_t(index)];
        glm::dmat4 xf = parent * localTransform(node);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(xf[c][r])) fail("has a non-finite transform");
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model.meshes.size()) fail("uses mesh " + std::to_string(node.mesh) + ", which does not exist");
            out.push_back({index, xf});
        }
        for (int child : node.children) visit(child, xf, depth + 1);
    }
};

} // namespace

const tinygltf::Scene* defaultScene(const tinygltf::Model& model, const std::string& path) {
    if (model.scenes.empty()) return nullptr;
    size_t s = model.defaultScene >= 0 ? size_t(model.defaultScene) : 0;
    if (s >= model.scenes.size()) throw InputError(path + ": default scene " + std::to_string(s) + " does not exist");
    return &model.scenes[s];
}

std::vector<MeshInstance> meshInstances(const tinygltf::Model& model, const tinygltf::Scene* scene,
                                        const std::string& path) {
    std::vector<int> roots;
    if (scene) {
        roots = scene->nodes;
    } else {
        std::vector<bool> child(model.nodes.size(), false);
        for (const tinygltf::Node& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
        for (size_t i = 0; i < model.nodes.size(); ++i)
            if (!child[i]) roots.push_back(int(i));
    }
    Walk walk{model, path, {}};
    for (int r : roots) walk.visit(r, glm::dmat4(1.0), 0);
    return std::move(walk.out);
}

} // namespace tarmac
