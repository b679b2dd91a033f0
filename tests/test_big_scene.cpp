// Issue 10's big scenes: a glTF file of 1,000,000 marking segments (random smoothed
// polylines over 10 km x 10 km, 55 MB as .glb) loads, preprocesses and renders under
// validation within the CLI's limits. Over the limits a file is refused with exit 2
// before anything is allocated for it (test_hostile.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "airport/synthetic_scene.h"
#include "scene/gltf_writer.h"
#include "scene/image_io.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::test;

TEST(BigScene, MillionSegmentGltfRenders) {
    std::string dir = outputDir("big-scene");
    writeGltf(dir + "/million.glb", syntheticScene(1000000, 10000));
    RunResult r = runTarmac({"render", dir + "/million.glb", "--size", "160x90", "--coverage", "--time", "--repeat",
                             "1", "--out", dir + "/million.png"},
                            "timeout 600");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectValidated(r);
    EXPECT_NE(r.out.find("(tarmac, 1000000 segments)"), std::string::npos) << r.out;
    PngImage img = readPng(dir + "/million.png");
    size_t inked = size_t(std::count_if(img.samples.begin(), img.samples.end(), [](uint16_t v) { return v > 0; }));
    EXPECT_GT(inked, img.samples.size() / 4) << "the square fills much of the view";
}

TEST(BigScene, BruteForceRefusesScenesPastItsLimit) {
    // 30,000 segments: brute force would evaluate each at every pixel and slice.
    std::string dir = outputDir("big-scene-brute");
    writeGltf(dir + "/thirty.glb", syntheticScene(30000, 1000));
    RunResult r = runTarmac({"render", dir + "/thirty.glb", "--size", "64x36", "--method", "brute", "--out", dir + "/x.png"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("more than its 20000"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

TEST(BigScene, BuffersPastTheDeviceLimitAreRefusedByName) {
    // A million segments packed into one square kilometre need more stand-ins than the
    // same million over 10 km: their segment buffer (143.6 MB) is over lavapipe's
    // maxStorageBufferRange of 128 MiB, and a buffer bound past it reads undefined data.
    std::string dir = outputDir("big-scene-limit");
    writeGltf(dir + "/packed.glb", syntheticScene(1000000, 1000));
    RunResult r = runTarmac({"render", dir + "/packed.glb", "--size", "64x36", "--out", dir + "/x.png"}, "timeout 600");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("packed.glb: its segments take"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("over this device's maxStorageBufferRange of 134217728 bytes"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}
