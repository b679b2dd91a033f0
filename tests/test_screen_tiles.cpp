// Screen tiles that no marking can reach skip the pass's lookups (render/screen_tiles.h).
// That is only a speed-up if it changes nothing: every pixel of every output must be the
// same as with the whole pass on every tile (--every-tile), on views that stress the
// proof (the horizon, grazing and off-axis views, reversed depth, partial tiles, an
// approach from 10 km, real airports); and it must skip most of a sparse view.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "test_support.h"

namespace tarmac::test {
namespace {

struct Case {
    const char* name;
    std::vector<std::string> args;
};

void expectSameImages(const std::string& a, const std::string& b, const std::string& what) {
    PngImage x = readPng(a), y = readPng(b);
    ASSERT_EQ(x.width, y.width) << what;
    ASSERT_EQ(x.height, y.height) << what;
    ASSERT_EQ(x.samples.size(), y.samples.size()) << what;
    size_t differing = 0;
    for (size_t i = 0; i < x.samples.size(); ++i) differing += x.samples[i] != y.samples[i];
    EXPECT_EQ(differing, 0u) << what << ": samples differ between skipped tiles and the whole pass";
}

// Renders with and without skipping and compares every sample.
void expectUnchanged(const Case& c, const std::string& dir) {
    for (const char* output : {"", "--coverage", "--premultiplied"}) {
        std::vector<std::string> args = {"render"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        if (*output) args.push_back(output);
        std::string base = dir + "/" + c.name + (*output ? std::string(output).substr(1) : "colour");
        std::vector<std::string> skipped = args, whole = args;
        skipped.insert(skipped.end(), {"--out", base + "-skipped.png"});
        whole.insert(whole.end(), {"--every-tile", "--out", base + "-whole.png"});
        RunResult a = runTarmac(skipped), b = runTarmac(whole);
        ASSERT_EQ(a.exitCode, 0) << c.name << ": " << a.err;
        ASSERT_EQ(b.exitCode, 0) << c.name << ": " << b.err;
        expectValidated(a);
        expectValidated(b);
        expectSameImages(base + "-skipped.png", base + "-whole.png", std::string(c.name) + " " + output);
    }
}

TEST(ScreenTiles, SkippingChangesNoPixelOnHardViews) {
    std::string dir = outputDir("screen-tiles-views");
    const std::string apt = sourcePath("tests/data/apt/fmee_apt.dat");
    const std::vector<Case> cases = {
        {"top", {"--eye", "0,58.25,2520", "--target", "0,58.25,0.001", "--size", "320x180"}},
        {"approach-8km", {"--approach", "8000", "--size", "320x180"}},
        {"touchdown", {"--size", "320x180"}},
        // The horizon through the middle, footprints kilometres long beside it.
        {"grazing", {"--eye", "-1500,-40,1.2", "--target", "1500,40,1.0", "--size", "320x180"}},
        {"off-axis-reversed", {"--frustum", "-60,-20,-15,15", "--reverse-z", "--size", "320x180"}},
        {"partial-tiles", {"--approach", "1000", "--size", "333x197"}},
        {"fmee-approach", {apt, "--airport", "FMEE", "--approach", "3000", "--size", "320x180"}},
    };
    for (const Case& c : cases) expectUnchanged(c, dir);
}

// Frame by frame along both built-in paths: 10 km out to the threshold, then the taxi.
TEST(ScreenTiles, SkippingChangesNoPixelAlongThePaths) {
    std::string dir = outputDir("screen-tiles-paths");
    for (const char* path : {"approach", "taxi"}) {
        for (const char* mode : {"skipped", "whole"}) {
            std::vector<std::string> args = {"render", "--path", path, "--frames", "10", "--size", "256x144",
                                             "--out-dir", dir + "/" + path + "-" + mode};
            if (std::string(mode) == "whole") args.push_back("--every-tile");
            RunResult r = runTarmac(args);
            ASSERT_EQ(r.exitCode, 0) << r.err;
            expectValidated(r);
        }
        for (const auto& f : std::filesystem::directory_iterator(dir + "/" + path + "-skipped"))
            expectSameImages(f.path().string(), dir + "/" + path + "-whole/" + f.path().filename().string(),
                             std::string(path) + " " + f.path().filename().string());
    }
}

// The counts `render --time` prints: on the top view most tiles hold no marking.
double reachedFraction(const std::vector<std::string>& view) {
    std::vector<std::string> args = {"render", "--time", "--repeat", "1", "--out",
                                     outputDir("screen-tiles-count") + "/out.png"};
    args.insert(args.end(), view.begin(), view.end());
    RunResult r = runTarmac(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::smatch m;
    std::regex line(R"(screen tiles a marking may reach: (\d+) of (\d+))");
    if (!std::regex_search(r.out, m, line)) {
        ADD_FAILURE() << "no tile count in: " << r.out;
        return -1;
    }
    return std::stod(m[1]) / std::stod(m[2]);
}

// The tiles the pavement fills whole, with no marking near, run the fills-only variant,
// and those with markings run the pass without the slices' fill areas: the touchdown
// view has many of each (the views above compare them with the whole pass).
TEST(ScreenTiles, PavementAwayFromMarkingsRunsTheFillsOnlyVariant) {
    for (const char* size : {"320x180", "1280x720"}) {
        std::vector<std::string> args = {"render", "--time", "--repeat", "1", "--size", size, "--out",
                                         outputDir("screen-tiles-filled") + "/out.png"};
        RunResult r = runTarmac(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::smatch m;
        ASSERT_TRUE(std::regex_search(
            r.out, m, std::regex(R"(reach: (\d+) of (\d+) .* (\d+) of them with the regions whole; filled flat: (\d+))")))
            << r.out;
        // Measured at 960x540: 797 of 2040 filled, 255 reached.
        EXPECT_GT(std::stod(m[4]), 0.2 * std::stod(m[2])) << size;
        // Of the reached, those with markings inside the runway, far from its edges, run
        // the whole pass without the slices' fill areas.
        EXPECT_GT(std::stod(m[3]), 0.2 * std::stod(m[1])) << size;
    }
}

TEST(ScreenTiles, MostOfASparseViewSkips) {
    double top = reachedFraction({"--eye", "0,58.25,2520", "--target", "0,58.25,0.001"});
    EXPECT_GT(top, 0.0);  // the runway is there
    EXPECT_LT(top, 0.15); // measured 0.083: the tiles holding ink are 0.081
    double away = reachedFraction({"--eye", "60000,0,500", "--target", "60000,1,0"});
    EXPECT_EQ(away, 0.0); // straight down, 60 km from the airport
    // The horizon crosses a row of 80 tiles: each is proven in bands of distance, and a
    // slice at the horizon reads nothing (markings.frag), so only the airport's remain.
    double approach = reachedFraction({"--approach", "8000"});
    EXPECT_GT(approach, 0.0);
    EXPECT_LT(approach, 0.01); // measured 7 of 3600; before the horizon was proven, 101
    double beside = reachedFraction({"--eye", "50000,58.25,100", "--target", "50000,2000,0.001"});
    EXPECT_EQ(beside, 0.0); // the horizon 50 km beside the airport: was every tile of its row
}

} // namespace
} // namespace tarmac::test
