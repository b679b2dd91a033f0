// Loader tests: the shared public glTF files, hand-made files for each rule of the
// format's mapping, and round trips through the writer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "marking/curve.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_writer.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {

const std::string kTestData = test::sourcePath("tests/data/gltf");

std::string writeTemp(const std::string& name, const std::string& text) {
    std::string dir = test::outputDir("loader-" + name);
    std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST(Loader, YUpBecomesZUpAndStyleComesFromExtras) {
    // glTF (x, y, z) is world (x, -z, y); points projected onto the ground.
    std::string p = writeTemp("style.gltf", test::lineGltf({1, 5, -2, 4, 0, -6, 9, 1, 3}, 3,
                                                     R"({"width": 0.4, "cap": "butt"})", R"({"smooth": false})"));
    Scene s = loadGltf(p);
    ASSERT_EQ(s.markings.size(), 1u);
    const Marking& m = s.markings[0];
    ASSERT_EQ(m.points.size(), 3u);
    EXPECT_EQ(m.points[0], glm::dvec2(1, 2));
    EXPECT_EQ(m.points[1], glm::dvec2(4, 6));
    EXPECT_EQ(m.points[2], glm::dvec2(9, -3));
    EXPECT_DOUBLE_EQ(m.width, 0.4);
    EXPECT_EQ(m.cap, Cap::Butt);
    EXPECT_FALSE(m.smooth);                       // from the node, since the primitive has none
    EXPECT_EQ(m.color, glm::vec4(1, 0.5f, 0.25f, 1));
}

TEST(Loader, ModesAndNodeTransforms) {
    std::vector<float> square = {0, 0, 0, 10, 0, 0, 10, 0, -10, 0, 0, -10};
    Scene loop = loadGltf(writeTemp("loop.gltf", test::lineGltf(square, 2)));
    ASSERT_EQ(loop.markings.size(), 1u);
    EXPECT_TRUE(loop.markings[0].closed);
    Scene lines = loadGltf(writeTemp("lines.gltf", test::lineGltf(square, 1)));
    EXPECT_EQ(lines.markings.size(), 2u); // LINES: a 2-point strip per pair
    // Translation by (100, 0, -50) in glTF is world (+100, +50); a 90 degree turn about
    // glTF +Y (world +Z) maps glTF +X to glTF -Z, i.e. world +Y.
    Scene moved = loadGltf(writeTemp("moved.gltf", test::lineGltf({1, 0, 0, 2, 0, 0}, 3, "", "",
        R"(, "translation": [100, 0, -50], "rotation": [0, 0.70710678, 0, 0.70710678])")));
    ASSERT_EQ(moved.markings.size(), 1u);
    EXPECT_NEAR(moved.markings[0].points[0].x, 100, 1e-6);
    EXPECT_NEAR(moved.markings[0].points[0].y, 51, 1e-6);
    EXPECT_NEAR(moved.markings[0].points[1].y, 52, 1e-6);
}

TEST(Loader, MeshPrimitiveModesSample) {
    Scene s = loadGltf(kTestData + "/MeshPrimitiveModes_embedded.gltf");
    // LINES (7 points: refused? no - it has indices) LINE_LOOP and LINE_STRIP meshes load;
    // points and triangles are skipped with a warning.
    EXPECT_GE(s.markings.size(), 3u);
    bool anyClosed = false;
    for (const Marking& m : s.markings) anyClosed |= m.closed;
    EXPECT_TRUE(anyClosed);
}

TEST(Loader, WriterRoundTrip) {
    Scene s;
    s.markings.push_back({.name = "arc", .points = {{0, 0}, {10, 3}, {20, 0}}, .width = 0.3, .color = {0.8f, 0.6f, 0.1f, 1}});
    s.markings.push_back({.name = "bar", .points = {{0, 10}, {30, 10}}, .closed = false, .smooth = false, .width = 1.8, .cap = Cap::Butt});
    s.markings.push_back({.name = "ring", .points = {{0, 0}, {5, 5}, {0, 10}, {-5, 5}}, .closed = true});
    std::string path = test::outputDir("writer") + "/scene.gltf";
    writeGltf(path, s);
    Scene back = loadGltf(path);
    ASSERT_EQ(back.markings.size(), s.markings.size());
    for (size_t i = 0; i < s.markings.size(); ++i) {
        EXPECT_EQ(back.markings[i].points.size(), s.markings[i].points.size());
        for (size_t k = 0; k < s.markings[i].points.size(); ++k)
            EXPECT_NEAR(glm::length(back.markings[i].points[k] - s.markings[i].points[k]), 0, 1e-5);
        EXPECT_FLOAT_EQ(float(back.markings[i].width), float(s.markings[i].width));
        EXPECT_EQ(back.markings[i].cap, s.markings[i].cap);
        EXPECT_EQ(back.markings[i].smooth, s.markings[i].smooth);
        EXPECT_EQ(back.markings[i].closed, s.markings[i].closed);
        EXPECT_EQ(back.markings[i].color, s.markings[i].color);
    }
}

struct BadCase {
    std::string name, text, expect;
};

TEST(Loader, RefusesBadInputWithAClearMessage) {
    float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<BadCase> cases = {
        {"one_point.gltf", test::lineGltf({0, 0, 0}, 3), "at least two points"},
        {"nan.gltf", test::lineGltf({0, 0, 0, nan, 0, 1}, 3), "not a finite number"},
        {"inf.gltf", test::lineGltf({0, 0, 0, 1, 0, inf}, 3), "not a finite number"},
        {"cap.gltf", test::lineGltf({0, 0, 0, 1, 0, 1}, 3, R"({"cap": "square"})"), "unknown cap 'square'"},
        {"width.gltf", test::lineGltf({0, 0, 0, 1, 0, 1}, 3, R"({"width": 0})"), "width"},
        {"odd_lines.gltf", test::lineGltf({0, 0, 0, 1, 0, 1, 2, 0, 2}, 1), "even number"},
        {"not_gltf.gltf", "this is not json", "not a valid glTF file"},
    };
    for (const BadCase& c : cases) {
        std::string path = writeTemp(c.name, c.text);
        try {
            loadGltf(path);
            ADD_FAILURE() << c.name << " was accepted";
        } catch (const InputError& e) {
            std::string what = e.what();
            EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
            EXPECT_NE(what.find(c.expect), std::string::npos) << c.name << ": " << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
    }
    EXPECT_THROW(loadGltf("/nonexistent/file.gltf"), InputError);
}

TEST(Loader, EverySharedFileLoadsOrIsRefusedCleanly) {
    // Public valid and broken files: each must load or throw InputError, never crash.
    int loaded = 0, refused = 0;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(kTestData)) {
        std::string ext = e.path().extension().string();
        if (ext != ".gltf" && ext != ".glb") continue;
        try {
            loadGltf(e.path().string());
            ++loaded;
        } catch (const InputError& err) {
            ++refused;
            EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos) << err.what();
        }
    }
    EXPECT_GT(loaded, 3);
    EXPECT_GT(refused, 3);
}
