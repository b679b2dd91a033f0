// Helpers for tests that run build/tarmac as a user would.
#pragma once
#include <string>
#include <vector>

#include "scene/image_io.h"
#include "scene/scene.h"

namespace tarmac::test {

struct RunResult {
    int exitCode = -1;
    std::string out, err;
};

// Runs build/tarmac with the arguments (shell-quoted) and captures both streams.
// `prefix` goes before the program (a shell fragment: an environment change, with_xvfb.sh).
RunResult runTarmac(const std::vector<std::string>& args, const std::string& prefix = "");
// The same for another program (a test's own Vulkan probe), under the same settings.
RunResult runProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& prefix = "");

// The golden gate: a pixel differs when any colour channel is off by more than
// kChannelTolerance; images match when at most kAllowedFraction of pixels differ.
constexpr int kChannelTolerance = 2;
constexpr double kAllowedFraction = 0.002;
struct ImageDiff {
    size_t differing = 0;
    double fraction = 1;
    int worst = 255;
};
ImageDiff compareImages(const PngImage& a, const PngImage& b, PngImage* diffImage = nullptr);

// A fresh directory under the build tree's test-output/ for one test.
std::string outputDir(const std::string& name);

std::string sourcePath(const std::string& relative);

// Lines of text, without empty trailing ones.
std::vector<std::string> lines(const std::string& text);

// The lines tarmac itself printed on stderr ("tarmac: ..."), not the device banner.
std::vector<std::string> messageLines(const std::string& err);

// Asserts the run was validated: layer active and zero errors.
void expectValidated(const RunResult& r);

std::string base64(const std::vector<unsigned char>& bytes);

// A one-primitive glTF (JSON text) with float VEC3 positions in a data URI; the extras
// and transform are spliced in as JSON fragments. `normals`, when given, become the
// primitive's NORMAL attribute (one VEC3 per position).
std::string lineGltf(const std::vector<float>& xyz, int mode, const std::string& primitiveExtras = "",
                     const std::string& nodeExtras = "", const std::string& nodeTransform = "",
                     const std::vector<float>& normals = {});

} // namespace tarmac::test
