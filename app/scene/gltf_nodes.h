// The node walk: the default scene's node trees, checked to be what glTF 2.0 requires
// (3.5.3: disjoint strict trees, a node has at most one parent, no cycles, scene roots are
// nobody's child), flattened to the nodes that carry a mesh with their world transforms.
// Checking first makes the walk visit each node once, whatever the file says.
#pragma once
#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace tarmac {

struct MeshInstance {
    int node = -1; // its mesh is model.nodes[node].mesh, checked to exist
    glm::dmat4 world{1.0};
};

// The default scene (or scene 0), or null when the file has none.
const tinygltf::Scene* defaultScene(const tinygltf::Model& model, const std::string& path);

constexpr int kMaxNodeDepth = 64;

// In walk order (depth first, children in the order listed). Without a scene, every node
// that is nobody's child is a root. Refuses (InputError naming the node) a hierarchy that
// is not a forest, deeper than kMaxNodeDepth, or with a non-finite transform.
std::vector<MeshInstance> meshInstances(const tinygltf::Model& model, const tinygltf::Scene* scene,
                                        const std::string& path);

} // namespace tarmac
