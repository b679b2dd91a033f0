// Hostile and malformed glTF: every file is refused with one line naming it, and nothing
// reads past a buffer. These tests also run under AddressSanitizer and UBSan
// (tarmac_loader_sanitized_tests).
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "scene/texture_fit.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {

const std::string kTestData = test::sourcePath("tests/data/gltf");

// A glTF with one primitive whose accessor, view and buffer numbers are given directly.
std::string rawGltf(int mode, size_t count, size_t viewLength, size_t bufferBytes, const std::string& extra = "",
                    size_t viewOffset = 0, size_t stride = 0, const std::string& indices = "") {
    std::vector<unsigned char> bytes(bufferBytes, 0);
    std::string strideJson = stride ? ", \"byteStride\": " + std::to_string(stride) : "";
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": )" + std::to_string(mode) + indices +
           extra + R"(}]}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": )" + std::to_string(count) +
           R"(}, {"bufferView": 0, "componentType": 5125, "type": "SCALAR", "count": 3}],
      "bufferViews": [{"buffer": 0, "byteOffset": )" + std::to_string(viewOffset) + R"(, "byteLength": )" +
           std::to_string(viewLength) + strideJson + R"(}],
      "buffers": [{"byteLength": )" + std::to_string(bufferBytes) +
           R"(, "uri": "data:application/octet-stream;base64,)" + test::base64(bytes) + R"("}]})";
}

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
    std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

void expectRefused(const std::string& path, const std::string& mention) {
    try {
        loadGltf(path);
        ADD_FAILURE() << path << " was accepted";
    } catch (const InputError& e) {
        std::string what = e.what();
        EXPECT_EQ(what.rfind(path, 0), 0u) << what;
        EXPECT_NE(what.find(mention), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos);
    }
}

} // namespace

TEST(Hostile, RangesAndCounts) {
    std::string d = test::outputDir("hostile-ranges");
    expectRefused(write(d, "overrun.gltf", rawGltf(3, 100, 36, 36)), "runs past the end of its buffer view");
    expectRefused(write(d, "view_past_buffer.gltf", rawGltf(3, 3, 36, 36, "", 24)), "runs past the end of its buffer");
    expectRefused(write(d, "stride.gltf", rawGltf(3, 3, 36, 36, "", 0, 8)), "byteStride");
    expectRefused(write(d, "tri_count.gltf", rawGltf(4, 4, 48, 48)), "multiple of 3");
    expectRefused(write(d, "strip_short.gltf", rawGltf(5, 2, 24, 24)), "at least 3");
    expectRefused(write(d, "bad_index.gltf", rawGltf(4, 3, 36, 36, "", 0, 0, ", \"indices\": 7")), "out of bounds");
    // A count that no buffer could hold is refused before anything is allocated for it.
    expectRefused(write(d, "huge_count.gltf", rawGltf(3, size_t(1) << 40, 36, 36)), "too large");
    expectRefused(write(d, "mode.gltf", rawGltf(9, 3, 36, 36)), "mode");
}

TEST(Hostile, StylesThatCannotBeDrawn) {
    std::string d = test::outputDir("hostile-styles");
    std::vector<float> two = {0, 0, 0, 5, 0, 5};
    struct Case { const char* name; const char* extras; const char* mention; } cases[] = {
        {"zero_width.gltf", R"({"width": 0})", "width"},
        {"negative_width.gltf", R"({"width": -1})", "width"},
        {"zero_period.gltf", R"({"dash": [0, 0]})", "zero period"},
        {"no_paint.gltf", R"({"dash": [0, 3]})", "on > 0"},
        {"dash_shape.gltf", R"({"dash": [1]})", "[on, off]"},
        {"lines_zero.gltf", R"({"lines": 0})", "lines"},
        {"lines_frac.gltf", R"({"lines": 1.5})", "lines"},
        {"spacing.gltf", R"({"lines": 2, "spacing": 0.05})", "spacing"},
        {"smooth_type.gltf", R"({"smooth": "yes"})", "smooth"},
    };
    for (const Case& c : cases) expectRefused(write(d, c.name, test::lineGltf(two, 3, c.extras)), c.mention);
}

TEST(Hostile, NonFiniteNumbers) {
    std::string d = test::outputDir("hostile-finite");
    float inf = std::numeric_limits<float>::infinity();
    expectRefused(write(d, "inf_line.gltf", test::lineGltf({0, 0, 0, inf, 0, 0}, 3)), "not a finite number");
    expectRefused(write(d, "inf_ground.gltf", test::lineGltf({0, 0, 0, 1, 0, 0, 0, 0, inf}, 4)), "not a finite number");
    expectRefused(write(d, "huge_scale.gltf", test::lineGltf({0, 0, 0, 1, 0, 0}, 3, "", "", R"(, "scale": [1e300, 1e300, 1e300])")),
                  "outside");
}

TEST(Hostile, FuzzFindingsStayFixed) {
    // Found by the fuzz target: tinygltf threw std::out_of_range out of its loader for a
    // GLB whose buffer has no data.
    const char* cases[] = {
        "Z2xURgIAAACAAAAAYAAAAEpTT057ImFzc2V0Ijp7InZlcnNpb24iOiIyLjAifSwiYnVmZmVycyI6W3siYnl0ZUxlbmd0aCI6MCwidX5pIjoiZGF0YTph"
        "cHBsaWNhdGlvbi9nbHRmLWJ1ZmZlciwwIn1dfSAEAAAAQklOAP////8=",
    };
    auto decode = [](const std::string& b64) {
        std::string table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::vector<unsigned char> out;
        uint32_t acc = 0;
        int bits = 0;
        for (char c : b64) {
            if (c == '=') break;
            acc = (acc << 6) | uint32_t(table.find(c));
            bits += 6;
            if (bits >= 8) out.push_back(uint8_t(acc >> (bits -= 8)));
        }
        return out;
    };
    for (const char* c : cases) EXPECT_THROW(loadGltfFromMemory(decode(c), "fuzz-finding", "/nonexistent"), InputError);
}

TEST(Hostile, PublicBoundsCheckingFilesAreRefused) {
    for (const char* f : {"integer-out-of-bounds.gltf", "invalid-buffer-index.gltf", "invalid-buffer-view-index.gltf",
                          "invalid-primitive-indices.gltf"})
        EXPECT_THROW(loadGltf(kTestData + "/tinygltf/BoundsChecking/" + f), InputError) << f;
}

TEST(Hostile, SizeLimits) {
    std::string d = test::outputDir("hostile-limits");
    // A sparse file just over the file limit: refused before anything is read.
    std::string big = d + "/big.glb";
    { std::ofstream(big).put('g'); }
    fs::resize_file(big, kMaxFileBytes + 1);
    expectRefused(big, "limit");
    // A LINES primitive with more points than the scene limit, from an external buffer.
    size_t points = kMaxScenePoints + 2;
    std::string bin = d + "/points.bin";
    { std::ofstream(bin).put('\0'); }
    fs::resize_file(bin, points * 12);
    std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 1}]}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": )" + std::to_string(points) + R"(}],
      "bufferViews": [{"buffer": 0, "byteLength": )" + std::to_string(points * 12) + R"(}],
      "buffers": [{"byteLength": )" + std::to_string(points * 12) + R"(, "uri": "points.bin"}]})";
    expectRefused(write(d, "many_points.gltf", json), "too large");
}

namespace {

// A glTF whose node i lists children[i]; node 0 carries a two-point line, and the
// scene's roots are given as JSON ("" for a file without scenes).
std::string nodeGraphGltf(const std::vector<std::vector<int>>& children, const std::string& roots) {
    std::string nodes;
    for (size_t i = 0; i < children.size(); ++i) {
        std::string list;
        for (int c : children[i]) list += (list.empty() ? "" : ", ") + std::to_string(c);
        nodes += std::string(i ? ", " : "") + "{\"children\": [" + list + "]" +
                 (i == 0 ? ", \"mesh\": 0" : "") + "}";
    }
    std::vector<float> line = {0, 0, 0, 5, 0, 5};
    std::vector<unsigned char> bytes(line.size() * 4);
    std::memcpy(bytes.data(), line.data(), bytes.size());
    return R"({"asset": {"version": "2.0"}, )" + (roots.empty() ? "" : R"("scenes": [{"nodes": )" + roots + "}], ") +
           R"("nodes": [)" + nodes + R"(],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 3}]}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 2}],
      "bufferViews": [{"buffer": 0, "byteLength": 24}],
      "buffers": [{"byteLength": 24, "uri": "data:application/octet-stream;base64,)" + test::base64(bytes) + R"("}]})";
}

} // namespace

TEST(Hostile, NodeGraphsThatAreNotTreesAreRefused) {
    std::string d = test::outputDir("hostile-nodes");
    // 40 nodes, each listing the next one twice: walked as a tree, 2^40 visits, which would
    // not end within the suite's timeout. The refusal names the node listed twice, so the
    // loader found it before walking anything.
    std::vector<std::vector<int>> doubled(40);
    for (int i = 0; i + 1 < 40; ++i) doubled[size_t(i)] = {i + 1, i + 1};
    expectRefused(write(d, "doubled.gltf", nodeGraphGltf(doubled, "[0]")), "node 1 ");

    struct Case { const char* name; std::vector<std::vector<int>> children; const char* roots; const char* mention; } cases[] = {
        {"two_parents.gltf", {{2}, {2}, {}}, "[0, 1]", "node 2 "},
        {"root_is_child.gltf", {{1}, {}}, "[0, 1]", "node 1 "},
        {"self_child.gltf", {{0}}, "[0]", "node 0 "},
        {"unreachable_cycle.gltf", {{1}, {0}, {}}, "[2]", "cycle"},
        {"cycle_without_scene.gltf", {{1}, {2}, {0}}, "", "cycle"},
        {"root_twice.gltf", {{}}, "[0, 0]", "node 0 "},
        {"missing_child.gltf", {{5}, {}}, "[0]", "node 5 "},
    };
    for (const Case& c : cases) expectRefused(write(d, c.name, nodeGraphGltf(c.children, c.roots)), c.mention);

    // A proper tree (0 -> 1 -> 2, 0 -> 3 -> 4 carrying the mesh) still loads.
    Scene s = loadGltf(write(d, "tree.gltf", nodeGraphGltf({{1, 3}, {2}, {}, {4}, {}}, "[0]")));
    EXPECT_EQ(s.markings.size(), 1u);
}

TEST(Hostile, AccessorsWithoutDataCountAgainstTheLimit) {
    // 1.5 KB: ten triangle primitives whose POSITION accessors have no buffer view (all
    // zeros, nothing in the file) of a quarter of the limit each, with three real indices.
    // Every element counts, so this is refused before any of it is allocated.
    std::string d = test::outputDir("hostile-dataless");
    size_t count = kMaxScenePoints / 4;
    std::string prims, accessors;
    for (int i = 0; i < 10; ++i) {
        prims += std::string(i ? ", " : "") + R"({"attributes": {"POSITION": )" + std::to_string(i + 1) +
                 R"(}, "indices": 0, "mode": 4})";
        accessors += R"(, {"componentType": 5126, "type": "VEC3", "count": )" + std::to_string(count) + "}";
    }
    std::vector<unsigned char> idx(12, 0);
    std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [)" + prims + R"(]}],
      "accessors": [{"bufferView": 0, "componentType": 5125, "type": "SCALAR", "count": 3})" + accessors + R"(],
      "bufferViews": [{"buffer": 0, "byteLength": 12}],
      "buffers": [{"byteLength": 12, "uri": "data:application/octet-stream;base64,)" + test::base64(idx) + R"("}]})";
    ASSERT_LT(json.size(), 2048u);
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    expectRefused(write(d, "dataless.gltf", json), "too large");
    getrusage(RUSAGE_SELF, &after);
    // Peak resident memory (KiB) grows by less than one primitive's positions would take.
    EXPECT_LT(after.ru_maxrss - before.ru_maxrss, long(count * sizeof(glm::dvec3) / 1024)) << "KiB";
}

TEST(Hostile, BrokenPngsAreRefused) {
    // libpng reports these by longjmp from inside the row loop: under the sanitizers this
    // also proves the jump skips no C++ destructor (a skipped one leaks, and LSan says so).
    std::string d = test::outputDir("hostile-png");
    PngImage img{64, 64, 4, 8, {}};
    uint32_t state = 12345;
    for (int i = 0; i < 64 * 64 * 4; ++i) img.samples.push_back(uint16_t((state = state * 1664525u + 1013904223u) >> 24));
    writePng(d + "/good.png", img);
    EXPECT_EQ(readPng(d + "/good.png").samples, img.samples);
    std::ifstream in(d + "/good.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto refused = [&](const std::string& name, const std::string& content) {
        std::string path = d + "/" + name;
        std::ofstream(path, std::ios::binary) << content;
        try {
            readPng(path);
            ADD_FAILURE() << name << " was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
        }
    };
    refused("truncated_rows.png", bytes.substr(0, bytes.size() / 2));
    std::string corrupt = bytes;
    for (size_t i = 200; i < 260; ++i) corrupt[i] = char(corrupt[i] ^ 0x5a);
    refused("corrupt_rows.png", corrupt);
    refused("truncated_header.png", bytes.substr(0, 20));
    refused("not_png.png", "hello");
}

TEST(Hostile, TexturesBeyondTheDeviceLimitShrinkToFit) {
    // The renderer fits textures to maxImageDimension2D with this (lavapipe: 16384; the
    // sizes here are a tenth of the binary test's, for speed under the sanitizers).
    Texture wide;
    wide.width = 2000, wide.height = 2;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2000; ++x) wide.rgba.insert(wide.rgba.end(), {uint8_t(x < 1000 ? 255 : 0), 0, 0, 255});
    Texture fitted = fitTexture(wide, 1638);
    EXPECT_EQ(fitted.width, 1638);
    EXPECT_EQ(fitted.height, 2); // 1.64 rounds to 2: the aspect as close as whole pixels allow
    ASSERT_EQ(fitted.rgba.size(), size_t(1638) * 2 * 4);
    EXPECT_EQ(fitted.rgba[0], 255);             // west stays red
    EXPECT_EQ(fitted.rgba[1637 * 4], 0);        // east stays black
    EXPECT_EQ(fitted.rgba[1637 * 4 + 3], 255);  // opaque
    Texture tall;
    tall.width = 1, tall.height = 2000;
    tall.rgba.assign(size_t(2000) * 4, 128);
    tall.wrapS = gl::kClampToEdge;
    Texture t = fitTexture(tall, 1638);
    EXPECT_EQ(t.width, 1);
    EXPECT_EQ(t.height, 1638);
    EXPECT_EQ(t.wrapS, gl::kClampToEdge);
    EXPECT_EQ(fitTexture(tall, 2000).rgba, tall.rgba); // already fits: unchanged
}
