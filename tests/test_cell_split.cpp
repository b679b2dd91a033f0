// Dense cells split into children (marking/cell_split.h): wherever a point falls, its
// child lists every stroke within the level's margin, never one its whole cell would not
// list, and the lists a point finds get shorter where the scene is dense; memory grows
// with what the children hold. The GPU's child lookup is checked in
// test_hard_cameras.cpp (the same image with and without splitting).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "airport/builtin_scene.h"
#include "airport/synthetic_scene.h"
#include "marking/grid_pyramid.h"
#include "reference/reference.h"

using namespace tarmac;

namespace {

struct Built {
    Scene scene;
    std::vector<CurveSegment> segs;
    GridPyramid split, whole;
};

const Built& dense() {
    static const Built b = [] {
        Built b;
        b.scene = syntheticScene(6000, 200); // issue 10's kind of scene, packed
        b.segs = buildSegments(b.scene);
        GridOptions whole;
        whole.splitDenseCells = false;
        b.split = buildPyramid(b.scene, b.segs, {});
        b.whole = buildPyramid(b.scene, b.segs, whole);
        return b;
    }();
    return b;
}

const CurveSegment& globalSegment(const Built& b, uint32_t id) {
    return id < b.segs.size() ? b.segs[id] : b.split.standIns[id - b.segs.size()];
}

} // namespace

TEST(CellSplit, ChildrenListEverythingWithinTheMarginAndNothingTheirCellDoesNot) {
    const Built& b = dense();
    ASSERT_EQ(b.split.levels.size(), b.whole.levels.size());
    ASSERT_EQ(b.split.standIns.size(), b.whole.standIns.size()); // splitting adds no ids
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-105, 105);
    for (size_t k = 0; k < b.split.levels.size(); ++k) {
        const Grid &s = b.split.levels[k], &w = b.whole.levels[k];
        int within = 0;
        for (int i = 0; i < 1500; ++i) {
            glm::dvec2 q(u(rng), u(rng));
            std::span<const uint32_t> child = cellSegments(s, q), cell = cellSegments(w, q);
            ASSERT_TRUE(std::is_sorted(child.begin(), child.end()));
            ASSERT_TRUE(std::includes(cell.begin(), cell.end(), child.begin(), child.end())) << "level " << k;
            for (uint32_t id : cell) {
                const CurveSegment& c = globalSegment(b, id);
                if (exactCurveDistance(c, q) > c.reach + s.filterMargin) continue;
                ++within;
                ASSERT_TRUE(std::binary_search(child.begin(), child.end(), id))
                    << "level " << k << ": id " << id << " within the margin of (" << q.x << ", " << q.y
                    << ") is missing from its child";
            }
        }
        EXPECT_GT(within, 0) << "level " << k;
    }
}

TEST(CellSplit, DenseCellsGiveShorterListsForBoundedMemory) {
    const Built& b = dense();
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-100, 100);
    // Levels 0 and 1, whose cells are larger than their margins (above, cells are as
    // large as the margin and are left whole: halving them shortened lists by 10%).
    for (size_t k = 0; k < 2; ++k) {
        const Grid &s = b.split.levels[k], &w = b.whole.levels[k];
        EXPECT_GT(s.splitCells, 0u) << "level " << k;
        double listedSplit = 0, listedWhole = 0;
        for (int i = 0; i < 4000; ++i) {
            glm::dvec2 q(u(rng), u(rng));
            listedSplit += double(cellSegments(s, q).size());
            listedWhole += double(cellSegments(w, q).size());
        }
        // A random point's list, the work of a pixel there.
        EXPECT_LT(listedSplit, 0.7 * listedWhole) << "level " << k;
        std::printf("level %zu: a point's list %.2f split, %.2f whole; list words %zu, %zu\n", k, listedSplit / 4000,
                    listedWhole / 4000, s.lists.size(), w.lists.size());
        // Each split may use at most 8 words per entry of its cell (SplitOptions).
        EXPECT_LE(s.lists.size(), 8 * w.lists.size()) << "level " << k;
    }
    EXPECT_LE(b.split.lists.size(), 4 * b.whole.lists.size());
}

TEST(CellSplit, SameListsAsWholeCellsWhereTheSceneIsSparse) {
    // The airport's cells hold a few segments each: hardly any is split.
    Scene scene = builtinScene();
    std::vector<CurveSegment> segs = buildSegments(scene);
    GridPyramid p = buildPyramid(scene, segs, {});
    EXPECT_LT(p.levels[0].splitCells, p.levels[0].occupiedCells / 100 + 1);
}
