// `tarmac compare`, the screenshot gate users run in their CI: exit codes, the located
// difference, 16-bit coverage on its own scale, folders matched by name, the driver
// warning, the diff image and the JSON report. No GPU: images are made here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare/image_compare.h"
#include "tarmac/version.h"
#include "scene/image_io.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {

PngImage colour(int w, int h, uint16_t v = 100) {
    PngImage img{w, h, 4, 8, std::vector<uint16_t>(size_t(w) * h * 4, v), {}};
    for (size_t i = 3; i < img.samples.size(); i += 4) img.samples[i] = 255;
    return img;
}

PngImage coverage(int w, int h, uint16_t v = 30000) {
    return PngImage{w, h, 1, 16, std::vector<uint16_t>(size_t(w) * h, v), {}};
}

void set(PngImage& img, int x, int y, uint16_t v) {
    for (int c = 0; c < std::min(3, img.channels); ++c) img.samples[(size_t(y) * img.width + x) * img.channels + c] = v;
}

std::string write(const std::string& dir, const std::string& name, const PngImage& img) {
    fs::create_directories(dir);
    std::string path = dir + "/" + name;
    writePng(path, img);
    return path;
}

test::RunResult compare(std::vector<std::string> args) {
    args.insert(args.begin(), "compare");
    return test::runTarmac(args);
}

} // namespace

TEST(Compare, IdenticalImagesPass) {
    std::string dir = test::outputDir("compare-identical");
    std::string a = write(dir + "/e", "x.png", colour(64, 48)), b = write(dir + "/a", "x.png", colour(64, 48));
    test::RunResult r = compare({a, b});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("x.png: matches (no pixel beyond 2"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("device:"), std::string::npos) << "compare needs no GPU: " << r.err;
}

TEST(Compare, OnePixelWithinTheGatePasses) {
    std::string dir = test::outputDir("compare-one-pixel");
    PngImage changed = colour(100, 100);
    set(changed, 10, 10, 200); // 1 pixel of 10,000 = 0.0001 <= 0.002
    std::string a = write(dir + "/e", "x.png", colour(100, 100)), b = write(dir + "/a", "x.png", changed);
    test::RunResult r = compare({a, b});
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("largest delta 100 at (10, 10)"), std::string::npos) << r.out;
    // Beyond a tolerance of 100 it is not even a differing pixel; with no fraction allowed it fails.
    EXPECT_EQ(compare({a, b, "--tolerance", "100"}).out.find("no pixel beyond 100") != std::string::npos, true);
    EXPECT_EQ(compare({a, b, "--max-fraction", "0"}).exitCode, 1);
}

TEST(Compare, ChangedBlockFailsAndIsLocated) {
    std::string dir = test::outputDir("compare-block");
    PngImage changed = colour(80, 60);
    for (int y = 20; y < 30; ++y)
        for (int x = 40; x < 55; ++x) set(changed, x, y, uint16_t(110 + (x == 50 && y == 25 ? 60 : 0)));
    std::string a = write(dir + "/e", "x.png", colour(80, 60)), b = write(dir + "/a", "x.png", changed);
    std::string diff = dir + "/x.diff.png", report = dir + "/report.json";
    test::RunResult r = compare({a, b, "--diff", diff, "--report", report});
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("x.png: DIFFERS: 3.1250% of pixels (150) beyond 2, largest delta 70 at (50, 25), in (40, 20)-(54, 29)"),
              std::string::npos) << r.out;
    // The diff: full red where pixels differ, the dimmed expected image elsewhere.
    PngImage d = readPng(diff);
    ASSERT_EQ(d.width, 80);
    auto px = [&](int x, int y) { return &d.samples[(size_t(y) * d.width + x) * 4]; };
    EXPECT_EQ(px(45, 25)[0], 255);
    EXPECT_EQ(px(5, 5)[0], px(5, 5)[1]); // grey outside
    EXPECT_LT(px(5, 5)[1], 100);         // dimmed
    for (const fs::directory_entry& f : fs::directory_iterator(dir)) // no temporary file left beside it
        EXPECT_NE(f.path().filename().string()[0], '.') << f.path();
    // A diff that cannot be written: exit 2 naming it, and nothing there.
    test::RunResult bad = compare({a, b, "--diff", "/proc/x.diff.png"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("/proc/x.diff.png"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists("/proc/x.diff.png"));
    std::stringstream json;
    json << std::ifstream(report).rdbuf();
    EXPECT_NE(json.str().find("\"differing_pixels\": 150"), std::string::npos) << json.str();
    EXPECT_NE(json.str().find("\"box\": [40, 20, 54, 29]"), std::string::npos) << json.str();
    EXPECT_NE(json.str().find("\"pass\": false"), std::string::npos) << json.str();
}

TEST(Compare, CoverageImagesCompareOnTheirOwnScale) {
    std::string dir = test::outputDir("compare-coverage");
    PngImage small = coverage(50, 50), big = coverage(50, 50);
    for (int i = 0; i < 100; ++i) small.samples[size_t(i)] += 500;  // 500/65535 = 1.9 steps of 1/255: within 2
    for (int i = 0; i < 100; ++i) big.samples[size_t(i)] += 1000;   // 3.9 steps: beyond, on 4% of pixels
    std::string e = write(dir + "/e", "c.png", coverage(50, 50));
    EXPECT_EQ(compare({e, write(dir + "/a", "c.png", small)}).exitCode, 0);
    test::RunResult r = compare({e, write(dir + "/b", "c.png", big)});
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("largest delta 3.89/255 of full scale at (0, 0)"), std::string::npos) << r.out;
}

TEST(Compare, BadInputIsOneLineWithExit2) {
    std::string dir = test::outputDir("compare-bad");
    std::string a = write(dir, "a.png", colour(10, 10)), b = write(dir, "b.png", colour(12, 10));
    std::string c = write(dir, "c.png", coverage(10, 10));
    std::ofstream(dir + "/junk.png") << "not a png";
    struct Case {
        std::vector<std::string> args;
        std::string says;
    } cases[] = {
        {{a, b}, "differ in size or format: expected 10x10 4-channel 8-bit, actual 12x10 4-channel 8-bit"},
        {{a, c}, "actual 10x10 16-bit coverage"},
        {{a, dir + "/missing.png"}, "missing.png: no such file or folder"},
        {{a, dir + "/junk.png"}, "junk.png: not a readable PNG"},
        {{a, dir}, "is a folder, and"},
        {{a}, "expected EXPECTED and ACTUAL"},
        {{a, a, "--tolerance", "300"}, "--tolerance"},
        {{a, a, "--max-fraction", "2"}, "--max-fraction: must be 0 to 1"},
    };
    for (const Case& k : cases) {
        test::RunResult r = compare(k.args);
        EXPECT_EQ(r.exitCode, 2) << k.says;
        std::vector<std::string> msgs = test::messageLines(r.err);
        ASSERT_EQ(msgs.size(), 1u) << r.err;
        EXPECT_NE(msgs[0].find(k.says), std::string::npos) << msgs[0];
    }
}

TEST(Compare, FoldersAreMatchedByName) {
    std::string dir = test::outputDir("compare-folders");
    for (const char* side : {"/golden", "/render"}) {
        write(dir + side, "frame_0000.png", colour(20, 20));
        write(dir + side, "frame_0001.png", colour(20, 20));
    }
    PngImage changed = colour(20, 20, 180);
    write(dir + "/render", "frame_0001.png", changed);
    test::RunResult r = compare({dir + "/golden", dir + "/render", "--diff", dir + "/diffs"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.out.find("frame_0000.png: matches"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("frame_0001.png: DIFFERS: 100.0000%"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2 images: 1 match, 1 differ"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir + "/diffs/frame_0001.png"));
    EXPECT_FALSE(fs::exists(dir + "/diffs/frame_0000.png")); // nothing differed there
    // A folder with an image the other lacks: exit 2, named.
    write(dir + "/render", "frame_0002.png", colour(20, 20));
    r = compare({dir + "/golden", dir + "/render"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("golden/frame_0002.png: missing"), std::string::npos) << r.err;
}

TEST(Compare, ADifferentDriverWarns) {
    std::string dir = test::outputDir("compare-driver");
    PngImage e = colour(8, 8), a = colour(8, 8);
    stampRenderer(e, "0.2.0", "llvmpipe (LLVM 15.0.6, 256 bits) / llvmpipe Mesa 22.3.6 (LLVM 15.0.6)");
    stampRenderer(a, "0.2.0", "llvmpipe (LLVM 16.0.6, 256 bits) / llvmpipe Mesa 23.2.1 (LLVM 16.0.6)");
    test::RunResult r = compare({write(dir + "/e", "x.png", e), write(dir + "/a", "x.png", a)});
    EXPECT_EQ(r.exitCode, 0) << r.err; // a warning, not a failure
    EXPECT_NE(r.err.find("warning: x.png: rendered by 'tarmac 0.2.0 on llvmpipe (LLVM 16.0.6"), std::string::npos) << r.err;
    test::RunResult same = compare({write(dir + "/e", "y.png", e), write(dir + "/a", "y.png", e)});
    EXPECT_EQ(same.err.find("warning"), std::string::npos) << same.err;
}

// `render` stamps its PNGs with what rendered them: the text chunks compare reads.
TEST(Compare, RenderStampsItsImages) {
    std::string dir = test::outputDir("compare-stamp");
    test::RunResult r = test::runTarmac({"render", "--size", "64x36", "--out", dir + "/x.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string who = rendererOf(readPng(dir + "/x.png"));
    EXPECT_NE(who.find(std::string("tarmac ") + TARMAC_VERSION_STRING + " on llvmpipe"), std::string::npos) << who;
    EXPECT_NE(who.find("Mesa"), std::string::npos) << who;
}
