#include "hard_case_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "marking/curve.h"
#include "reference/coverage_error.h"
#include "reference/reference.h"
#include "scene/gltf_loader.h"
#include "test_support.h"

namespace tarmac::test {

namespace {

int srgb8(float linear) {
    double c = std::clamp(double(linear), 0.0, 1.0);
    double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    return int(std::lround(255 * s));
}

// Every pixel is sky, ground, or a region or marking composited over the ground by a coverage in
// [0, 1]: each channel lies between the smallest and largest of those colours.
void expectColoursInRange(const PngImage& img, const Scene& scene, const std::string& name) {
    std::vector<glm::vec3> colours = {scene.skyColor, scene.groundColor};
    for (const Marking& m : scene.markings) colours.push_back(glm::vec3(m.color));
    for (const GroundMaterial& g : scene.materials) colours.push_back(glm::vec3(g.color));
    for (const Region& r : scene.regions) colours.push_back(glm::vec3(r.color));
    int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
    for (glm::vec3 c : colours)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], srgb8(c[k])), hi[k] = std::max(hi[k], srgb8(c[k]));
    size_t bad = 0, first = 0;
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
        for (int k = 0; k < 3; ++k) {
            int v = img.samples[i * img.channels + k];
            if (v < lo[k] - 3 || v > hi[k] + 3) {
                if (!bad++) first = i;
                break;
            }
        }
    EXPECT_EQ(bad, 0u) << name << ": colour pixels outside every mix of the scene's colours (NaN or Inf coverage?), first at "
                       << first % img.width << "," << first / img.width;
}

} // namespace

std::vector<float> gltfGround(const std::vector<glm::dvec2>& points) {
    std::vector<float> out;
    for (glm::dvec2 p : points) out.insert(out.end(), {float(p.x), 0.0f, float(-p.y)});
    return out;
}

std::vector<float> gltfNormals(const std::vector<glm::dvec2>& normals) {
    std::vector<float> out;
    for (glm::dvec2 n : normals) out.insert(out.end(), {float(n.x), 0.0f, float(-n.y)});
    return out;
}

std::string cameraArgument(glm::dvec3 v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g", v.x, v.y, v.z);
    return buf;
}

Rendered renderHardCase(const std::string& name, const std::string& gltf, const Camera& cam, int width, int height,
                        const std::string& prefix, const std::vector<std::string>& extraArgs) {
    Rendered r;
    // Per test as well: two tests of one case run as two processes, perhaps at once (ctest -j).
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string dir = outputDir("hard-" + name + (test ? std::string("-") + test->name() : std::string()));
    std::string file = dir + "/" + name + ".gltf";
    std::ofstream(file) << gltf;
    std::vector<std::string> common = {"render", file, "--eye", cameraArgument(cam.eye), "--target",
                                       cameraArgument(cam.target), "--fov", std::to_string(cam.fovDeg), "--size",
                                       std::to_string(width) + "x" + std::to_string(height)};
    common.insert(common.end(), extraArgs.begin(), extraArgs.end());
    std::vector<std::string> coverage = common, colour = common;
    coverage.insert(coverage.end(), {"--coverage", "--out", dir + "/coverage.png"});
    colour.insert(colour.end(), {"--out", dir + "/colour.png"});
    auto start = std::chrono::steady_clock::now();
    RunResult a = runTarmac(coverage, prefix);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(a.exitCode, 0) << a.err;
    RunResult b = runTarmac(colour, prefix);
    EXPECT_EQ(b.exitCode, 0) << b.err;
    if (a.exitCode != 0 || b.exitCode != 0) return r;
    expectValidated(a);
    expectValidated(b);
    r.coverage = readPng(dir + "/coverage.png");
    r.colour = readPng(dir + "/colour.png");
    EXPECT_EQ(r.coverage.bitDepth, 16);
    EXPECT_EQ(r.coverage.width, width);
    EXPECT_EQ(r.coverage.height, height);
    Scene scene = loadGltf(file);
    expectColoursInRange(r.colour, scene, name);
    r.reference = referenceCoverage(buildSegments(scene), scene, cam, width, height);
    return r;
}

CoverageFigures compareWithReference(const Rendered& r, const std::string& name) {
    CoverageFigures f;
    if (r.reference.size() != r.coverage.samples.size()) return f;
    CoverageError e = coverageError(coverageOf(r.coverage), r.reference);
    f.active = e.active;
    f.mean = e.mean;
    f.p99 = e.p99;
    f.max = e.max;
    f.ink = e.ink();
    for (double v : r.reference) f.referencePixels += v > 0;
    std::printf("[hard case] %-28s reference %6zu px  active %6zu px  mean |err| %.4f  p99 %.4f  max %.4f  ink %.4f  (%.1f s)\n",
                name.c_str(), f.referencePixels, f.active, f.mean, f.p99, f.max, f.ink, r.seconds);
    return f;
}

void expectMatchesReference(const Rendered& r, const std::string& name, size_t referencePixels, double maxMean,
                            double maxP99, double inkTolerance) {
    ASSERT_EQ(r.reference.size(), r.coverage.samples.size()) << name << ": no image to compare";
    CoverageFigures f = compareWithReference(r, name);
    if (referencePixels == 0) {
        EXPECT_EQ(f.active, 0u) << name << ": a view that shows no marking must show none in either image";
        return;
    }
    EXPECT_GE(f.referencePixels, referencePixels) << name << ": the view must show its markings";
    EXPECT_LE(f.mean, maxMean) << name;
    EXPECT_LE(f.p99, maxP99) << name;
    EXPECT_NEAR(f.ink, 1.0, inkTolerance) << name;
}

} // namespace tarmac::test
