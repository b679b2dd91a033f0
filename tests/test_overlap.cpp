// What each segment shows under later markings (marking/overlap.h), against areas known
// in closed form: crossings at any angle, a stroke buried under another, a core on its
// rim, a translucent top.
#include <gtest/gtest.h>

#include <cmath>

#include "marking/curve.h"
#include "marking/overlap.h"
#include "marking/stand_ins.h"

using namespace tarmac;

namespace {

Marking bar(glm::dvec2 a, glm::dvec2 b, double width, glm::vec4 colour = {1, 1, 1, 1}) {
    return Marking{.name = "bar", .points = {a, b}, .smooth = false, .width = width, .cap = Cap::Butt, .color = colour};
}

// Per marking: the ink its segments hide, in square metres.
std::vector<double> hiddenInk(const Scene& scene) {
    std::vector<CurveSegment> segs = buildSegments(scene);
    shareOverlaps(scene, segs, 2);
    std::vector<double> hidden(scene.markings.size(), 0.0);
    for (CurveSegment s : segs) {
        double shown = segmentInk(s, &scene.markings[s.marking]);
        s.farShare = 1;
        hidden[s.marking] += segmentInk(s, &scene.markings[s.marking]) - shown;
    }
    return hidden;
}

} // namespace

TEST(Overlap, ACrossingHidesTheParallelogramBothShare) {
    for (double deg : {90.0, 60.0, 30.0}) {
        double a = deg * M_PI / 180;
        glm::dvec2 along{std::cos(a), std::sin(a)};
        Scene s;
        s.markings.push_back(bar({-10, 0}, {10, 0}, 0.45));
        s.markings.push_back(bar(-10.0 * along, 10.0 * along, 0.15));
        std::vector<double> hidden = hiddenInk(s);
        double expected = 0.45 * 0.15 / std::sin(a);
        EXPECT_NEAR(hidden[0] / expected, 1.0, 0.02) << deg << " degrees";
        EXPECT_EQ(hidden[1], 0.0) << "nothing lies over the later one";
    }
}

TEST(Overlap, AStrokeUnderAWiderOneOfTwoSegmentsIsHiddenOnce) {
    Scene s;
    s.markings.push_back(bar({0, 0}, {10, 0}, 0.15));
    Marking top = bar({-1, 0.05}, {5, 0.05}, 0.45);
    top.points.push_back({11, 0.05}); // two segments that meet on the buried one
    s.markings.push_back(top);
    std::vector<double> hidden = hiddenInk(s);
    EXPECT_NEAR(hidden[0] / (10 * 0.15), 1.0, 0.01);
}

TEST(Overlap, ACoreOnItsRimHidesNothingAndATranslucentTopHidesByItsOpacity) {
    Scene s;
    s.markings.push_back(bar({-10, 0}, {10, 0}, 0.45, {0, 0, 0, 1}));
    Marking core = bar({-10, 0}, {10, 0}, 0.15, {1, 1, 0, 1});
    core.rim = {0, 0, 0, 1};
    s.markings.push_back(core);
    s.markings.push_back(bar({0, -10}, {0, 10}, 0.3, {1, 1, 1, 0.5}));
    std::vector<double> hidden = hiddenInk(s);
    EXPECT_NEAR(hidden[0] / (0.5 * 0.45 * 0.3), 1.0, 0.02) << "the rim: only the translucent bar, half";
    EXPECT_NEAR(hidden[1] / (0.5 * 0.15 * 0.3), 1.0, 0.02) << "the core, under the bar";
    EXPECT_EQ(hidden[2], 0.0);
}

// The shares' limit: a stroke longer than any airport's (20 km) is neither measured nor a
// candidate, so a hostile scene costs no more than its bins. Under it, what it crosses
// keeps its whole ink, and so does it.
TEST(Overlap, AStrokeLongerThanAnyAirportIsLeftOut) {
    Scene s;
    s.markings.push_back(bar({-30000, 0}, {30000, 0}, 0.45));
    s.markings.push_back(bar({0, -10}, {0, 10}, 0.15));
    s.markings.push_back(bar({-10, 5}, {10, 5}, 0.15));
    s.markings.push_back(bar({-30000, 5}, {30000, 5}, 0.45));
    std::vector<double> hidden = hiddenInk(s);
    EXPECT_EQ(hidden[0], 0.0) << "not measured";
    EXPECT_NEAR(hidden[1] / (0.15 * 0.15), 1.0, 0.02) << "the short bars still share their crossing";
    EXPECT_EQ(hidden[2], 0.0) << "the long one over it is no candidate";
}
