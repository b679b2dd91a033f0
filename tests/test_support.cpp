#include "test_support.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare/image_compare.h"

namespace tarmac::test {

namespace {
std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
} // namespace

std::string outputDir(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(TARMAC_TEST_OUTPUT) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string sourcePath(const std::string& relative) { return std::string(TARMAC_SOURCE_DIR) + "/" + relative; }

ImageDiff compareImages(const PngImage& a, const PngImage& b, PngImage* diff) {
    // The gate `tarmac compare` applies (compare/image_compare.h): one gate for both.
    ImageDiff d;
    if (a.width != b.width || a.height != b.height || a.channels != b.channels || a.bitDepth != b.bitDepth) return d;
    CompareGate gate{kChannelTolerance, kAllowedFraction};
    ImageComparison c = tarmac::compareImages(a, b, gate);
    d.differing = c.differing;
    d.fraction = c.fraction;
    d.worst = int(std::ceil(c.worst));
    if (diff) *diff = diffImage(a, b, gate);
    return d;
}

RunResult runTarmac(const std::vector<std::string>& args, const std::string& prefix) {
    return runProgram(TARMAC_EXE, args, prefix);
}

RunResult runProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& prefix) {
    static int counter = 0;
    std::string base = std::string(TARMAC_TEST_OUTPUT) + "/run-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    // Every run is pinned to lavapipe under the validation layer, with its synchronization
    // validation (within a command buffer and across submissions; this layer version
    // reads the enables from VK_LAYER_ENABLES), however the test binary itself was
    // started. Validation.* proves these settings take effect.
    std::string cmd = "env VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
                      " VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation"
                      " VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT:"
                      "VALIDATION_CHECK_ENABLE_SYNCHRONIZATION_VALIDATION_QUEUE_SUBMIT"
                      " NODEVICE_SELECT=1 LVP_POISON_MEMORY=true " +
                      prefix + " " + quote(exe);
    for (const std::string& a : args) cmd += " " + quote(a);
    cmd += " >" + quote(base + ".out") + " 2>" + quote(base + ".err") + " </dev/null";
    int status = std::system(cmd.c_str());
    RunResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    std::filesystem::remove(base + ".out");
    std::filesystem::remove(base + ".err");
    return r;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    while (!out.empty() && out.back().empty()) out.pop_back();
    return out;
}

std::vector<std::string> messageLines(const std::string& err) {
    std::vector<std::string> out;
    for (const std::string& l : lines(err))
        if (l.rfind("tarmac: ", 0) == 0) out.push_back(l);
    return out;
}

void expectValidated(const RunResult& r) {
    EXPECT_NE(r.err.find("validation layer: active"), std::string::npos)
        << "the Khronos validation layer is not loaded: install vulkan-validationlayers\n" << r.err;
    EXPECT_NE(r.err.find("validation errors: 0"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("validation error:"), std::string::npos) << r.err;
}

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t v = uint32_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= uint32_t(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= bytes[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

std::string lineGltf(const std::vector<float>& xyz, int mode, const std::string& primitiveExtras,
                     const std::string& nodeExtras, const std::string& nodeTransform, const std::vector<float>& normals) {
    std::vector<unsigned char> bytes((xyz.size() + normals.size()) * 4);
    std::memcpy(bytes.data(), xyz.data(), xyz.size() * 4);
    if (!normals.empty()) std::memcpy(bytes.data() + xyz.size() * 4, normals.data(), normals.size() * 4);
    std::string extras = primitiveExtras.empty() ? "" : ", \"extras\": " + primitiveExtras;
    std::string nextras = nodeExtras.empty() ? "" : ", \"extras\": " + nodeExtras;
    std::string count = std::to_string(xyz.size() / 3), positionBytes = std::to_string(xyz.size() * 4);
    std::string normalAttribute = normals.empty() ? "" : ", \"NORMAL\": 1";
    std::string normalAccessor = normals.empty() ? "" : R"(, {"bufferView": 1, "componentType": 5126, "type": "VEC3", "count": )" + count + "}";
    std::string normalView = normals.empty() ? "" : R"(, {"buffer": 0, "byteOffset": )" + positionBytes +
                                                        R"(, "byteLength": )" + std::to_string(normals.size() * 4) + "}";
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0)" + nodeTransform + nextras + R"(}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0)" + normalAttribute + R"(}, "mode": )" + std::to_string(mode) +
           extras + R"(, "material": 0}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.5, 0.25, 1.0]}}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": )" + count + "}" + normalAccessor + R"(],
      "bufferViews": [{"buffer": 0, "byteLength": )" + positionBytes + "}" + normalView + R"(],
      "buffers": [{"byteLength": )" + std::to_string(bytes.size()) +
           R"(, "uri": "data:application/octet-stream;base64,)" + base64(bytes) + R"("}]})";
}

} // namespace tarmac::test
