// What an apt.dat airport draws: line styles and borders, runway markings by their code,
// designators, helipads, unpaved runways and pavement with holes and Bezier edges.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "airport/apt_dat.h"
#include "airport/apt_scene.h"
#include "airport/bezier_fit.h"
#include "airport/local_frame.h"
#include "marking/fill_grid.h"
#include "apt_test_support.h"
#include "marking/curve.h"
#include "marking/gpu_image_check.h"
#include "marking/prepared_scene.h"
#include "test_support.h"

using namespace tarmac;
using namespace tarmac::apt_test;

TEST(AptLines, HoldLinesPutTheirDashesOnTheLeft) {
    // A runway hold line drawn east: the dashed pair north (left) of the solid pair.
    AptImport imp = buildAptScene(read(airport("120 Hold\n111 41.0 2.0 4\n115 41.0 2.0005\n")), "t");
    ASSERT_EQ(imp.scene.markings.size(), 2u);
    const Marking &dashed = imp.scene.markings[0], &solid = imp.scene.markings[1];
    EXPECT_GT(dashed.dashOn, 0);
    EXPECT_EQ(solid.dashOn, 0);
    EXPECT_EQ(dashed.lines, 2);
    EXPECT_GT(dashed.points[0].y, solid.points[0].y);
    EXPECT_NEAR(dashed.points[0].y - solid.points[0].y, 4 * 6 * 0.0254, 1e-9);
    // Drawn west, the dashes go south.
    AptImport back = buildAptScene(read(airport("120 Hold\n111 41.0 2.0005 4\n115 41.0 2.0\n")), "t");
    EXPECT_LT(back.scene.markings[0].points[0].y, back.scene.markings[1].points[0].y);
}

TEST(AptLines, BlackBorderedLinesPaintABlackStrokeUnder) {
    AptImport imp = buildAptScene(read(airport("120 Edge\n111 41.0 2.0 53\n115 41.0 2.0005\n")), "t");
    ASSERT_EQ(imp.scene.markings.size(), 2u);
    const Marking &border = imp.scene.markings[0], &line = imp.scene.markings[1];
    EXPECT_LT(border.color.x, 0.05f);
    EXPECT_EQ(line.lines, 2);
    // Two 6 in lines 6 in apart (18 in across) with 6 in of black each side.
    EXPECT_NEAR(border.width, 30 * 0.0254, 1e-9);
    EXPECT_GT(line.color.x, 0.5f);
}

// A bordered line with corners is one marking per run: every run's black goes under every
// run's yellow (a later run's border painted a black notch into the corner before), and the
// border ends as its line ends: cut under a cut line, round under a round one.
TEST(AptLines, BordersGoUnderAllTheYellowAndEndAsTheLineEnds) {
    AptImport edge = buildAptScene(
        read(airport("120 Edge\n111 41.0 2.0 53\n111 41.0 2.0005 53\n111 41.0004 2.0005 53\n115 41.0004 2.001\n")), "t");
    const std::vector<Marking>& m = edge.scene.markings;
    ASSERT_EQ(m.size(), 6u); // three runs, each a border and its line
    for (size_t k = 0; k < 6; ++k) {
        bool black = m[k].color.x < 0.05f;
        EXPECT_EQ(black, k < 3) << "marking " << k << " (" << m[k].name << ")";
        if (black) EXPECT_EQ(m[k].cap, Cap::Butt) << "the edge line's two lines end cut";
    }
    AptImport centre = buildAptScene(read(airport("120 Centre\n111 41.0 2.0 51\n111 41.0 2.0005 51\n115 41.0004 2.0005\n")), "t");
    ASSERT_EQ(centre.scene.markings.size(), 4u);
    EXPECT_LT(centre.scene.markings[1].color.x, 0.05f);
    EXPECT_EQ(centre.scene.markings[0].cap, Cap::Round); // under a solid line that ends round
    EXPECT_EQ(centre.scene.markings[2].cap, Cap::Round);
}

// The farthest and nearest reach from the threshold `t` along `h` of the markings whose
// name holds `what`, metres.
static std::pair<double, double> reach(const Scene& s, const std::string& what, glm::dvec2 t, glm::dvec2 h) {
    double lo = 1e9, hi = -1e9;
    for (const Marking& m : s.markings)
        if (m.name.find(what) != std::string::npos)
            for (glm::dvec2 p : m.points) lo = std::min(lo, glm::dot(p - t, h)), hi = std::max(hi, glm::dot(p - t, h));
    return {lo, hi};
}

// A parallel runway's letter in its own row between the threshold and the number, the
// centre line beginning past both; a leading zero kept outside the FAA's rules and dropped
// under them (by 1302 country, then region code, then a K code).
TEST(AptRunway, DesignatorLetterRowAndLeadingZeroByConvention) {
    std::string row = "100 45 1 0 0.25 0 0 0 09L 41.0 2.0 0 0 3 0 0 0 27R 41.0 2.0357 0 0 3 0 0 0\n";
    AptImport imp = buildAptScene(read(airport("1302 country Spain\n" + row)), "t");
    const Scene& s = imp.scene;
    glm::dvec2 t = imp.frame.toLocal({41.0, 2.0}), h = glm::normalize(imp.frame.toLocal({41.0, 2.0357}) - t);
    auto letter = reach(s, "runway 09L designator L", t, h), number = reach(s, "runway 09L designator 9", t, h),
         zero = reach(s, "runway 09L designator 0", t, h);
    const double ft = 0.3048;
    EXPECT_GE(letter.first, (20 + 150 + 40) * ft - 1e-6); // 40 ft past the threshold stripes
    EXPECT_LE(letter.second, (20 + 150 + 40 + 60) * ft + 1e-6);
    // The number's row 20 ft beyond the letter's (the points are the strokes' centres, 2.5 ft
    // inside each glyph's box).
    EXPECT_NEAR(number.first - letter.second, (20 + 5) * ft, 0.5 * ft);
    EXPECT_NEAR(zero.first, number.first, 1.0);               // "09": both digits in one row
    EXPECT_GT(reach(s, "runway centre line", t, h).first, number.second + 20 * ft - 1e-6);
    // Across the runway the letter is centred: its row holds one glyph, not three.
    glm::dvec2 across{-h.y, h.x};
    double side = 0;
    for (const Marking& m : s.markings)
        if (m.name == "runway 09L designator L")
            for (glm::dvec2 p : m.points) side = std::max(side, std::abs(glm::dot(p - t, across)));
    EXPECT_LT(side, 12 * ft);

    auto shown = [&](const std::string& meta, const std::string& icao) {
        std::string text = kHeader + "1 100 0 0 " + icao + " Test field\n" + meta + row + "99\n";
        std::istringstream in(text);
        Scene sc = buildAptScene(readAptDat(in, "test.dat", icao), "t").scene;
        std::string digits;
        for (const Marking& m : sc.markings)
            if (m.name.rfind("runway 09L designator ", 0) == 0 && digits.find(m.name.back()) == std::string::npos)
                digits += m.name.back();
        return digits;
    };
    EXPECT_EQ(shown("1302 country United States\n", "TEST"), "L9");
    EXPECT_EQ(shown("1302 region_code K2\n", "TEST"), "L9");
    EXPECT_EQ(shown("", "KXYZ"), "L9");
    EXPECT_EQ(shown("1302 country Canada\n", "KXYZ"), "L09"); // the country decides
    EXPECT_EQ(shown("1302 region_code LE\n", "LELL"), "L09");
    EXPECT_EQ(shown("", "TEST"), "L09");
}

// A heliport of one helipad (a sea fort's, as in public scenery) was an empty scene at
// datum 0, 0: the pad gives the datum, its surface and its H and perimeter are drawn.
TEST(AptHelipad, OneHelipadHeliportIsDrawnAroundItsPad) {
    std::string text = kHeader + "17 0 0 0 XHEL Sea fort\n102 H1 50.73 -1.09 30.00 20.00 16.00 2 0 0 0.25 0\n99\n";
    std::istringstream in(text);
    AptImport imp = buildAptScene(readAptDat(in, "heli.dat", "XHEL"), "heli.dat");
    EXPECT_EQ(imp.datumSource, "first helipad");
    EXPECT_EQ(imp.frame.datum(), glm::dvec2(50.73, -1.09));
    EXPECT_EQ(imp.stats.helipads, 1);
    const Scene& s = imp.scene;
    ASSERT_EQ(s.regions.size(), 1u); // the pad's concrete
    EXPECT_TRUE(s.ground.empty());
    int legs = 0, bars = 0, perimeter = 0;
    glm::dvec2 heading{std::sin(30 * M_PI / 180), std::cos(30 * M_PI / 180)};
    for (const Marking& m : s.markings) {
        if (m.name == "helipad H1 H leg") {
            ++legs;
            EXPECT_NEAR(glm::length(m.points[1] - m.points[0]), 3.0, 1e-9); // ICAO: 3 m high
            EXPECT_NEAR(std::abs(glm::dot(glm::normalize(m.points[1] - m.points[0]), heading)), 1.0, 1e-9);
            EXPECT_NEAR(m.width, 0.4, 1e-12);
        }
        bars += m.name == "helipad H1 H bar";
        if (m.name == "helipad H1 perimeter") {
            ++perimeter;
            EXPECT_TRUE(m.closed);
            for (glm::dvec2 p : m.points) // on the pad's edge: 10 m and 8 m from the centre
                EXPECT_NEAR(std::abs(glm::dot(p, heading)), 10 - 0.15, 1e-6);
        }
    }
    EXPECT_EQ(legs, 2);
    EXPECT_EQ(bars, 1);
    EXPECT_EQ(perimeter, 1);
    EXPECT_NE(importSummary(imp).find("1 helipads"), std::string::npos) << importSummary(imp);
    // A grass pad: its surface, no paint, counted.
    std::string grass = kHeader + "17 0 0 0 XHEL Field\n102 H1 50.73 -1.09 0 20 20 3 0 0 0.25 0\n99\n";
    std::istringstream in2(grass);
    AptImport g = buildAptScene(readAptDat(in2, "heli.dat", "XHEL"), "heli.dat");
    EXPECT_TRUE(g.scene.markings.empty());
    EXPECT_EQ(g.stats.unpavedHelipads, 1);
    EXPECT_NE(refusal(airport("102 H1 41 2 0 0 10 2 0 0 0.25 0\n")).find("helipad length and width"), std::string::npos);
}

TEST(AptRunway, RunwaysGetMarkingsByTheirCode) {
    auto count = [](const Scene& s, const std::string& what) {
        size_t n = 0;
        for (const Marking& m : s.markings) n += m.name.find(what) != std::string::npos;
        return n;
    };
    // 45 m precision runway, 3000 m, the 27 end displaced 300 m.
    std::string row = "100 45 1 0 0.25 0 0 0 09 41.0 2.0 0 0 3 0 0 0 27 41.0 2.0357 300 0 1 0 0 0\n";
    AptImport imp = buildAptScene(read(airport(row)), "t");
    const Scene& s = imp.scene;
    EXPECT_EQ(count(s, "runway 09 threshold stripe"), 12u);
    EXPECT_EQ(count(s, "runway 09 touchdown zone"), 18u); // 3 + 2 + 2 + 1 + 1 a side
    EXPECT_EQ(count(s, "runway 27 threshold stripe"), 0u); // visual: no threshold stripes
    EXPECT_EQ(count(s, "runway 27 threshold bar"), 1u);
    EXPECT_EQ(count(s, "runway side stripe"), 2u);
    ASSERT_EQ(s.runways.size(), 1u);
    EXPECT_NEAR(glm::length(s.runways[0].threshold2 - s.runways[0].threshold1),
                glm::length(imp.frame.toLocal({41.0, 2.0357}) - imp.frame.toLocal({41.0, 2.0})) - 300, 1e-6);
    // Code 0: no markings at all.
    AptImport none = buildAptScene(
        read(airport("100 20 3 0 0.25 0 0 0 09 41.0 2.0 0 0 0 0 0 0 27 41.0 2.01 0 0 0 0 0 0\n")), "t");
    EXPECT_TRUE(none.scene.markings.empty());
}

// Whether p lies inside a region of straight rings, as the fill grid's chords say.
static bool insideRegion(const Region& r, glm::dvec2 p) {
    Scene s;
    s.regions = {r};
    FillGrid g = buildFillGrid(s, {0, 0}, 2, 0, 0);
    std::vector<uint32_t> all(g.gpuPieces.size());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    return windingInside(chordWinding(g.gpuPieces, all, p), r.rule);
}

TEST(AptPavement, HolesByRingOrderWhateverTheirWinding) {
    // 100 x 100 m with a 50 x 50 m hole, both rings wound the same way (counter-clockwise).
    AptImport imp = buildAptScene(read(airport("110 1 0.25 0 Apron\n111 41.0 2.0\n111 41.0 2.0012\n111 41.0009 2.0012\n"
                                               "113 41.0009 2.0\n111 41.0002 2.0003\n111 41.0002 2.0009\n"
                                               "111 41.0007 2.0009\n113 41.0007 2.0003\n")),
                                  "t");
    ASSERT_EQ(imp.scene.regions.size(), 1u);
    const Region& r = imp.scene.regions[0];
    ASSERT_EQ(r.rings.size(), 2u);
    EXPECT_EQ(r.rule, FillRule::EvenOdd);
    glm::dvec2 corner = imp.frame.toLocal({41.00005, 2.0001}), centre = imp.frame.toLocal({41.00045, 2.0006});
    EXPECT_TRUE(insideRegion(r, corner));
    EXPECT_FALSE(insideRegion(r, centre)) << "the second ring is a hole";
    // Two holes that overlap give their overlap back (even-odd), and a boundary wound
    // clockwise is still the boundary.
    Region two{.name = "two holes",
               .rings = {Ring{.points = {{0, 0}, {0, 100}, {100, 100}, {100, 0}}, .normals = {}, .smooth = false},
                         Ring{.points = {{10, 10}, {50, 10}, {50, 50}, {10, 50}}, .normals = {}, .smooth = false},
                         Ring{.points = {{30, 30}, {70, 30}, {70, 70}, {30, 70}}, .normals = {}, .smooth = false}}};
    EXPECT_TRUE(insideRegion(two, {5, 5}));
    EXPECT_FALSE(insideRegion(two, {20, 20}));
    EXPECT_TRUE(insideRegion(two, {40, 40}));
    EXPECT_FALSE(insideRegion(two, {60, 60}));
}

TEST(AptPavement, BezierEdgesAndEdgeLines) {
    // A pavement whose east side bulges (112 handles) and whose edge carries a line.
    AptImport imp = buildAptScene(read(airport("110 1 0.25 0 Apron\n111 41.0 2.0 3\n112 41.0 2.001 40.9995 2.0015 3\n"
                                               "111 41.001 2.001 3\n113 41.001 2.0 3\n")),
                                  "t");
    ASSERT_EQ(imp.scene.regions.size(), 1u);
    ASSERT_EQ(imp.scene.regions[0].rings.size(), 1u);
    const Ring& ring = imp.scene.regions[0].rings[0];
    EXPECT_GT(ring.points.size(), 4u) << "the bulge is fitted, not one chord";
    EXPECT_EQ(ring.leaving.size(), ring.points.size());
    EXPECT_FALSE(imp.scene.markings.empty());
    double east = -1e9;
    for (glm::dvec2 p : ring.points) east = std::max(east, p.x);
    EXPECT_GT(east, imp.frame.toLocal({41.0005, 2.001}).x + 5); // the bulge is in the ring
    // Its corners keep both sides' tangents: at the south-west node the ring turns 90 degrees.
    size_t corners = 0;
    for (size_t i = 0; i < ring.points.size(); ++i)
        corners += glm::dot(ring.leaving[i], ring.arriving[i]) < 0.5 ? 1 : 0;
    EXPECT_GE(corners, 3u);
}

// Unpaved runways carry no paint: a grass (3), dirt (4), gravel (5) or snow (14) runway
// with the precision markings code draws its surface and nothing on it, and the summary
// says so; shoulders (field 3) are counted as not drawn.
TEST(AptRunway, UnpavedRunwaysAreNotPaintedAndShouldersAreCounted) {
    for (int surface : {3, 4, 5, 12, 14}) {
        std::string row = "100 30 " + std::to_string(surface) +
                          " 0 0.25 0 0 0 09 41.0 2.0 0 0 3 0 0 0 27 41.0 2.02 0 0 3 0 0 0\n";
        AptImport imp = buildAptScene(read(airport(row)), "t");
        EXPECT_TRUE(imp.scene.markings.empty()) << "surface " << surface;
        EXPECT_EQ(imp.scene.regions.size(), 1u) << "surface " << surface << ": its surface is drawn";
        EXPECT_NE(importSummary(imp).find("1 unpaved runways' markings (they carry no paint)"), std::string::npos)
            << importSummary(imp);
    }
    AptImport paved = buildAptScene(
        read(airport("100 30 1 2 0.25 0 0 0 09 41.0 2.0 0 0 3 0 0 0 27 41.0 2.02 0 0 3 0 0 0\n")), "t");
    EXPECT_FALSE(paved.scene.markings.empty());
    EXPECT_EQ(paved.stats.shouldersNotDrawn, 1);
    EXPECT_NE(importSummary(paved).find("1 runway shoulders (not drawn)"), std::string::npos) << importSummary(paved);
}
