// apt.dat from the command line: the datum in info, refusals with one line and exit 2,
// convert to glTF and back, help on every command, and every airport of the shared file
// rendered.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "airport/apt_dat.h"
#include "test_support.h"

using namespace tarmac;
namespace fs = std::filesystem;

namespace {

std::string sharedFile() { return test::sourcePath("tests/data/apt/xplane_airports_test_apt.dat"); }

void expectOneLineRefusal(const test::RunResult& r, const std::string& mention) {
    EXPECT_EQ(r.exitCode, 2) << r.err;
    std::vector<std::string> lines = test::lines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_NE(lines[0].find(mention), std::string::npos) << lines[0];
}

} // namespace

TEST(AptCli, InfoPrintsTheDatumAndTheImport) {
    test::RunResult r = test::runTarmac({"info", sharedFile(), "--airport", "LELL"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("datum: 41.52083333, 2.10500000 (1302 datum)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("import: LELL: 1 runways, 37 pavements, 354 linear features"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("runway 13/31"), std::string::npos) << r.out;
}

// LELL's lines cross and meet at nodes: hundreds of its segments lie under later
// markings, whose shares info counts, and --no-overlap-shares measures none.
TEST(AptCli, InfoCountsOverlapSharesUnlessTurnedOff) {
    test::RunResult on = test::runTarmac({"info", sharedFile(), "--airport", "LELL"});
    ASSERT_EQ(on.exitCode, 0) << on.err;
    size_t at = on.out.find("overlap shares: ");
    ASSERT_NE(at, std::string::npos) << on.out;
    size_t segments = 0, pairs = 0;
    ASSERT_EQ(std::sscanf(on.out.c_str() + at, "overlap shares: %zu segments near later markings, %zu pairs", &segments, &pairs), 2)
        << on.out.substr(at, 80);
    EXPECT_GT(segments, 100u);
    EXPECT_GE(pairs, segments);
    test::RunResult off = test::runTarmac({"info", sharedFile(), "--airport", "LELL", "--no-overlap-shares"});
    ASSERT_EQ(off.exitCode, 0) << off.err;
    EXPECT_EQ(off.out.find("overlap shares"), std::string::npos) << off.out;
}

TEST(AptCli, RefusalsAreOneLineWithExit2) {
    std::string dir = test::outputDir("apt-cli-refusals");
    expectOneLineRefusal(test::runTarmac({"info", sharedFile(), "--airport", "KBJX"}), "closest: KBJC");
    expectOneLineRefusal(test::runTarmac({"info", sharedFile()}), "name one with --airport ICAO (32 here: LELL, 5WI4");
    // Codes are upper case in the file; a user's lower case finds them.
    test::RunResult lower = test::runTarmac({"info", sharedFile(), "--airport", "kbjc"});
    EXPECT_EQ(lower.exitCode, 0) << lower.err;
    expectOneLineRefusal(test::runTarmac({"info", "--airport", "LELL"}), "--airport is for apt.dat files");
    std::string bad = dir + "/bad.dat";
    std::ofstream(bad) << "I\n1100 test\n\n1 100 0 0 BAD Bad\n120 line\n111 41.0 2.0 1\n111 41.0 x 1\n115 41 2\n99\n";
    expectOneLineRefusal(test::runTarmac({"info", bad, "--airport", "BAD"}), "bad.dat:7: node 'x' is not a number");
    expectOneLineRefusal(test::runTarmac({"render", bad, "--airport", "BAD", "--out", dir + "/x.png"}), "bad.dat:7:");
    EXPECT_FALSE(fs::exists(dir + "/x.png"));
    expectOneLineRefusal(test::runTarmac({"convert", sharedFile(), "--airport", "LELL", "--out", dir + "/no/x.glb"}),
                         "directory does not exist");
}

TEST(AptCli, ConvertWritesGlbThatLoadsBack) {
    std::string dir = test::outputDir("apt-cli-convert");
    test::RunResult r = test::runTarmac({"convert", sharedFile(), "--airport", "KBJC", "--out", dir + "/kbjc.glb"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::RunResult direct = test::runTarmac({"info", sharedFile(), "--airport", "KBJC"});
    test::RunResult back = test::runTarmac({"info", dir + "/kbjc.glb"});
    ASSERT_EQ(back.exitCode, 0) << back.err;
    auto field = [](const std::string& text, const std::string& name) {
        for (const std::string& l : test::lines(text))
            if (l.rfind(name, 0) == 0) return l;
        return std::string();
    };
    for (const char* name : {"markings:", "segments:", "runway 12L/30R"})
        EXPECT_EQ(field(direct.out, name), field(back.out, name)) << name;
    std::ifstream glb(dir + "/kbjc.glb", std::ios::binary);
    char magic[4] = {};
    glb.read(magic, 4);
    EXPECT_EQ(std::string(magic, 4), "glTF");
}

TEST(AptCli, EveryCommandHasHelpNamingAirport) {
    for (const char* command : {"render", "info", "view", "convert"}) {
        test::RunResult r = test::runTarmac({command, "--help"});
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_NE(r.out.find("--airport"), std::string::npos) << command << ":\n" << r.out;
    }
}

// Airports of the file render headless (default camera, validated): the first land
// airport, a heliport and a seaplane base (which have nothing tarmac draws) and the last.
// All 32 render in one process in ApiHost.EverySharedAptDatAirportRendersInOneContext
// (a process each cost 35 s of the suite).
TEST(AptCli, SharedAirportsOfEveryKindRender) {
    std::string dir = test::outputDir("apt-cli-all");
    std::ifstream in(sharedFile(), std::ios::binary);
    std::vector<std::string> all = aptDatAirports(in, sharedFile());
    ASSERT_EQ(all.size(), 32u);
    const std::vector<std::string> codes = {all[0], all[2], all[6], all[31]};
    for (const std::string& code : codes) {
        test::RunResult r = test::runTarmac(
            {"render", sharedFile(), "--airport", code, "--size", "96x64", "--out", dir + "/" + code + ".png"});
        EXPECT_EQ(r.exitCode, 0) << code << ": " << r.err;
        test::expectValidated(r);
        EXPECT_TRUE(fs::exists(dir + "/" + code + ".png")) << code;
    }
}
