// The command line as a user meets it: exit codes, one clear line for bad input, no
// half-written output, both option forms, and cameras that must not break the frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>

#include "scene/image_io.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {

size_t filesIn(const std::string& dir) {
    size_t n = 0;
    for ([[maybe_unused]] const fs::directory_entry& e : fs::directory_iterator(dir)) ++n;
    return n;
}

// Exit 2, one stderr line that contains `mention`, and no output file (nor a temp file).
void expectRefused(const std::vector<std::string>& args, const std::string& mention, const std::string& dir) {
    size_t before = filesIn(dir);
    test::RunResult r = test::runTarmac(args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    std::vector<std::string> errLines = test::lines(r.err);
    ASSERT_EQ(errLines.size(), 1u) << r.err;
    EXPECT_NE(errLines[0].find(mention), std::string::npos) << errLines[0];
    EXPECT_EQ(filesIn(dir), before) << "an output file was left behind";
}

} // namespace

TEST(Cli, BadSceneFilesAreRefused) {
    std::string dir = test::outputDir("cli-bad");
    std::string out = dir + "/out.png";
    float nan = std::numeric_limits<float>::quiet_NaN();
    struct Case {
        std::string file, text, mention;
    } cases[] = {
        {"not_gltf.gltf", "hello, I am not glTF", "not a valid glTF file"},
        {"one_point.gltf", test::lineGltf({0, 0, 0}, 3), "at least two points"},
        {"nan.gltf", test::lineGltf({0, 0, 0, 1, nan, 1}, 3), "not a finite number"},
        {"cap.gltf", test::lineGltf({0, 0, 0, 1, 0, 1}, 3, R"({"cap": "bevel"})"), "unknown cap 'bevel'"},
    };
    std::string inputs = test::outputDir("cli-bad-inputs");
    for (const Case& c : cases) {
        std::string path = inputs + "/" + c.file;
        std::ofstream(path) << c.text;
        SCOPED_TRACE(c.file);
        expectRefused({"render", path, "--out", out}, path, dir);
        expectRefused({"render", path, "--out", out}, c.mention, dir);
        expectRefused({"info", path}, path, dir);
    }
    expectRefused({"render", dir + "/missing.gltf", "--out", out}, "missing.gltf: no such file", dir);
    // Another format is named as such, not parsed as JSON.
    std::ofstream(inputs + "/scene.obj") << "v 0 0 0\n";
    expectRefused({"render", inputs + "/scene.obj", "--out", out}, "only .gltf, .glb and .dat", dir);
}

TEST(Cli, BadOptionsAreRefused) {
    std::string dir = test::outputDir("cli-options");
    std::string out = dir + "/out.png";
    expectRefused({"render", "--eye", "1,2", "--out", out}, "--eye", dir);
    expectRefused({"render", "--eye=1,2,x", "--out", out}, "--eye", dir);
    expectRefused({"render", "--size", "0x5", "--out", out}, "--size", dir);
    expectRefused({"render", "--size", "0x0", "--out", out}, "got '0x0'", dir);
    expectRefused({"render", "--approach", "2000", "--eye", "0,0,5", "--out", out}, "--approach sets the camera", dir);
    expectRefused({"render", "--approach", "1e6", "--out", out}, "--approach", dir);
    expectRefused({"convert", "--out", dir + "/scene.obj", "x.gltf"}, "convert writes glTF", dir);
    expectRefused({"render", "--fov", "200", "--out", out}, "--fov", dir);
    expectRefused({"render", "--eye", "0,0,5", "--target", "0,0,5", "--out", out}, "same point", dir);
    expectRefused({"render", "--frobnicate", "--out", out}, "unknown option --frobnicate", dir);
    expectRefused({"render", "--out", dir + "/x.jpg"}, "x.jpg: render writes PNG images only", dir);
    expectRefused({"render", "--texel", "0.2", "--out", out}, "--texel is the bitmap's", dir);
    expectRefused({"render"}, "--out", dir);
    expectRefused({"render", "--out", dir + "/no/such/dir/x.png"}, "does not exist", dir);
    expectRefused({"render", "a.gltf", "b.gltf", "--out", out}, "at most one SCENE", dir);
    expectRefused({"launch"}, "unknown command", dir);
    expectRefused({"render", "--coverage", "--premultiplied", "--out", out}, "choose one", dir);
}

// --premultiplied: the marking pass's layer alone as 16-bit premultiplied RGBA: the
// default airport's pavement (filled regions) with the markings over it, whose alpha is
// at least the coverage --coverage writes, and more where the pavement shows; no sky and
// no ground colour (the ground is drawn for its depth only).
TEST(Cli, PremultipliedIsTheMarkingsAlone) {
    std::string dir = test::outputDir("cli-premultiplied");
    std::vector<std::string> view = {"render", "--size", "160x90"};
    auto run = [&](const std::string& output, const std::string& file) {
        std::vector<std::string> args = view;
        args.insert(args.end(), {output, "--out", dir + "/" + file});
        test::RunResult r = test::runTarmac(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        test::expectValidated(r);
        return readPng(dir + "/" + file);
    };
    PngImage layer = run("--premultiplied", "layer.png"), coverage = run("--coverage", "coverage.png");
    ASSERT_EQ(layer.channels, 4);
    ASSERT_EQ(layer.bitDepth, 16);
    ASSERT_EQ(coverage.channels, 1);
    size_t inked = 0, paved = 0;
    for (size_t i = 0; i < size_t(layer.width) * layer.height; ++i) {
        const uint16_t* p = &layer.samples[4 * i];
        EXPECT_GE(p[3] + 2, coverage.samples[i]) << "pixel " << i << ": alpha holds the markings' coverage";
        for (int c = 0; c < 3; ++c) EXPECT_LE(p[c], p[3] + 1) << "pixel " << i << ": colour is premultiplied";
        inked += coverage.samples[i] > 0;
        paved += p[3] > coverage.samples[i] + 2;
    }
    EXPECT_GT(inked, 300u);
    EXPECT_GT(paved, 3000u) << "the runway's pavement under the markings";
    // The top row is sky: nothing there, not the sky's colour.
    for (int x = 0; x < layer.width; ++x)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(layer.samples[4 * size_t(x) + c], 0) << "sky pixel " << x;
}

// --approach D: the approach path's camera D metres out, as the README's pictures are
// made. 3 km out through 5 degrees the airport lies ahead: markings in the upper part of
// the image, none in the ground just below the aircraft.
TEST(Cli, ApproachCameraSeesTheRunway) {
    std::string dir = test::outputDir("cli-approach");
    test::RunResult r = test::runTarmac({"render", "--approach", "3000", "--fov", "5", "--size", "160x90", "--coverage",
                                         "--out", dir + "/approach.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    PngImage img = readPng(dir + "/approach.png");
    size_t inked = 0, below = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            bool ink = img.samples[size_t(y) * img.width + x] > 0;
            inked += ink;
            below += ink && y > img.height * 6 / 10;
        }
    EXPECT_GT(inked, 300u);
    EXPECT_EQ(below, 0u) << "the airport lies ahead, not under the aircraft";
}

TEST(Cli, HelpAndInfo) {
    for (auto args : {std::vector<std::string>{"--help"}, {"render", "--help"}, {"info", "--help"}}) {
        test::RunResult r = test::runTarmac(args);
        EXPECT_EQ(r.exitCode, 0);
        EXPECT_NE(r.out.find("usage: tarmac"), std::string::npos) << r.out;
    }
    test::RunResult r = test::runTarmac({"render", "--help"});
    EXPECT_NE(r.out.find("--coverage"), std::string::npos);
    EXPECT_NE(r.out.find("Limits:"), std::string::npos);
    test::RunResult info = test::runTarmac({"info"});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    for (const char* field : {"segments: ", "grid: ", "segments per list: mean", "per scene segment: ", "GPU buffers: segments",
                              "cell table (list1)", "cell lists (list2)", "preprocessing: "})
        EXPECT_NE(info.out.find(field), std::string::npos) << field << "\n" << info.out;
}

TEST(Cli, BothOptionFormsAndNegativeNumbers) {
    std::string dir = test::outputDir("cli-forms");
    test::RunResult a = test::runTarmac({"render", "--eye=-5,-40,6", "--target=30,0,0", "--fov=50", "--size=64x48",
                                         "--coverage", "--out=" + dir + "/a.png"});
    test::RunResult b = test::runTarmac({"render", "--eye", "-5,-40,6", "--target", "30,0,0", "--fov", "50", "--size",
                                         "64x48", "--coverage", "--out", dir + "/b.png"});
    ASSERT_EQ(a.exitCode, 0) << a.err;
    ASSERT_EQ(b.exitCode, 0) << b.err;
    test::expectValidated(a);
    PngImage ia = readPng(dir + "/a.png"), ib = readPng(dir + "/b.png");
    EXPECT_EQ(ia.samples, ib.samples);
    EXPECT_EQ(ia.width, 64);
    size_t ink = 0;
    for (uint16_t v : ia.samples) ink += v;
    EXPECT_GT(ink, 0u) << "the built-in scene must be in view";
}

TEST(Cli, ExtremeCamerasRenderCleanly) {
    // Horizon, below ground, straight up and down, very high with a very wide lens: every
    // one renders, validation-clean, and rays that cannot reach the ground show nothing.
    std::string dir = test::outputDir("cli-extreme");
    struct Case {
        std::string eye, target, fov;
        bool expectEmpty;
    } cases[] = {
        {"0,-50,2", "0,1000,2", "45", false},       // horizon through the middle of the image
        {"0,0,-1", "10,10,-1", "90", true},          // below the ground plane
        {"100,0,30", "100,0,1000", "60", true},      // straight up
        {"100,0,40", "100,0,0", "45", false},        // straight down
        {"150,20,100000", "150,20,0", "179", false}, // a pixel the size of a field
        {"150,20,1e-6", "160,20,0", "10", false},    // grazing at a micrometre
    };
    int i = 0;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.eye + " -> " + c.target);
        std::string out = dir + "/" + std::to_string(i++) + ".png";
        test::RunResult r = test::runTarmac({"render", "--eye", c.eye, "--target", c.target, "--fov", c.fov, "--size",
                                             "96x64", "--coverage", "--out", out});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        test::expectValidated(r);
        PngImage img = readPng(out);
        size_t ink = 0;
        for (uint16_t v : img.samples) ink += v;
        if (c.expectEmpty) EXPECT_EQ(ink, 0u);
    }
}

TEST(Cli, EverySharedGltfRendersOrIsRefused) {
    std::string dir = test::outputDir("cli-shared");
    int rendered = 0, refused = 0;
    for (const fs::directory_entry& e :
         fs::recursive_directory_iterator(test::sourcePath("tests/data/gltf"))) {
        std::string ext = e.path().extension().string();
        if (ext != ".gltf" && ext != ".glb") continue;
        SCOPED_TRACE(e.path().string());
        std::string out = dir + "/out.png";
        fs::remove(out);
        test::RunResult r = test::runTarmac({"render", e.path().string(), "--size", "64x48", "--out", out});
        if (r.exitCode == 0) {
            ++rendered;
            EXPECT_TRUE(fs::exists(out));
            test::expectValidated(r);
        } else {
            ++refused;
            EXPECT_EQ(r.exitCode, 2) << r.err;
            std::vector<std::string> errLines = test::messageLines(r.err);
            EXPECT_EQ(errLines.size(), 1u) << r.err;
            EXPECT_NE(r.err.find(e.path().string()), std::string::npos) << r.err;
            EXPECT_FALSE(fs::exists(out));
        }
    }
    EXPECT_GT(rendered, 5);
    EXPECT_GT(refused, 5);
}

TEST(Cli, UnwritableOutputIsRefusedAndEverythingIsDestroyed) {
    // writePng fails after the frame was rendered, so the error unwinds through the live
    // renderer: exit 2, one line, and no Vulkan object left for the validation layer to
    // report when the device goes.
    test::RunResult r = test::runTarmac({"render", "--size", "64x48", "--out", "/proc/x.png"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    std::vector<std::string> tarmacLines = test::messageLines(r.err);
    ASSERT_EQ(tarmacLines.size(), 1u) << r.err;
    EXPECT_NE(tarmacLines[0].find("/proc/x.png: cannot write"), std::string::npos) << tarmacLines[0];
    EXPECT_NE(r.err.find("validation layer: active"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("validation error:"), std::string::npos) << r.err; // each one the layer reports
}

TEST(Cli, FailedVulkanCallExitsOneNamingTheCall) {
    // The test hook makes the first vkQueueSubmit2 (an upload) report VK_ERROR_DEVICE_LOST: the run
    // is an internal failure (exit 1, not an abort) whose one line names the call, file
    // and line, nothing is written, and every object is still destroyed on the way out.
    std::string dir = test::outputDir("cli-vk-failure");
    test::RunResult r = test::runTarmac({"render", "--size", "64x48", "--out", dir + "/x.png"},
                                        "TARMAC_TEST_FAIL_VK_CALL=vkQueueSubmit2");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    std::vector<std::string> tarmacLines = test::messageLines(r.err);
    ASSERT_EQ(tarmacLines.size(), 1u) << r.err;
    EXPECT_TRUE(std::regex_search(tarmacLines[0], std::regex("^tarmac: internal error: vkQueueSubmit2\\(.*\\) returned "
                                                             "VK_ERROR_DEVICE_LOST at \\S+/app/[a-z]+/[a-z_]+\\.cpp:[0-9]+$")))
        << tarmacLines[0];
    EXPECT_FALSE(fs::exists(dir + "/x.png"));
    EXPECT_NE(r.err.find("validation layer: active"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("validation error:"), std::string::npos) << r.err;
}
