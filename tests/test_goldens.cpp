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

#include "scene/image_io.h"
#include "scene_fixtures.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {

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
        // Through the same gate: say how far the new image is from the old one, and do not
        // count the run as a pass (it compared nothing).
        std::string was = "new";
        if (fs::exists(goldenPath)) {
            test::ImageDiff old = test::compareImages(readPng(goldenPath), readPng(actualPath));
            was = std::to_string(old.differing) + " pixels beyond the tolerance, worst " + std::to_string(old.worst);
        }
        fs::copy_file(actualPath, goldenPath, fs::copy_options::overwrite_existing);
        std::ofstream(driverPath) << deviceLine(r.err) << "\n";
        std::printf("rewrote %s (%s)\n", goldenPath.c_str(), was.c_str());
        GTEST_SKIP() << "rewrote " << goldenPath << " (" << was << "): an update run checks nothing";
    }
    ASSERT_TRUE(fs::exists(goldenPath)) << "missing golden " << goldenPath
                                        << " (run the tests with TARMAC_UPDATE_GOLDENS=1 to create it)";
    std::string recorded;
    std::getline(std::ifstream(driverPath), recorded);
    PngImage golden = readPng(goldenPath), actual = readPng(actualPath);
    ASSERT_EQ(golden.width, actual.width);
    ASSERT_EQ(golden.height, actual.height);
    ASSERT_EQ(golden.channels, actual.channels);
    PngImage diff;
    test::ImageDiff d = test::compareImages(golden, actual, &diff);
    size_t differing = d.differing;
    int worst = d.worst;
    double fraction = d.fraction;
    if (fraction > test::kAllowedFraction) {
        writePng(dir + "/" + name + ".diff.png", diff);
        std::ofstream(dir + "/" + name + ".metrics.txt")
            << "differing_pixels " << differing << "\nfraction " << fraction << "\nworst_channel_delta " << worst
            << "\ngolden_driver " << recorded << "\nactual_driver " << deviceLine(r.err) << "\n";
    }
    EXPECT_LE(fraction, test::kAllowedFraction)
        << name << ": " << differing << " pixels differ by more than " << test::kChannelTolerance << " (worst " << worst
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

// X-Plane apt.dat airports from tests/data/apt, top down: Sabadell (LELL) whole, and close
// up where a runway hold line crosses a curved taxiway centre line; KBJC's runways and
// black-bordered lines.
TEST(Golden, AptLellAbove) {
    checkGolden("apt-lell-above", {"render", test::sourcePath("tests/data/apt/xplane_airports_test_apt.dat"),
                                   "--airport", "LELL", "--eye", "0,0,1100", "--target", "0,0.01,0", "--fov", "50",
                                   "--size", "400x400"});
}

TEST(Golden, AptLellHoldLine) {
    checkGolden("apt-lell-hold", {"render", test::sourcePath("tests/data/apt/xplane_airports_test_apt.dat"),
                                  "--airport", "LELL", "--eye", "-50,-15,45", "--target", "-50,-14.99,0", "--fov",
                                  "40", "--size", "400x400"});
}

TEST(Golden, AptFmeeAbove) { // a second source of real scenery: WorldEditor's bordered lines, helipads
    checkGolden("apt-fmee-above", {"render", test::sourcePath("tests/data/apt/fmee_apt.dat"), "--airport", "FMEE",
                                   "--eye", "320,30,3000", "--target", "320,30.01,0", "--fov", "60", "--size", "400x400"});
}

// More real scenery (tests/data/README.md): apt.dat 1000 with two line types on nodes, the
// 850 layout, and transparent helipads painted over the pavement beneath.
TEST(Golden, AptUrssAbove) {
    checkGolden("apt-urss-above", {"render", test::sourcePath("tests/data/apt/urss_apt.dat"), "--airport", "URSS",
                                   "--eye", "-900,0,3000", "--target", "-900,0.01,0", "--fov", "60", "--size", "400x400"});
}

TEST(Golden, AptUlliAbove) {
    checkGolden("apt-ulli-above", {"render", test::sourcePath("tests/data/apt/ulli_apt.dat"), "--airport", "ULLI",
                                   "--eye", "-800,-400,6000", "--target", "-800,-399.99,0", "--fov", "60", "--size",
                                   "400x400"});
}

TEST(Golden, AptSx21Above) {
    checkGolden("apt-sx21-above", {"render", test::sourcePath("tests/data/apt/starbase_apt.dat"), "--airport", "SX21",
                                   "--eye", "-125,17,320", "--target", "-125,17.01,0", "--fov", "60", "--size", "400x400"});
}

TEST(Golden, AptKbjcAbove) {
    checkGolden("apt-kbjc-above", {"render", test::sourcePath("tests/data/apt/xplane_airports_test_apt.dat"),
                                   "--airport", "KBJC", "--eye", "0,0,2600", "--target", "0,0.01,0", "--fov", "50",
                                   "--size", "400x400"});
}
