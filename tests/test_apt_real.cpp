// Real airports: those copied from other public scenery (FMEE, URSS, ULLI, SX21; licences
// beside them in tests/data/apt) and all 32 of the shared file, counted against their rows.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "airport/apt_dat.h"
#include "airport/apt_scene.h"
#include "airport/bezier_fit.h"
#include "airport/local_frame.h"
#include "apt_test_support.h"
#include "marking/curve.h"
#include "marking/gpu_image_check.h"
#include "marking/prepared_scene.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::apt_test;

// Real airports from other public scenery than the shared file (tests/data/README.md):
// each one's feature, node, runway and helipad rows as counted from its text, against
// what the reader kept, and a prepared scene whose GPU buffers pass the CPU's check.
static AptImport realAirport(const std::string& file, const std::string& icao, int runways, int helipads) {
    std::string path = test::sourcePath("tests/data/apt/" + file);
    RawCounts raw = rawCounts(path)[icao];
    AptImport imp = importAptDat(path, icao);
    const AptAirport& a = imp.airport;
    int rows = 0, nodes = 0;
    for (auto [k, n] : raw.features) rows += n;
    for (auto [k, n] : raw.nodes) nodes += n;
    EXPECT_EQ(int(a.features.size()) + a.emptyFeatures, rows) << icao;
    EXPECT_EQ(a.nodeRecords, nodes) << icao;
    EXPECT_EQ(int(a.runways.size()), raw.runways) << icao;
    EXPECT_EQ(int(a.helipads.size()), raw.helipads) << icao;
    EXPECT_EQ(raw.runways, runways) << icao;
    EXPECT_EQ(raw.helipads, helipads) << icao;
    EXPECT_EQ(checkGpuImages(prepareScene(imp.scene, {})).problem, "") << icao;
    return imp;
}

// St Denis Gillot (WorldEditor 1.6, apt.dat 1100): its black-bordered lines each carry
// their cores on rims.
TEST(AptReal, FmeeBorderedLinesCarryTheirCoresOnRims) {
    AptImport imp = realAirport("fmee_apt.dat", "FMEE", 2, 2);
    EXPECT_EQ(imp.datumSource, "1302 datum");
    size_t borders = 0, onRims = 0;
    for (const Marking& m : imp.scene.markings) {
        if (m.normals.empty()) continue; // runway and helipad markings
        borders += m.color.x < 0.05f && m.color.y < 0.05f;
        onRims += m.rim.w > 0;
    }
    EXPECT_GT(borders, 20u);
    EXPECT_GE(onRims, borders); // every border carries at least one core
}

// Sochi (apt.dat 1000): WorldEditor's nodes with two line types ('111 lat lon 1 22'),
// which the reader once refused whole; each type is drawn.
TEST(AptReal, UrssNodesWithTwoLineTypesDrawBoth) {
    AptImport imp = realAirport("urss_apt.dat", "URSS", 2, 0);
    size_t twoTypes = 0;
    for (const AptFeature& f : imp.airport.features)
        for (const AptChain& ch : f.chains)
            for (const AptNode& n : ch.nodes) twoTypes += n.lineCodes.size() >= 2;
    EXPECT_GT(twoTypes, 20u);
    EXPECT_GT(imp.scene.markings.size(), 1000u);
}

// Pulkovo (apt.dat 850, the oldest layout the reader takes): no datum row, so the first
// runway's middle.
TEST(AptReal, Ulli850LayoutOpens) {
    AptImport imp = realAirport("ulli_apt.dat", "ULLI", 2, 0);
    EXPECT_EQ(imp.airport.version, 850);
    EXPECT_EQ(imp.datumSource, "first runway");
    EXPECT_GT(imp.scene.markings.size(), 1000u);
}

// A heliport of one grass pad (surface, no paint) and, in the same file, an airport
// whose two helipads are transparent (15: X-Plane paints them over what lies beneath).
TEST(AptReal, StarbaseHeliportAndTransparentPads) {
    AptImport heli = realAirport("starbase_apt.dat", "Srpt", 0, 1);
    EXPECT_EQ(heli.datumSource, "first helipad");
    EXPECT_EQ(heli.stats.unpavedHelipads, 1);
    EXPECT_EQ(heli.scene.regions.size(), 1u);
    AptImport site = realAirport("starbase_apt.dat", "SX21", 1, 2);
    size_t hs = 0;
    for (const Marking& m : site.scene.markings) hs += m.name.find(" H leg") != std::string::npos;
    EXPECT_EQ(hs, 4u);
    EXPECT_EQ(site.stats.unpavedHelipads, 0);
}

// Counts against the file's own rows, for all 32 airports: features, node rows, and
// the nodes and segments the import drew from them.
TEST(AptShared, EveryAirportImportsWithTheFilesCounts) {
    std::map<std::string, RawCounts> raw = rawCounts();
    int features = 0, rawFeatures = 0, rawLineNodes = 0, rawLineFeatures = 0;
    for (const std::string& code : allCodes()) {
        AptImport imp = importAptDat(sharedFile(), code);
        const AptAirport& a = imp.airport;
        const RawCounts& r = raw[code];
        int rows = 0, nodes = 0;
        for (auto [k, n] : r.features) rows += n;
        for (auto [k, n] : r.nodes) nodes += n;
        rawFeatures += rows;
        rawLineFeatures += r.features.count(120) ? r.features.at(120) : 0;
        rawLineNodes += r.nodes.count(120) ? r.nodes.at(120) : 0;
        EXPECT_EQ(int(a.features.size()) + a.emptyFeatures, rows) << code;
        features += int(a.features.size()) + a.emptyFeatures;
        EXPECT_EQ(a.nodeRecords, nodes) << code;
        int kept = 0, drawnNodes = 0, drawnSegments = 0, pavements = 0, lines = 0;
        for (const AptFeature& f : a.features) {
            pavements += f.code == 110, lines += f.code == 120;
            for (const AptChain& ch : f.chains) {
                kept += int(ch.nodes.size());
                if (f.code == 130) continue; // boundaries draw nothing
                drawnNodes += int(ch.nodes.size());
                drawnSegments += int(ch.closed ? ch.nodes.size() : ch.nodes.size() - 1);
            }
        }
        EXPECT_EQ(kept + a.mergedRecords + a.droppedNodeRecords, a.nodeRecords) << code;
        EXPECT_EQ(imp.stats.pavements, pavements) << code;
        EXPECT_EQ(imp.stats.linearFeatures, lines) << code;
        EXPECT_EQ(imp.stats.nodes, drawnNodes) << code;
        EXPECT_EQ(imp.stats.segments, drawnSegments) << code;
    }
    EXPECT_EQ(features, rawFeatures);
    // As tests/data/README.md counts them: 825 linear features with 3006 nodes.
    EXPECT_EQ(rawLineFeatures, 825);
    EXPECT_EQ(rawLineNodes, 3006);
}

// Import and grid build of all 32 airports in one process: each gives markings and a
// pyramid whose GPU buffers pass the CPU's check. How long it takes is the timing
// program's figure (tarmac_prepare_timing apt FILE), not a test's.
TEST(AptShared, ImportAndGridOfAll32) {
    std::vector<std::string> codes = allCodes();
    ASSERT_EQ(codes.size(), 32u);
    size_t segments = 0, marked = 0;
    for (const std::string& code : codes) {
        PreparedScene p = prepareScene(importAptDat(sharedFile(), code).scene, {});
        EXPECT_EQ(checkGpuImages(p).problem, "") << code;
        segments += p.segments.size();
        marked += !p.segments.empty();
    }
    std::printf("import + grid of %zu airports: %zu with markings, %zu segments\n", codes.size(), marked, segments);
    // 13 of 32 when written: the others are heliports, or unpaved fields, whose runways
    // carry no paint (AptRunway.UnpavedRunwaysAreNotPaintedAndShouldersAreCounted).
    EXPECT_GE(marked, 13u);
    EXPECT_GT(segments, 10000u); // 11,040 when written
}

// The taxi path on an apt.dat airport follows its longest taxiway centre line (painted
// yellow, line type 1 or 51), not a line across the scene's bounds.
TEST(AptShared, TaxiRouteFollowsTheLongestCentreLine) {
    Scene scene = importAptDat(sharedFile(), "KBJC").scene;
    ASSERT_GE(scene.taxiRoute.size(), 2u);
    double length = 0;
    for (size_t i = 1; i < scene.taxiRoute.size(); ++i) length += glm::length(scene.taxiRoute[i] - scene.taxiRoute[i - 1]);
    std::printf("KBJC taxi route: %zu points, %.0f m\n", scene.taxiRoute.size(), length);
    EXPECT_GT(length, 200.0);
    // Every route point is a point of a yellow marking (the centre line drawn there).
    for (glm::dvec2 p : scene.taxiRoute) {
        double nearest = 1e300;
        for (const Marking& m : scene.markings)
            if (m.color.x > m.color.z + 0.2f) // yellow: red well over blue
                for (glm::dvec2 q : m.points) nearest = std::min(nearest, glm::length(q - p));
        EXPECT_LT(nearest, 0.01);
    }
}
