// Golden-image tests of colour renders. Gate: a pixel differs when any channel is off by
// more than kChannelTolerance; the test fails when more than kAllowedFraction of pixels
// differ. On failure the actual image, an amplified diff and the metrics go under the
// build tree's test-output/goldens/. TARMAC_UPDATE_GOLDENS=1 rewrites the goldens and
// the driver identity beside them. A missing golden fails.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "image_io.h"
#include "test_scenes.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {

constexpr int kChannelTolerance = 2;
constexpr double kAllowedFraction = 0.002;

std::string deviceLine(const std::string& err) {
    for (const std::string& l : test::lines(err))
        if (l.rfind("device: ", 0) == 0) return l.substr(8);
    return "(unknown)";
}

void checkGolden(const std::string& name, std::vector<std::string> args) {
    std::string dir = test::outputDir("goldens-" + name);
    std::string actualPath = dir + "/" + name + ".actual.png";
    args.insert(args.end(), {"--out", actualPath});
    test::RunResult r = test::runTarmac(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    std::string goldenPath = test::sourcePath("tests/goldens/" + name + ".png");
    std::string driverPath = test::sourcePath("tests/goldens/DRIVER.txt");
    if (const char* update = std::getenv("TARMAC_UPDATE_GOLDENS"); update && std::string(update) == "1") {
        fs::copy_file(actualPath, goldenPath, fs::copy_options::overwrite_existing);
        std::ofstream(driverPath) << deviceLine(r.err) << "\n";
        std::printf("updated %s\n", goldenPath.c_str());
        return;
    }
    ASSERT_TRUE(fs::exists(goldenPath)) << "missing golden " << goldenPath
                                        << " (run the tests with TARMAC_UPDATE_GOLDENS=1 to create it)";
    std::string recorded;
    std::getline(std::ifstream(driverPath), recorded);
    PngImage golden = readPng(goldenPath), actual = readPng(actualPath);
    ASSERT_EQ(golden.width, actual.width);
    ASSERT_EQ(golden.height, actual.height);
    ASSERT_EQ(golden.channels, actual.channels);
    size_t pixels = size_t(golden.width) * golden.height, differing = 0;
    int worst = 0;
    PngImage diff{golden.width, golden.height, 4, 8, {}};
    for (size_t i = 0; i < pixels; ++i) {
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(golden.samples[i * 4 + c]) - int(actual.samples[i * 4 + c])));
        worst = std::max(worst, d);
        differing += d > kChannelTolerance;
        uint16_t v = uint16_t(std::min(255, d * 16));
        diff.samples.insert(diff.samples.end(), {v, uint16_t(d > kChannelTolerance ? 255 : 0), v, 255});
    }
    double fraction = double(differing) / double(pixels);
    if (fraction > kAllowedFraction) {
        writePng(dir + "/" + name + ".diff.png", diff);
        std::ofstream(dir + "/" + name + ".metrics.txt")
            << "differing_pixels " << differing << "\nfraction " << fraction << "\nworst_channel_delta " << worst
            << "\ngolden_driver " << recorded << "\nactual_driver " << deviceLine(r.err) << "\n";
    }
    EXPECT_LE(fraction, kAllowedFraction)
        << name << ": " << differing << " pixels differ by more than " << kChannelTolerance << " (worst " << worst
        << "); actual, diff and metrics in " << dir << "; golden made on '" << recorded << "', this run on '"
        << deviceLine(r.err) << "'";
}

} // namespace

// The default airport from the README's two views (touchdown from 3 m; approach from 2 km
// on a 3 degree slope towards the aiming point) and from above.
TEST(Golden, AirportTouchdown) {
    checkGolden("airport-touchdown", {"render", "--eye", "-1300,-4,3", "--target", "-1000,0,0.5", "--size", "480x270"});
}

TEST(Golden, AirportApproach) {
    checkGolden("airport-approach",
                {"render", "--eye", "-3195,0,104.8", "--target", "-1195,0,0", "--fov", "25", "--size", "480x270"});
}

TEST(Golden, AirportFromAbove) {
    checkGolden("airport-above", {"render", "--eye", "1000,200,400", "--target", "1000,200.01,0", "--size", "480x270"});
}

TEST(Golden, BuildingScene) {
    checkGolden("building", {"render", test::sceneFile("golden-building", test::buildingScene()), "--eye", "0,-30,12",
                             "--target", "0,5,0", "--size", "320x200"});
}

TEST(Golden, CurvedOblique) {
    checkGolden("curved-oblique", {"render", test::sceneFile("golden-curved", test::curvedScene()), "--eye",
                                   "-20,-28,18", "--target", "0,0,0", "--size", "320x200"});
}
