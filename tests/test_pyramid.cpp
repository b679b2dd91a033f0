// Grid pyramid tests: every level lists, wherever a footprint of its margin can reach,
// every segment of that level's set (scene segments it keeps plus its stand-ins); the
// stand-ins keep the ink of what they replace; and lists stay short on the airport.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "airport/builtin_scene.h"
#include "airport/synthetic_scene.h"
#include "layout.h"
#include "marking/grid_pyramid.h"
#include "reference/reference.h"
#include "scene_fixtures.h"

using namespace tarmac;

namespace {

const CurveSegment& globalSegment(const GridPyramid& p, const std::vector<CurveSegment>& segs, uint32_t id) {
    return id < segs.size() ? segs[id] : p.standIns[id - segs.size()];
}

// The ids a level evaluates: the union of its lists is its whole set.
std::vector<uint32_t> levelSet(const Grid& g) {
    std::vector<uint32_t> ids;
    for (uint32_t at = 0; at < g.lists.size();) {
        if (g.lists[at] >= gpu::kCellSplit) { // a split: its children's lists follow the offsets
            at += 1 + (1u << (2 * (g.lists[at] & 0xFu)));
            continue;
        }
        ids.insert(ids.end(), g.lists.begin() + at + 1, g.lists.begin() + at + 1 + g.lists[at]);
        at += g.lists[at] + 1;
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

double inkOf(const Scene& scene, const GridPyramid& p, const std::vector<CurveSegment>& segs,
             const std::vector<uint32_t>& ids) {
    double ink = 0;
    for (uint32_t id : ids) {
        const CurveSegment& s = globalSegment(p, segs, id);
        ink += segmentInk(s, s.marking < scene.markings.size() ? &scene.markings[s.marking] : nullptr);
    }
    return ink;
}

// Every segment of a level's set within the level's margin of a point is in its cell's
// list, at `points` random points in [lo, hi]. An overfull cell lists its boxes instead,
// which cover what it held.
void expectCompleteLevels(const GridPyramid& p, const std::vector<CurveSegment>& segs, glm::dvec2 lo, glm::dvec2 hi,
                          int points, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y);
    for (size_t k = 0; k < p.levels.size(); ++k) {
        const Grid& g = p.levels[k];
        std::vector<uint32_t> set = levelSet(g);
        int checked = 0;
        for (int i = 0; i < points; ++i) {
            glm::dvec2 q(ux(rng), uy(rng));
            std::span<const uint32_t> listed = cellSegments(g, q);
            ASSERT_TRUE(std::is_sorted(listed.begin(), listed.end()));
            for (uint32_t id : set) {
                const CurveSegment& s = globalSegment(p, segs, id);
                if (glm::length(q - s.mid) > s.halfLength * 1.5 + s.reach + g.filterMargin) continue;
                if (exactCurveDistance(s, q) > s.reach + g.filterMargin) continue;
                ++checked;
                if (!listed.empty() && std::all_of(listed.begin(), listed.end(), [&](uint32_t l) { return l >= segs.size(); }))
                    continue;
                ASSERT_TRUE(std::find(listed.begin(), listed.end(), id) != listed.end())
                    << "level " << k << ": segment " << id << " within the margin of (" << q.x << ", " << q.y
                    << ") is not listed";
            }
        }
        EXPECT_GT(checked, 0) << "level " << k;
    }
}

} // namespace

TEST(Pyramid, EveryLevelListsItsSegmentsWithinItsMargin) {
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridPyramid p = buildPyramid(scene, segs, {});
    ASSERT_GE(p.levels.size(), 8u);
    for (size_t k = 0; k < p.levels.size(); ++k) EXPECT_DOUBLE_EQ(p.levels[k].filterMargin, 2.0 * std::exp2(double(k)));
    expectCompleteLevels(p, segs, {-1700, -300}, {1700, 500}, 1500, 3);
}

TEST(Pyramid, StandInsKeepTheInk) {
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridPyramid p = buildPyramid(scene, segs, {});
    std::vector<uint32_t> all(segs.size());
    for (uint32_t i = 0; i < segs.size(); ++i) all[i] = i;
    double sceneInk = inkOf(scene, p, segs, all);
    bool reduced = false;
    for (size_t k = 1; k < p.levels.size(); ++k) {
        std::vector<uint32_t> set = levelSet(p.levels[k]);
        reduced |= set.back() >= segs.size();
        double ink = inkOf(scene, p, segs, set);
        std::printf("[pyramid] level %zu: %zu in its set, ink %.1f m2 of %.1f (%.4f)\n", k, set.size(), ink, sceneInk,
                    ink / sceneInk);
        EXPECT_NEAR(ink / sceneInk, 1.0, 0.01) << "level " << k;
    }
    EXPECT_TRUE(reduced) << "no level used stand-ins";
}

TEST(Pyramid, ListsStayShortOnTheAirport) {
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridPyramid p = buildPyramid(scene, segs, {});
    for (size_t k = 0; k < p.levels.size(); ++k) {
        EXPECT_LE(p.levels[k].maxSegmentsPerCell, 32u) << "level " << k;
    }
    EXPECT_LE(p.lists[p.coarsestList], 32u);
    EXPECT_EQ(p.lists[p.sceneList], segs.size());
}

TEST(Pyramid, CellsWithThousandsOfStrokesBecomeTheirMeanInk) {
    // 3000 lines through one point: every cell near it would list all of them.
    Scene scene;
    for (int i = 0; i < 3000; ++i) {
        double a = M_PI * i / 3000.0;
        Marking m;
        m.points = {{-20 * std::cos(a), -20 * std::sin(a)}, {20 * std::cos(a), 20 * std::sin(a)}};
        m.width = 0.1;
        scene.markings.push_back(m);
    }
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridPyramid p = buildPyramid(scene, segs, {});
    bool replaced = false;
    for (size_t k = 0; k < p.levels.size(); ++k) {
        EXPECT_LE(p.levels[k].maxSegmentsPerCell, 128u) << "level " << k;
        std::vector<uint32_t> set = levelSet(p.levels[k]);
        replaced |= !set.empty() && set.back() >= segs.size();
    }
    EXPECT_TRUE(replaced);
    for (const CurveSegment& s : p.standIns) {
        EXPECT_GT(s.density, 0.0);
        EXPECT_LE(s.density, 1.0);
    }
}


// Issue 17: far away, compact cores of bordered lines become boxes that must still add only
// the colour they change on their rim; boxes of the same colour without a rim must not
// share their paint.
TEST(Pyramid, BoxesOfBorderedCoresKeepTheirRim) {
    Scene scene;
    const glm::vec4 yellow(1, 0.8f, 0, 1), black(0, 0, 0, 1);
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) {
            Marking m;
            m.points = {{i * 3.0, j * 3.0}, {i * 3.0 + 1.0, j * 3.0}};
            m.width = 0.3;
            m.color = yellow;
            if (i < 20) m.rim = black; // the west half bordered, the east half plain
            scene.markings.push_back(m);
        }
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridPyramid p = buildPyramid(scene, segs, {});
    ASSERT_FALSE(p.standIns.empty()) << "no level boxed the compact marks";
    bool rimmed = false, plain = false;
    for (const CurveSegment& s : p.standIns) {
        ASSERT_GE(s.marking, scene.markings.size());
        const Paint& paint = p.paints[s.marking - scene.markings.size()];
        EXPECT_EQ(paint.colour, yellow);
        if (paint.rim == black) {
            rimmed = true;
            EXPECT_LT(s.mid.x, 20 * 3.0 + 1) << "a box of bordered cores lies among the plain ones";
        } else {
            plain = true;
            EXPECT_EQ(paint.rim, glm::vec4(0));
        }
    }
    EXPECT_TRUE(rimmed);
    EXPECT_TRUE(plain);
}

TEST(Pyramid, DenseSyntheticSceneListsEverySegmentWhereverItReaches) {
    // Issue 10's kind of scene, packed: 6000 segments of 5 m in 200 m x 200 m.
    Scene scene = syntheticScene(6000, 200);
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridPyramid p = buildPyramid(scene, segs, {});
    ASSERT_GE(p.levels.size(), 5u);
    expectCompleteLevels(p, segs, glm::dvec2(-110), glm::dvec2(110), 600, 11);
}

TEST(Pyramid, SameListsWhateverTheThreadCount) {
    Scene scene = syntheticScene(20000, 400);
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridOptions one, two, three;
    one.threads = 1, two.threads = 2, three.threads = 3;
    GridPyramid a = buildPyramid(scene, segs, one);
    for (const GridOptions& opt : {two, three}) {
        GridPyramid b = buildPyramid(scene, segs, opt);
        ASSERT_EQ(a.levels.size(), b.levels.size());
        for (size_t k = 0; k < a.levels.size(); ++k) {
            EXPECT_EQ(a.levels[k].cellSize, b.levels[k].cellSize) << "level " << k;
            EXPECT_TRUE(a.levels[k].table == b.levels[k].table) << "level " << k;
            EXPECT_TRUE(a.levels[k].lists == b.levels[k].lists) << "level " << k;
        }
        EXPECT_TRUE(a.table == b.table);
        EXPECT_TRUE(a.lists == b.lists);
        EXPECT_TRUE(a.paints == b.paints);
        ASSERT_EQ(a.standIns.size(), b.standIns.size());
        for (size_t i = 0; i < a.standIns.size(); ++i) {
            const CurveSegment &x = a.standIns[i], &y = b.standIns[i];
            EXPECT_TRUE(x.p1 == y.p1 && x.p2 == y.p2 && x.c1 == y.c1 && x.s1 == y.s1 && x.c2 == y.c2 && x.s2 == y.s2 &&
                        x.halfWidth == y.halfWidth && x.reach == y.reach && x.marking == y.marking &&
                        x.flags == y.flags && x.density == y.density && x.joinTurn1 == y.joinTurn1 &&
                        x.joinTurn2 == y.joinTurn2)
                << "stand-in " << i;
        }
    }
}
