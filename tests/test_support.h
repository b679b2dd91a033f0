// Helpers for tests that run build/tarmac as a user would.
#pragma once
#include <string>
#include <vector>

#include "scene.h"

namespace tarmac::test {

struct RunResult {
    int exitCode = -1;
    std::string out, err;
};

// Runs build/tarmac with the arguments (shell-quoted) and captures both streams.
RunResult runTarmac(const std::vector<std::string>& args);

// A fresh directory under the build tree's test-output/ for one test.
std::string outputDir(const std::string& name);

std::string sourcePath(const std::string& relative);

// Lines of text, without empty trailing ones.
std::vector<std::string> lines(const std::string& text);

// Asserts the run was validated: layer active and zero errors.
void expectValidated(const RunResult& r);

std::string base64(const std::vector<unsigned char>& bytes);

// A one-primitive glTF (JSON text) with float VEC3 positions in a data URI; the extras
// and transform are spliced in as JSON fragments.
std::string lineGltf(const std::vector<float>& xyz, int mode, const std::string& primitiveExtras = "",
                     const std::string& nodeExtras = "", const std::string& nodeTransform = "");

} // namespace tarmac::test
