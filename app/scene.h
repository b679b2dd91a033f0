// The scene as loaded: markings as polylines in world metres (Z up, ground z = 0).
#pragma once
#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace tarmac {

// Bad input from the user (file or command line): exit code 2 with this one line.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class Cap { Round, Butt };

constexpr int kMaxParallelLines = 8;

struct Marking {
    std::string name;                // for messages: "mesh 'x' primitive 0"
    std::vector<glm::dvec2> points;  // world xy, metres
    std::vector<glm::dvec2> normals; // from the file, one per point, or empty
    bool closed = false;
    bool smooth = true;
    double width = 0.15;
    Cap cap = Cap::Round;
    glm::vec4 color{1, 1, 1, 1}; // linear RGB + opacity
    double dashOn = 0, dashOff = 0; // metres along the running chord length; 0 = solid
    int lines = 1;                  // parallel copies offset along the normal
    double spacing = 0;             // between the copies' centre lines, metres
};

struct Scene {
    std::string source; // file name, or "<built-in>"
    std::vector<Marking> markings;
    glm::vec3 skyColor{0.36f, 0.55f, 0.85f};    // linear
    glm::vec3 groundColor{0.05f, 0.05f, 0.055f}; // linear: dark asphalt
};

const char* capName(Cap cap);

// Throws InputError (prefixed with the scene's source) when a marking cannot be drawn:
// fewer than two distinct points, non-finite numbers, non-positive width, a dash with a
// zero period, parallel copies that would overlap.
void validateScene(const Scene& scene);

} // namespace tarmac
