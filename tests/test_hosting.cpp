// tarmac as a component: the command line's host flags (off-axis channels, reversed
// depth) and the example hosts, which draw their own ground and an aircraft-sized box and
// record tarmac's markings into the same rendering over the same depth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scene/image_io.h"
#include "scene_fixtures.h"
#include "test_support.h"

using namespace tarmac;

namespace {

std::string angle(double radians) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10f", radians * 180 / M_PI);
    return buf;
}

PngImage render(const std::string& out, std::vector<std::string> args) {
    args.insert(args.begin(), "render");
    args.insert(args.end(), {"--out", out});
    test::RunResult r = test::runTarmac(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    return readPng(out);
}

// Columns [x0, x0 + part.width) of `whole` replaced by `part`.
void paste(PngImage& whole, const PngImage& part, int x0) {
    int c = whole.channels;
    for (int y = 0; y < part.height; ++y)
        for (int x = 0; x < part.width * c; ++x)
            whole.samples[(size_t(y) * whole.width + x0) * c + x] = part.samples[size_t(y) * part.width * c + x];
}

// The box is linear (0.8, 0.05, 0.04) times its face shade, stored sRGB: red well above the rest.
bool boxRed(const uint16_t* p) { return p[0] > 120 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }
bool markingWhite(const uint16_t* p) { return p[0] > 170 && p[1] > 170 && p[2] > 170; }

} // namespace

// Three channels side by side, each an off-axis frustum covering a third of the wide
// view's image plane (equal tangent ranges), make the wide symmetric view itself.
TEST(OffAxis, ThreeChannelsReproduceTheWideView) {
    std::string dir = test::outputDir("off-axis");
    const std::vector<std::string> camera = {"--eye", "-1300,-4,3", "--target", "-1000,0,0.5"};
    const int w = 160, h = 120;
    const double tanV = std::tan(30.0 / 2 * M_PI / 180), tanH = tanV * 3 * w / h;
    std::vector<std::string> wideArgs = camera;
    wideArgs.insert(wideArgs.end(), {"--fov", "30", "--size", std::to_string(3 * w) + "x" + std::to_string(h)});
    PngImage wide = render(dir + "/wide.png", wideArgs);
    PngImage joined = wide;
    std::fill(joined.samples.begin(), joined.samples.end(), 0);
    for (int i = 0; i < 3; ++i) {
        double l = std::atan(tanH * (-1 + 2.0 * i / 3)), r = std::atan(tanH * (-1 + 2.0 * (i + 1) / 3));
        std::vector<std::string> args = camera;
        args.insert(args.end(), {"--frustum", angle(l) + "," + angle(r) + "," + angle(-std::atan(tanV)) + "," +
                                                  angle(std::atan(tanV)),
                                 "--size", std::to_string(w) + "x" + std::to_string(h)});
        paste(joined, render(dir + "/channel" + std::to_string(i) + ".png", args), i * w);
    }
    writePng(dir + "/joined.png", joined);
    test::ImageDiff d = test::compareImages(wide, joined);
    EXPECT_LE(d.fraction, test::kAllowedFraction) << d.differing << " pixels differ, worst by " << d.worst;
    // The views see markings at all (so the comparison compares something).
    size_t white = 0;
    for (size_t i = 0; i + 3 < wide.samples.size(); i += 4) white += markingWhite(&wide.samples[i]);
    EXPECT_GT(white, 500u);
}

TEST(OffAxis, UnusableFrustumIsRefused) {
    test::RunResult r = test::runTarmac({"render", "--frustum", "10,-10,-5,5", "--out", "/tmp/x.png"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("left < right"), std::string::npos) << r.err;
    r = test::runTarmac({"render", "--frustum", "-10,10,-5", "--out", "/tmp/x.png"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("four angles"), std::string::npos) << r.err;
    r = test::runTarmac({"render", "--frustum", "-10,10,-5,5", "--fov", "30", "--out", "/tmp/x.png"});
    EXPECT_EQ(r.exitCode, 2);
}

// Reversed depth and standard depth give the same picture, also where raised geometry
// (a building) hides markings and is multisampled.
TEST(ReverseZ, SameImageAsStandardDepth) {
    std::string dir = test::outputDir("reverse-z");
    std::string scene = test::sceneFile("building", test::buildingScene());
    const std::vector<std::string> args = {scene, "--eye", "0,-30,12", "--target", "0,5,0", "--size", "256x160"};
    PngImage standard = render(dir + "/standard.png", args);
    std::vector<std::string> reversed = args;
    reversed.push_back("--reverse-z");
    PngImage rz = render(dir + "/reversed.png", reversed);
    test::ImageDiff d = test::compareImages(standard, rz);
    EXPECT_LE(d.fraction, test::kAllowedFraction) << d.differing << " pixels differ, worst by " << d.worst;
    PngImage a = render(dir + "/airport.png", {"--size", "320x180"});
    PngImage b = render(dir + "/airport-rz.png", {"--size", "320x180", "--reverse-z"});
    EXPECT_EQ(a.samples, b.samples); // flat ground: depth plays no part
}

// The minimal host draws its own ground and an aircraft-sized box standing on the
// runway's centre line, then records tarmac's markings into the same rendering over its
// depth: the box hides the marking behind it and is never painted on; the rest of the
// picture is the same as without the box.
TEST(Host, OccluderBoxHidesTheMarkingBehindIt) {
    std::string dir = test::outputDir("host-occluder");
    test::RunResult with = test::runProgram(TARMAC_MINIMAL_HOST, {dir + "/box.png"});
    test::RunResult without = test::runProgram(TARMAC_MINIMAL_HOST, {dir + "/open.png", "--no-box"});
    ASSERT_EQ(with.exitCode, 0) << with.err;
    ASSERT_EQ(without.exitCode, 0) << without.err;
    test::expectValidated(with);
    test::expectValidated(without);
    PngImage box = readPng(dir + "/box.png"), open = readPng(dir + "/open.png");
    ASSERT_EQ(box.samples.size(), open.samples.size());
    size_t changed = 0, hiddenInk = 0, paintedOn = 0, changedNotBox = 0;
    for (size_t i = 0; i + 3 < box.samples.size(); i += 4) {
        const uint16_t* a = &box.samples[i];
        const uint16_t* b = &open.samples[i];
        bool same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
        if (same) continue;
        ++changed;
        if (!boxRed(a)) ++changedNotBox; // a change that is not the box: a halo, a bleed
        if (markingWhite(b)) ++hiddenInk;
        if (a[1] > 100 || a[2] > 100) ++paintedOn; // marking white blended onto the red
    }
    EXPECT_GT(changed, 2000u);      // the box is in view
    EXPECT_GT(hiddenInk, 100u);     // and stands in front of a marking
    EXPECT_EQ(paintedOn, 0u);       // which is not painted on it
    EXPECT_EQ(changedNotBox, 0u);   // and nothing else changed
}

TEST(Host, ThreeChannelHostWritesOneImage) {
    std::string dir = test::outputDir("host-three-channel");
    test::RunResult r = test::runProgram(TARMAC_THREE_CHANNEL_HOST, {dir + "/channels.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    PngImage img = readPng(dir + "/channels.png");
    EXPECT_EQ(img.width, 1440);
    EXPECT_EQ(img.height, 320);
    // Each channel sees ground and sky; the centre one the runway's markings.
    for (int c = 0; c < 3; ++c) {
        size_t sky = 0, ink = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = c * 480; x < (c + 1) * 480; ++x) {
                const uint16_t* p = &img.samples[(size_t(y) * img.width + x) * 4];
                sky += p[2] > 200 && p[2] > p[0] + 40;
                ink += markingWhite(p);
            }
        EXPECT_GT(sky, 1000u) << "channel " << c;
        if (c == 1) EXPECT_GT(ink, 50u);
    }
}
