// X-Plane apt.dat reader: its rows and refusals, the datum, line codes on nodes and the
// summary of what is left out, on small written cases and the shared file's header.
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

TEST(AptDat, ReadsTheSharedFileHeaderAirportsAndDatum) {
    std::vector<std::string> codes = allCodes();
    ASSERT_EQ(codes.size(), 32u);
    EXPECT_EQ(codes.front(), "LELL");
    AptAirport a = readAptDatFile(sharedFile(), "LELL");
    EXPECT_EQ(a.version, 1100);
    EXPECT_EQ(a.name, "Sabadell");
    ASSERT_TRUE(a.hasDatum);
    EXPECT_DOUBLE_EQ(a.datum.x, 41.520833333);
    EXPECT_DOUBLE_EQ(a.datum.y, 2.105);
    ASSERT_EQ(a.runways.size(), 1u);
    EXPECT_EQ(a.runways[0].ends[0].designator, "13");
    EXPECT_EQ(a.runways[0].ends[1].designator, "31");
    EXPECT_DOUBLE_EQ(a.runways[0].ends[1].displacedThreshold, 147);
    EXPECT_EQ(a.runways[0].ends[0].markings, 2);
    EXPECT_GT(a.skippedRows.at(1300), 0); // start locations: not used, counted
}

TEST(AptDat, LfAndCrlfReadAlike) {
    std::string rows = "120 Line\n111 10.0 20.0 1\n112 10.0001 20.0 10.0001 20.0001 1\n115 10.0002 20.0002\n";
    std::string crlf;
    for (char c : airport(rows)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    AptAirport a = read(airport(rows)), b = read(crlf);
    ASSERT_EQ(a.features.size(), 1u);
    ASSERT_EQ(b.features.size(), 1u);
    EXPECT_EQ(a.features[0].chains[0].nodes.size(), b.features[0].chains[0].nodes.size());
    EXPECT_EQ(a.features[0].name, b.features[0].name);
}

TEST(AptDat, UnknownAirportNamesTheClosestCodes) {
    try {
        readAptDatFile(sharedFile(), "LELX");
        FAIL() << "LELX read";
    } catch (const InputError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("no airport LELX"), std::string::npos) << m;
        EXPECT_NE(m.find("closest: LELL"), std::string::npos) << m;
    }
}

// Other airports are read for their header code only, and reading stops at the end of
// the asked one: rows that would be refused elsewhere in the file do not matter.
TEST(AptDat, StreamsToTheAskedAirportOnly) {
    std::string text = kHeader + "1 10 0 0 AAAA Before\n120 x\n111 999 999\n\n" +
                       "1 100 0 0 TEST Test\n120 A\n111 41.0 2.0 1\n115 41.0 2.001\n\n" +
                       "1 10 0 0 ZZZZ After\n111 not numbers\n";
    std::istringstream in(text + std::string(1 << 20, '#')); // and a tail never read
    AptAirport a = readAptDat(in, "test.dat", "TEST");
    EXPECT_EQ(a.features.size(), 1u);
    EXPECT_LT(size_t(in.tellg()), text.size());
    EXPECT_EQ(a.row, 8);
}

TEST(AptDat, MalformedRowsAreRefusedWithFileAndLine) {
    struct Case {
        std::string rows, mention;
    } cases[] = {
        {"100 30 1 0 0.25 0 0 0 13 41.5 2.1 0 0 2 0 0 0\n", "test.dat:5: a 100 (runway) row needs 26 fields"},
        {"100 x 1 0 0.25 0 0 0 13 41.5 2.1 0 0 2 0 0 0 31 41.6 2.2 0 0 2 0 0 0\n", "test.dat:5: runway width 'x'"},
        {"120 A\n111 91.0 2.0\n115 41.0 2.0\n", "test.dat:6: node latitude 91.0 is outside"},
        {"120 A\n112 41.0 2.0 41.0\n115 41.0 2.1\n", "test.dat:6: a 112 (node) row needs 5 to 13 fields"},
        {"111 41.0 2.0\n", "test.dat:5: node row 111 outside a 110, 120 or 130 feature"},
        {"110 1 0.25 0 Apron\n111 41.0 2.0\n111 41.1 2.0\n115 41.1 2.1\n", "test.dat:8: a 110 ring must close"},
        {"abc\n", "test.dat:5: row code 'abc' is not a number"},
        {"1302 datum_lat 95\n", "test.dat:5: datum_lat is out of range"},
        {"120 A\n111 41.0 2.0 1\n112 41.0 2.001 45.0 2.001 1\n115 41.0 2.002\n",
         "test.dat:7: a control point is 443 km from the airport's datum (at most 50 km)"},
        // Found by Fuzz.AptDat: the handle before the node, mirrored, lies at latitude 132.
        {"120 A\n111 41.0 2.0 1\n112 41.0 2.001 -50.0 2.001 1\n115 41.0 2.002\n",
         "test.dat:7: a control point mirrored about its node passes a pole (latitude 132"},
    };
    for (const Case& c : cases) {
        std::string m = refusal(airport(c.rows));
        EXPECT_NE(m.find(c.mention), std::string::npos) << "rows:\n" << c.rows << "message: " << m;
    }
    EXPECT_NE(refusal("X\n1100\n").find("test.dat:1: not an apt.dat file"), std::string::npos);
    EXPECT_NE(refusal("I\nabc\n").find("test.dat:2: version 'abc'"), std::string::npos);
}

TEST(AptDat, AChainThatNeverEndsIsRefused) {
    // Another feature starts before the chain ends.
    std::string m = refusal(airport("120 A\n111 41.0 2.0 1\n111 41.0 2.1 1\n120 B\n111 41.1 2.0\n115 41.1 2.1\n"));
    EXPECT_NE(m.find("test.dat:8: row 120 inside a chain that started at line 6"), std::string::npos) << m;
    // The file ends inside the chain.
    m = refusal(kHeader + "1 100 0 0 TEST Test\n120 A\n111 41.0 2.0 1\n111 41.0 2.1 1\n");
    EXPECT_NE(m.find("the file ends inside a chain that started at line 6"), std::string::npos) << m;
}

TEST(AptDat, AControlPointOnItsNodeIsAStraightSide) {
    // 112 with its handle on the node: the same straight line as 111.
    AptImport curved = buildAptScene(read(airport("120 A\n112 41.0 2.0 41.0 2.0 1\n115 41.0 2.001\n")), "t");
    AptImport straight = buildAptScene(read(airport("120 A\n111 41.0 2.0 1\n115 41.0 2.001\n")), "t");
    ASSERT_EQ(curved.scene.markings.size(), 1u);
    ASSERT_EQ(straight.scene.markings.size(), 1u);
    const Marking &a = curved.scene.markings[0], &b = straight.scene.markings[0];
    ASSERT_EQ(a.points.size(), b.points.size());
    for (size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_NEAR(glm::length(a.points[i] - b.points[i]), 0, 1e-9);
        EXPECT_NEAR(std::abs(a.normals[i].y), 1, 1e-9); // the line runs east: normals north
    }
}

TEST(AptDat, SplitCornersAndRepeatedNodesMerge) {
    // 112, 111, 112 at one place: one node, incoming handle from the first record (its
    // mirror), outgoing from the last.
    AptAirport a = read(airport("120 A\n111 41.0 2.0 1\n112 41.001 2.0 41.002 2.0 1\n111 41.001 2.0 1\n"
                                "112 41.001 2.0 41.001 2.001 3\n111 41.001 2.0 3\n115 41.002 2.002\n"));
    ASSERT_EQ(a.features.size(), 1u);
    const std::vector<AptNode>& n = a.features[0].chains[0].nodes;
    ASSERT_EQ(n.size(), 3u);
    EXPECT_EQ(a.mergedRecords, 3);
    EXPECT_EQ(a.nodeRecords, 6);
    EXPECT_NEAR(n[1].in.x, 41.0, 1e-12);            // the mirror of the first record's handle
    EXPECT_NEAR(n[1].in.y, 2.0, 1e-12);
    EXPECT_EQ(n[1].out, glm::dvec2(41.001, 2.0));   // the last record is straight
    EXPECT_EQ(n[1].lineCodes, std::vector<int>{3}); // codes of the last record
    EXPECT_EQ(a.features[0].nodeRecords, 6);
}

TEST(AptDat, EmptyFeaturesAndOnePointChainsAreSkippedAndCounted) {
    AptImport imp = buildAptScene(read(airport("120 Empty\n120 Dot\n111 41.0 2.0 1\n115 41.0 2.0\n"
                                               "110 1 0.25 0 Empty apron\n130 Boundary\n"
                                               "120 Real\n111 41.0 2.0 1\n115 41.0 2.001\n")),
                                  "t");
    EXPECT_EQ(imp.airport.features.size(), 1u);
    EXPECT_EQ(imp.airport.emptyFeatures, 4);
    EXPECT_EQ(imp.airport.droppedChains, 1);
    EXPECT_EQ(imp.scene.markings.size(), 1u);
    std::string summary = importSummary(imp);
    EXPECT_NE(summary.find("4 empty features"), std::string::npos) << summary;
}

TEST(AptDat, LineAndLightCodesInEitherOrder) {
    AptAirport a = read(airport("120 A\n111 41.0 2.0 102 1\n111 41.0 2.001 3 101\n115 41.0 2.002\n"));
    const std::vector<AptNode>& n = a.features[0].chains[0].nodes;
    EXPECT_EQ(n[0].lineCodes, std::vector<int>{1});
    EXPECT_EQ(n[0].lightCode, 102);
    EXPECT_EQ(n[1].lineCodes, std::vector<int>{3});
    EXPECT_EQ(n[1].lightCode, 101);
    AptImport imp = buildAptScene(a, "t");
    EXPECT_EQ(imp.stats.lightSegments, 2);
    // Line 1 then line 3 (two strokes in one marking): two markings, split where the
    // code changes.
    EXPECT_EQ(imp.scene.markings.size(), 2u);
}

TEST(AptDat, DatumFallsBackToTheFirstRunwayThenTheFirstNode) {
    AptImport r = buildAptScene(
        read(airport("100 30 1 0 0.25 0 0 0 09 41.0 2.0 0 0 1 0 0 0 27 41.0 2.02 0 0 1 0 0 0\n")), "t");
    EXPECT_EQ(r.datumSource, "first runway");
    EXPECT_DOUBLE_EQ(r.frame.datum().y, 2.01);
    AptImport n = buildAptScene(read(airport("120 A\n111 41.5 2.5 1\n115 41.5 2.501\n")), "t");
    EXPECT_EQ(n.datumSource, "first node");
    EXPECT_EQ(n.frame.datum(), glm::dvec2(41.5, 2.5));
}

// WorldEditor's nodes with two line codes (St Petersburg, Sochi: `111 lat lon 20 22`): each
// code is a marking of its own, starting at the first node that carries it and running on
// while the following nodes carry it too. Was refused whole ("two line codes on one node").
TEST(AptDat, EveryLineCodeOnANodeIsDrawn) {
    // Nodes 0-2 carry 1 and 3, node 3 only 1: line 1 runs the whole chain, line 3 its first
    // three segments (the one from node 3 does not carry it).
    AptAirport a = read(airport("120 A\n111 41.0 2.0 1 3\n111 41.0 2.001 3 1 102\n111 41.0 2.002 1 3\n"
                                "111 41.0 2.003 1\n115 41.0 2.004\n"));
    const std::vector<AptNode>& n = a.features[0].chains[0].nodes;
    EXPECT_EQ(n[0].lineCodes, (std::vector<int>{1, 3}));
    EXPECT_EQ(n[1].lineCodes, (std::vector<int>{3, 1}));
    EXPECT_EQ(n[1].lightCode, 102);
    AptImport imp = buildAptScene(a, "t");
    EXPECT_EQ(imp.stats.segments, 4);
    EXPECT_EQ(imp.stats.lightSegments, 1);
    // Markings are named by their line type: the longest of each spans its segments.
    size_t one = 0, three = 0;
    double oneLength = 0, threeLength = 0;
    for (const Marking& m : imp.scene.markings) {
        double length = 0;
        for (size_t i = 1; i < m.points.size(); ++i) length += glm::length(m.points[i] - m.points[i - 1]);
        if (m.name.find("line 1 ") != std::string::npos) ++one, oneLength = std::max(oneLength, length);
        if (m.name.find("line 3 ") != std::string::npos) ++three, threeLength = std::max(threeLength, length);
    }
    EXPECT_GE(one, 1u);
    EXPECT_GE(three, 1u);
    // 0.001 degree of longitude at 41 degrees north: 84 m; line 1 spans 4, line 3 spans 3.
    EXPECT_NEAR(oneLength, 4 * 84.0, 4.0);
    EXPECT_NEAR(threeLength, 3 * 84.0, 4.0);
}

// What the import leaves out is said under its own name: rows it does not read are not
// "skipped" lights (the summary said "skipped rows not used" when nothing was lit).
TEST(AptDat, SummaryNamesWhatIsLeftOut) {
    AptImport imp = buildAptScene(read(airport("1300 41.0 2.0 90 gate jets Gate 1\n120 A\n111 41.0 2.0 1\n115 41.0 2.001\n")),
                                  "t");
    std::string summary = importSummary(imp);
    EXPECT_NE(summary.find("left out: rows not read: 1300 x1"), std::string::npos) << summary;
    EXPECT_EQ(summary.find("light"), std::string::npos) << summary;
    EXPECT_EQ(summary.find("skipped"), std::string::npos) << summary;
    imp = buildAptScene(read(airport("120 A\n111 41.0 2.0 1 102\n115 41.0 2.001\n")), "t");
    EXPECT_NE(importSummary(imp).find("left out: lights on 1 segments (not drawn)"), std::string::npos) << importSummary(imp);
}

// An airport in the 810 layout (code-10 rows only) is refused by name, not opened empty
// with exit 0 ("rows not used: 10 x258" was all a user got).
TEST(AptDat, The810LayoutIsRefusedNotOpenedEmpty) {
    std::string rows = "10 41.0 2.0 09x 90.0 3000 0.0 0.0 150 111111 01 0 0 0.25 0 0300.0300\n"
                       "10 41.001 2.0 xxx 90.0 500 0.0 0.0 75 111111 01 0 0 0.25 0 0300.0300\n";
    try {
        buildAptScene(read(airport(rows)), "old.dat");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("old.dat:"), std::string::npos) << what;
        EXPECT_NE(what.find("TEST is in the 810 layout (2 code-10"), std::string::npos) << what;
    }
}
