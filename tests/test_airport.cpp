// The default airport: the committed asset is what the generator writes, and the scene
// holds what the issue asks of it.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "airport/builtin_scene.h"
#include "airport/default_airport.h"
#include "scene/gltf_loader.h"
#include "test_support.h"

using namespace tarmac;

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
int count(const Scene& s, const std::string& prefix) {
    int n = 0;
    // Loaded markings are named by their place in the file: "mesh 12 'NAME' primitive 0".
    for (const Marking& m : s.markings) n += m.name.find("'" + prefix) != std::string::npos;
    return n;
}
} // namespace

TEST(DefaultAirport, AssetMatchesTheGenerator) {
    std::string committed = slurp(test::sourcePath("assets/default_airport.gltf"));
    std::string generated = slurp(TARMAC_GENERATED_AIRPORT);
    ASSERT_FALSE(generated.empty());
    EXPECT_TRUE(committed == generated)
        << "assets/default_airport.gltf differs from what app/default_airport.cpp generates: run "
           "`cmake --build build --target update-default-airport` and commit the file";
}

TEST(DefaultAirport, BuiltInSceneIsTheAsset) {
    Scene builtin = builtinScene(), asset = loadGltf(test::sourcePath("assets/default_airport.gltf"));
    ASSERT_EQ(builtin.markings.size(), asset.markings.size());
    EXPECT_EQ(builtin.ground.size(), asset.ground.size());
    EXPECT_EQ(builtin.runways.size(), 1u);
}

TEST(DefaultAirport, HoldsTheMarkingsOfAPrecisionRunway) {
    Scene s = loadGltf(test::sourcePath("assets/default_airport.gltf"));
    EXPECT_EQ(count(s, "runway 09 threshold stripe"), 12);
    EXPECT_EQ(count(s, "runway 27 threshold stripe"), 12);
    EXPECT_EQ(count(s, "runway 09 aiming point"), 2);
    EXPECT_EQ(count(s, "runway 09 touchdown zone"), 2 * (3 + 2 + 2 + 1 + 1));
    EXPECT_GE(count(s, "runway 09 designator"), 2);
    EXPECT_EQ(count(s, "runway side stripe"), 2);
    EXPECT_EQ(count(s, "hold-short"), 2 * 4); // a solid and a dashed pair on each of 4 connectors
    EXPECT_EQ(count(s, "stand "), 2 * 3);     // lead-in and stop bar for each stand
    ASSERT_EQ(s.runways.size(), 1u);
    EXPECT_EQ(s.runways[0].threshold1, glm::dvec2(-1500, 0));
    EXPECT_EQ(s.runways[0].threshold2, glm::dvec2(1500, 0));
    EXPECT_GT(s.taxiRoute.size(), 5u);
    // The centre line: 120 ft stripes with 80 ft gaps, 36 in wide.
    for (const Marking& m : s.markings)
        if (m.name.find("'runway centre line'") != std::string::npos) {
            EXPECT_NEAR(m.dashOn, 36.576, 1e-6);
            EXPECT_NEAR(m.dashOff, 24.384, 1e-6);
            EXPECT_NEAR(m.width, 0.9144, 1e-6);
        }
    // Threshold stripes: 150 ft long and 5.75 ft wide.
    for (const Marking& m : s.markings)
        if (m.name.find("'runway 09 threshold stripe'") != std::string::npos) {
            EXPECT_NEAR(glm::length(m.points[1] - m.points[0]), 45.72, 1e-4);
            EXPECT_NEAR(m.width, 1.7526, 1e-6);
            EXPECT_EQ(m.cap, Cap::Butt);
        }
}

// The connectors' pavement stops on the runway's and the taxiway's edges, where an exit's
// inner edge only touches the taxiway's (tangentially, within rounding either way): over
// many dimensions every ring is valid and lies between the two edges it stops on.
TEST(DefaultAirport, ConnectorPavementStopsOnTheEdgesForAnyDimensions) {
    int checked = 0;
    for (int k = 0; k < 40; ++k) {
        AirportSpec spec;
        spec.taxiwayOffset = 150 + 3.77 * k;
        spec.taxiwayWidth = 10 + 0.41 * k;
        spec.turnRadius = 30 + 0.93 * k;
        spec.exitDistance = 1500 + 11.3 * k;
        SCOPED_TRACE("spec " + std::to_string(k));
        Scene s = defaultAirport(spec);
        ASSERT_NO_THROW(validateScene(s));
        const double runwayEdge = 0.5 * spec.runwayWidth + 1.5;
        const double taxiwayFar = spec.taxiwayOffset + 0.5 * spec.taxiwayWidth;
        for (const Region& r : s.regions) {
            if (r.name.rfind("connector", 0) != 0) continue;
            ASSERT_EQ(r.rings.size(), 1u);
            const Ring& ring = r.rings[0];
            EXPECT_GE(ring.points.size(), 6u) << r.name;
            for (glm::dvec2 p : ring.points) {
                EXPECT_GE(p.y, runwayEdge - 1e-6) << r.name << ": inside the runway";
                EXPECT_LE(p.y, taxiwayFar + 1e-6) << r.name;
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 160);
}
