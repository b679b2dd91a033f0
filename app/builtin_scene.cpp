#include "builtin_scene.h"

#include <cmath>

namespace tarmac {

namespace {
const glm::vec4 kWhite{0.85f, 0.85f, 0.82f, 1};
const glm::vec4 kYellow{0.80f, 0.55f, 0.05f, 1};

Marking bar(glm::dvec2 a, glm::dvec2 b, double width, glm::vec4 color, const std::string& name) {
    return Marking{.name = name, .points = {a, b}, .smooth = false, .width = width, .cap = Cap::Butt, .color = color};
}
} // namespace

Scene builtinScene() {
    Scene s;
    s.source = "<built-in>";
    // Runway along +x, threshold at x = 0, 45 m wide: eight threshold bars 30 m long.
    for (int i = 0; i < 8; ++i) {
        double y = (i < 4 ? -1 : 1) * (3.0 + 4.0 * (i % 4));
        s.markings.push_back(bar({6, y}, {36, y}, 1.8, kWhite, "threshold bar " + std::to_string(i)));
    }
    // Side stripes and centreline stripes (36 m on, 24 m off).
    s.markings.push_back(bar({0, -21.6}, {400, -21.6}, 0.9, kWhite, "side stripe south"));
    s.markings.push_back(bar({0, 21.6}, {400, 21.6}, 0.9, kWhite, "side stripe north"));
    for (double x = 60; x + 36 <= 400; x += 60)
        s.markings.push_back(bar({x, 0}, {x + 36, 0}, 0.9, kWhite, "centreline stripe"));
    // A lead-off turning north from the centreline, smoothed from a few points of a
    // quarter circle, onto a taxiway centreline at y = 90.
    Marking leadOff{.name = "lead-off", .width = 0.15, .color = kYellow};
    for (int i = 0; i <= 4; ++i) {
        double a = M_PI / 2 * i / 4.0;
        leadOff.points.push_back({150 + 60 * std::sin(a), 60 - 60 * std::cos(a)});
    }
    leadOff.points.push_back({210, 90});
    s.markings.push_back(leadOff);
    s.markings.push_back(Marking{.name = "taxiway centreline", .points = {{100, 90}, {400, 90}}, .width = 0.15, .color = kYellow});
    return s;
}

} // namespace tarmac
