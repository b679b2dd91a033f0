// The window (under Xvfb) and camera-path sequences, as a user runs them.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "airport/builtin_scene.h"
#include "camera/camera_path.h"
#include "scene/image_io.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {
// A private X server per run, exiting with tarmac's own status (see with_xvfb.sh).
const std::string kXvfb = test::sourcePath("tests/with_xvfb.sh");

std::string vec(glm::dvec3 v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g", v.x, v.y, v.z);
    return buf;
}

// `view` (under Xvfb, with --screenshot SHOT among its arguments) and `render` (with
// --out HEADLESS) of the same camera: the window's frame is the headless one, within the
// golden gate. The window's run is validated; RESULT gets it for further checks.
void expectWindowMatchesHeadless(const std::vector<std::string>& view, const std::string& shot,
                                 const std::vector<std::string>& render, const std::string& headless,
                                 test::RunResult* result = nullptr) {
    test::RunResult r = test::runTarmac(view, kXvfb);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    if (result) *result = r;
    test::RunResult h = test::runTarmac(render);
    ASSERT_EQ(h.exitCode, 0) << h.err;
    test::ImageDiff d = test::compareImages(readPng(shot), readPng(headless));
    EXPECT_LE(d.fraction, test::kAllowedFraction) << d.differing << " pixels differ (worst " << d.worst << ")";
}
} // namespace

TEST(View, ScriptedPathWithResizeMatchesHeadless) {
    std::string dir = test::outputDir("view-scripted");
    // The last frame sits on the path's last keyframe: render that camera headless.
    Camera end = approachPath(builtinScene()).keys.back().camera;
    test::RunResult r;
    expectWindowMatchesHeadless({"view", "--path", "approach", "--frames", "12", "--size", "640x360", "--resize-to",
                                 "480x270", "--screenshot", dir + "/window.png"},
                                dir + "/window.png",
                                {"render", "--eye", vec(end.eye), "--target", vec(end.target), "--fov",
                                 std::to_string(end.fovDeg), "--size", "480x270", "--out", dir + "/headless.png"},
                                dir + "/headless.png", &r);
    EXPECT_NE(r.out.find("screenshot: " + dir + "/window.png"), std::string::npos) << r.out;
    PngImage window = readPng(dir + "/window.png");
    EXPECT_EQ(window.width, 480); // the resize took effect: the swapchain was re-created
    EXPECT_EQ(window.height, 270);
}

TEST(View, FixedCameraAndMinimalScript) {
    std::string dir = test::outputDir("view-fixed");
    expectWindowMatchesHeadless({"view", "--eye", "-1300,-4,3", "--target", "-1000,0,0.5", "--frames", "3", "--size",
                                 "320x180", "--screenshot", dir + "/shot.png"},
                                dir + "/shot.png",
                                {"render", "--eye", "-1300,-4,3", "--target", "-1000,0,0.5", "--size", "320x180", "--out",
                                 dir + "/headless.png"},
                                dir + "/headless.png");
}

// An apt.dat airport in the window: the same frame as headless rendering.
TEST(View, AptDatAirportMatchesHeadless) {
    std::string dir = test::outputDir("view-apt");
    std::string file = test::sourcePath("tests/data/apt/xplane_airports_test_apt.dat");
    std::vector<std::string> camera = {"--eye", "0,0,900", "--target", "0,0.01,0", "--size", "320x180"};
    std::vector<std::string> view = {"view", file, "--airport", "LELL", "--frames", "2", "--screenshot", dir + "/shot.png"};
    view.insert(view.end(), camera.begin(), camera.end());
    std::vector<std::string> render = {"render", file, "--airport", "LELL", "--out", dir + "/headless.png"};
    render.insert(render.end(), camera.begin(), camera.end());
    expectWindowMatchesHeadless(view, dir + "/shot.png", render, dir + "/headless.png");
}

// The default airport draped on the built-in hill in the window: the window's frame loop
// drapes as the headless one does (stencil bit, reversed Z, one sample).
TEST(View, TerrainMatchesHeadless) {
    std::string dir = test::outputDir("view-terrain");
    std::vector<std::string> camera = {"--terrain", "hill", "--eye", "-1800,0,40", "--target", "-1300,0,12", "--size", "320x180"};
    std::vector<std::string> view = {"view", "--frames", "2", "--screenshot", dir + "/shot.png"};
    view.insert(view.end(), camera.begin(), camera.end());
    std::vector<std::string> render = {"render", "--out", dir + "/headless.png"};
    render.insert(render.end(), camera.begin(), camera.end());
    expectWindowMatchesHeadless(view, dir + "/shot.png", render, dir + "/headless.png");
}

TEST(View, WithoutADisplayItSaysSoAndSuggestsRender) {
    test::RunResult r = test::runTarmac({"view"}, "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(r.exitCode, 2);
    std::vector<std::string> lines = test::lines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find("no display"), std::string::npos);
    EXPECT_NE(lines[0].find("tarmac render"), std::string::npos);
}

TEST(View, ScriptOptionsNeedFrames) {
    test::RunResult r = test::runTarmac({"view", "--path", "approach"}, kXvfb);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
}

TEST(Sequence, PathsRenderHeadlessToNumberedFiles) {
    std::string dir = test::outputDir("sequence");
    test::RunResult r = test::runTarmac({"render", "--path", "taxi", "--frames", "4", "--size", "160x90", "--out-dir", dir + "/taxi"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    EXPECT_NE(r.err.find("4/4 frames"), std::string::npos) << r.err; // the progress report
    EXPECT_NE(r.err.find("per second"), std::string::npos) << r.err; // with the frame rate
    for (const char* f : {"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"})
        EXPECT_TRUE(fs::exists(dir + "/taxi/" + f)) << f;
    EXPECT_FALSE(fs::exists(dir + "/taxi/frame_0004.png"));
    // --coverage along a path file.
    std::ofstream(dir + "/two.path") << "# a short pan\n0 0,-60,20 0,0,0 45\n2 40,-60,20 40,0,0 40\n";
    test::RunResult c = test::runTarmac({"render", "--path", dir + "/two.path", "--frames", "2", "--size", "96x64",
                                         "--coverage", "--out-dir", dir + "/cov"});
    ASSERT_EQ(c.exitCode, 0) << c.err;
    PngImage first = readPng(dir + "/cov/frame_0000.png");
    EXPECT_EQ(first.bitDepth, 16);
    EXPECT_NE(first.samples, readPng(dir + "/cov/frame_0001.png").samples); // the camera moved
    // Bad path input is refused with one line.
    test::RunResult bad = test::runTarmac({"render", "--path", "loop", "--frames", "2", "--out-dir", dir + "/x"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("unknown path 'loop'"), std::string::npos);
    test::RunResult noFrames = test::runTarmac({"render", "--path", "taxi", "--out-dir", dir + "/x"});
    EXPECT_EQ(noFrames.exitCode, 2);
}

TEST(Sequence, DemoWithoutADisplayRendersTheApproach) {
    std::string dir = test::outputDir("demo");
    test::RunResult r = test::runTarmac({"demo", "--frames", "3", "--out-dir", dir + "/approach"}, "env -u DISPLAY -u WAYLAND_DISPLAY");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("written to " + dir + "/approach"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir + "/approach/frame_0002.png"));
    // And the approach as one video: H.264 at the frames' size, every frame in it.
    EXPECT_NE(r.out.find("the approach as one video: " + dir + "/approach/approach.mp4"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir + "/approach/approach.mp4.part.mp4"));
    test::RunResult probe = test::runProgram("ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0",
                                                         "-show_entries", "stream=codec_name,width,height,nb_read_frames",
                                                         "-of", "csv=p=0", dir + "/approach/approach.mp4"});
    EXPECT_EQ(probe.exitCode, 0) << probe.err;
    EXPECT_EQ(test::lines(probe.out).at(0), "h264,1280,720,3") << probe.out;
}

TEST(View, UnwritableScreenshotIsRefusedAndEverythingIsDestroyed) {
    // The screenshot fails after the window, swapchain and frame loop exist: exit 2, one
    // line, and every object destroyed on the way out (the layer would report the rest).
    test::RunResult r = test::runTarmac({"view", "--frames", "2", "--size", "160x90", "--screenshot", "/proc/x.png"}, kXvfb);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    std::vector<std::string> tarmacLines = test::messageLines(r.err);
    ASSERT_EQ(tarmacLines.size(), 1u) << r.err;
    EXPECT_NE(tarmacLines[0].find("/proc/x.png: cannot write"), std::string::npos) << tarmacLines[0];
    EXPECT_NE(r.err.find("validation layer: active"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("validation error:"), std::string::npos) << r.err;
}
