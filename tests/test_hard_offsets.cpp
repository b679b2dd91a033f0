// Issue 8's far-from-origin scenes: the same markings moved 1e5 and 1e6 m from the
// origin, by a node translation and in the positions themselves, seen by a camera moved
// the same way, give the unshifted image within the golden tolerance. The points lie on a
// 1/16 m lattice, which float32 positions hold exactly up to 2^20 m, so any difference is
// the renderer's and not the file's.
#include <gtest/gtest.h>

#include "hard_case_support.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::test;

namespace {

const std::vector<glm::dvec2> kPoints = {{-12, -6}, {-4, 3}, {4, -3}, {12, 6}, {14, 0}};
const Camera kView{{0.3125, -6, 24}, {0, 0, 0}, 45};
const char* kExtras = R"({"width": 0.5})";

void expectSameImage(const std::string& name, const std::string& shiftedGltf, glm::dvec2 shift) {
    // Each test renders its own base, in its own directory: ctest runs them in parallel.
    Rendered base = renderHardCase(name + "-base", lineGltf(gltfGround(kPoints), 3, kExtras), kView, 128, 96);
    Camera moved = kView;
    moved.eye += glm::dvec3(shift, 0), moved.target += glm::dvec3(shift, 0);
    Rendered shifted = renderHardCase(name, shiftedGltf, moved, 128, 96);
    expectMatchesReference(shifted, name, 831);
    ImageDiff d = compareImages(base.colour, shifted.colour);
    EXPECT_LE(d.fraction, kAllowedFraction) << name << ": " << d.differing << " pixels differ, worst by " << d.worst;
}

void byTranslation(const std::string& name, double offset) {
    char t[128];
    // glTF is Y up: world (x, y) is glTF (x, 0, -y).
    std::snprintf(t, sizeof t, R"(, "translation": [%.17g, 0, %.17g])", offset, -offset);
    expectSameImage(name, lineGltf(gltfGround(kPoints), 3, kExtras, "", t), {offset, offset});
}

void inPositions(const std::string& name, double offset) {
    std::vector<glm::dvec2> moved;
    for (glm::dvec2 p : kPoints) moved.push_back(p + glm::dvec2(offset));
    expectSameImage(name, lineGltf(gltfGround(moved), 3, kExtras), {offset, offset});
}

} // namespace

TEST(HardOffset, NodeTranslation1e5m) { byTranslation("translated-1e5", 1e5); }
TEST(HardOffset, NodeTranslation1e6m) { byTranslation("translated-1e6", 1e6); }
TEST(HardOffset, Positions1e5m) { inPositions("positions-1e5", 1e5); }
TEST(HardOffset, Positions1e6m) { inPositions("positions-1e6", 1e6); }
