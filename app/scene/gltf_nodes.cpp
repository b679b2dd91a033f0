#include "scene/gltf_nodes.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/scene.h"

namespace tarmac {

namespace {

std::string nodeName(int index) { return "node " + std::to_string(index); }

// parent[i]: the node listing i as a child, or -1. Refuses a missing child, a child listed
// twice or by two parents, and cycles.
std::vector<int> checkedParents(const tinygltf::Model& model, const std::string& path) {
    auto fail = [&](const std::string& what) { throw InputError(path + ": " + what); };
    std::vector<int> parent(model.nodes.size(), -1);
    for (size_t p = 0; p < model.nodes.size(); ++p)
        for (int c : model.nodes[p].children) {
            if (c < 0 || size_t(c) >= parent.size())
                fail(nodeName(c) + " does not exist (a child of " + nodeName(int(p)) + ")");
            if (parent[size_t(c)] == int(p)) fail(nodeName(c) + " is listed twice as a child of " + nodeName(int(p)));
            if (parent[size_t(c)] >= 0)
                fail(nodeName(c) + " has two parents (" + nodeName(parent[size_t(c)]) + " and " + nodeName(int(p)) +
                     "): glTF nodes form trees");
            parent[size_t(c)] = int(p);
        }
    // With one parent each, a cycle is a chain of parents that comes back to where it
    // started instead of reaching a root. Each node is settled once: O(nodes).
    enum : char { Unseen, OnChain, Settled };
    std::vector<char> state(parent.size(), Unseen);
    for (size_t start = 0; start < parent.size(); ++start) {
        int n = int(start);
        while (n >= 0 && state[size_t(n)] == Unseen) state[size_t(n)] = OnChain, n = parent[size_t(n)];
        if (n >= 0 && state[size_t(n)] == OnChain) fail(nodeName(n) + " is its own ancestor: the node hierarchy has a cycle");
        for (n = int(start); n >= 0 && state[size_t(n)] == OnChain; n = parent[size_t(n)]) state[size_t(n)] = Settled;
    }
    return parent;
}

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
        if (depth > kMaxNodeDepth) fail("is deeper than " + std::to_string(kMaxNodeDepth) + " levels in the node hierarchy");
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
    std::vector<int> parent = checkedParents(model, path);
    std::vector<int> roots;
    if (scene) {
        std::vector<bool> listed(model.nodes.size(), false);
        for (int r : scene->nodes) {
            auto fail = [&](const std::string& what) { throw InputError(path + ": " + nodeName(r) + " " + what); };
            if (r < 0 || size_t(r) >= model.nodes.size()) fail("does not exist (a root of the scene)");
            if (parent[size_t(r)] >= 0) fail("is a root of the scene and a child of " + nodeName(parent[size_t(r)]));
            if (listed[size_t(r)]) fail("is listed twice as a root of the scene");
            listed[size_t(r)] = true;
            roots.push_back(r);
        }
    } else {
        for (size_t i = 0; i < parent.size(); ++i)
            if (parent[i] < 0) roots.push_back(int(i));
    }
    Walk walk{model, path, {}};
    for (int r : roots) walk.visit(r, glm::dmat4(1.0), 0);
    return std::move(walk.out);
}

} // namespace tarmac
