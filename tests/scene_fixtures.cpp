#include "scene_fixtures.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "scene/gltf_writer.h"
#include "test_support.h"

namespace tarmac::test {

namespace {
glm::dvec2 polar(double r, double deg) { return r * glm::dvec2(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)); }
const glm::vec4 kWhite{1, 1, 1, 1}, kYellow{0.9f, 0.6f, 0.05f, 1};
} // namespace

Scene straightScene() {
    Scene s;
    s.source = "straight";
    s.markings.push_back({.name = "h", .points = {{-12, -6}, {12, -6}}, .width = 0.15, .color = kWhite});
    s.markings.push_back({.name = "d30", .points = {{-10, -3}, glm::dvec2(-10, -3) + polar(22, 30)}, .width = 0.5, .color = kWhite});
    s.markings.push_back({.name = "d77", .points = {{6, -8}, glm::dvec2(6, -8) + polar(16, 77)}, .width = 1.2, .color = kYellow});
    s.markings.push_back({.name = "corner", .points = {{-12, 4}, {-4, 9}, {-1, 1}}, .smooth = false, .width = 0.3, .color = kYellow});
    return s;
}

Scene curvedScene() {
    Scene s;
    s.source = "curved";
    Marking ring{.name = "ring", .closed = true, .width = 0.4, .color = kWhite};
    for (int i = 0; i < 8; ++i) ring.points.push_back(glm::dvec2(-4, 1) + polar(8, 45.0 * i + 10));
    s.markings.push_back(ring);
    s.markings.push_back({.name = "s", .points = {{-14, -9}, {-6, -6}, {2, -9}, {10, -6}, {15, -9}}, .width = 0.3, .color = kYellow});
    s.markings.push_back({.name = "bend", .points = {{6, 2}, {10, 3}, {12.5, 6}, {13, 11}}, .width = 0.6, .color = kYellow});
    return s;
}

Scene roundCapScene() {
    Scene s;
    s.source = "roundcap";
    for (int i = 0; i < 6; ++i) {
        glm::dvec2 c{-12 + 4.5 * i, 2.0 * std::sin(i)};
        s.markings.push_back({.name = "cap" + std::to_string(i), .points = {c, c + polar(2.0 + 0.4 * i, 25.0 * i)},
                              .width = 1.0 + 0.3 * i, .color = kWhite});
    }
    s.markings.push_back({.name = "dot", .points = {{0, -7}, {0.05, -7}}, .width = 2.5, .color = kYellow});
    return s;
}

Scene buttCapScene() {
    Scene s;
    s.source = "buttcap";
    for (int i = 0; i < 5; ++i) {
        double y = -8 + 3.5 * i;
        s.markings.push_back({.name = "bar" + std::to_string(i), .points = {{-12, y}, {-2, y}}, .smooth = false,
                              .width = 1.8, .cap = Cap::Butt, .color = kWhite});
    }
    s.markings.push_back({.name = "d45", .points = {{1, -8}, glm::dvec2(1, -8) + polar(12, 45)}, .width = 0.9, .cap = Cap::Butt, .color = kWhite});
    s.markings.push_back({.name = "d100", .points = {{12, -9}, glm::dvec2(12, -9) + polar(15, 100)}, .width = 0.9, .cap = Cap::Butt, .color = kYellow});
    s.markings.push_back({.name = "arc", .points = {{2, 6}, {7, 9}, {13, 8}}, .width = 0.5, .cap = Cap::Butt, .color = kYellow});
    return s;
}

Scene styledScene() {
    Scene s;
    s.source = "styled";
    s.markings.push_back({.name = "dashed", .points = {{-14, -8}, {14, -8}}, .width = 0.3, .cap = Cap::Butt,
                          .color = kWhite, .dashOn = 3, .dashOff = 2});
    s.markings.push_back({.name = "double", .points = {{-14, -4}, {-4, -2}, {6, -4}, {14, -3}}, .width = 0.25,
                          .color = kYellow, .lines = 2, .spacing = 0.6});
    s.markings.push_back({.name = "hold", .points = {{-6, 0}, {-6, 12}}, .smooth = false, .width = 0.3, .cap = Cap::Butt,
                          .color = kYellow, .dashOn = 1, .dashOff = 1, .lines = 2, .spacing = 0.6});
    Marking arc{.name = "dashed arc", .width = 0.4, .color = kWhite, .dashOn = 2.5, .dashOff = 1.5, .lines = 3, .spacing = 0.9};
    for (int i = 0; i <= 6; ++i) arc.points.push_back(glm::dvec2(4, 2) + polar(8, 20.0 + 20.0 * i));
    s.markings.push_back(arc);
    return s;
}

GroundMesh boxMesh(glm::dvec3 lo, glm::dvec3 hi, int material) {
    GroundMesh m{.name = "box", .material = material};
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
    const uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    for (const auto& f : faces) m.indices.insert(m.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    return m;
}

GroundMesh quadMesh(glm::dvec2 lo, glm::dvec2 hi, int material) {
    GroundMesh m{.name = "quad", .material = material};
    m.positions = {{lo.x, lo.y, 0}, {hi.x, lo.y, 0}, {hi.x, hi.y, 0}, {lo.x, hi.y, 0}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

Scene buildingScene() {
    Scene s;
    s.source = "building";
    s.materials = {{.color = {0.10f, 0.25f, 0.06f, 1}}, {.color = {0.45f, 0.45f, 0.42f, 1}}, {.color = {0.6f, 0.2f, 0.1f, 1}}};
    s.ground.push_back(quadMesh({-40, -40}, {40, 40}, 0));  // grass
    s.ground.push_back(quadMesh({-20, -10}, {20, 10}, 1));  // concrete pad, painted over the grass
    s.ground.push_back(boxMesh({-5, 2, 0}, {5, 12, 6}, 2)); // a building standing on the pad
    s.markings.push_back({.name = "line", .points = {{-18, 6}, {18, 6}}, .width = 1.0, .cap = Cap::Butt, .color = kYellow});
    s.markings.push_back({.name = "edge", .points = {{-18, -6}, {18, -6}}, .width = 0.5, .color = kWhite});
    return s;
}

std::string sceneFile(const std::string& name, const Scene& scene) {
    std::string path = outputDir("scene-" + name) + "/" + name + ".gltf";
    writeGltf(path, scene);
    return path;
}

} // namespace tarmac::test
