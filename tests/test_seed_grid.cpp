// The seed's chord-only cell lists (marking/seed_grid.h): a segment is listed in exactly
// the cells its chord crosses, and not in cells that only its stroke reaches. The second
// half is the published defect the seed keeps on purpose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "marking/seed_grid.h"

using namespace tarmac;

namespace {

// Length of the part of the chord a-b inside the box [lo, hi] (Liang-Barsky clip): > 0
// where the chord crosses the cell, 0 where it misses it or touches only a corner.
double lengthInBox(glm::dvec2 a, glm::dvec2 b, glm::dvec2 lo, glm::dvec2 hi) {
    double t0 = 0, t1 = 1;
    glm::dvec2 d = b - a;
    for (int k = 0; k < 2; ++k) {
        if (d[k] == 0) {
            if (a[k] < lo[k] || a[k] > hi[k]) return 0;
            continue;
        }
        double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
        t0 = std::max(t0, std::min(ta, tb)), t1 = std::min(t1, std::max(ta, tb));
    }
    return t1 > t0 ? (t1 - t0) * glm::length(d) : 0;
}

bool listed(const Grid& g, glm::dvec2 cellCentre, uint32_t segment) {
    std::span<const uint32_t> ids = cellSegments(g, cellCentre);
    return std::find(ids.begin(), ids.end(), segment) != ids.end();
}

PreparedScene diagonalScene() {
    Scene scene;
    Marking m;
    m.points = {{0.3, 0.1}, {37.7, 23.9}}; // corners of no 4 m cell lie on it
    m.width = 3.0;                       // half width 1.5 m reaches cells the chord misses
    m.smooth = false;
    scene.markings.push_back(m);
    GridOptions o;
    o.cellSize = 4;
    return prepareScene(scene, o);
}

} // namespace

TEST(SeedGrid, DiagonalChordIsListedInExactlyTheCellsItCrosses) {
    PreparedScene scene = diagonalScene();
    PreparedScene seed = prepareSeedScene(scene);
    ASSERT_EQ(seed.grid.levels.size(), 1u);
    ASSERT_EQ(seed.gpuLevels.size(), 1u);
    const Grid& g = seed.grid.levels[0];
    EXPECT_EQ(g.cellSize, scene.grid.levels[0].cellSize);
    ASSERT_EQ(scene.segments.size(), 1u);
    const CurveSegment& s = scene.segments[0];
    size_t crossed = 0, widenedOnly = 0;
    for (uint32_t row = 0; row < g.rows; ++row)
        for (uint32_t col = 0; col < g.columns; ++col) {
            glm::dvec2 lo = g.origin + glm::dvec2(col, row) * g.cellSize, hi = lo + g.cellSize;
            bool crosses = lengthInBox(s.p1, s.p2, lo, hi) > 1e-9;
            glm::dvec2 centre = 0.5 * (lo + hi);
            EXPECT_EQ(listed(g, centre, 0), crosses) << "cell " << col << "," << row;
            crossed += crosses;
            // The fine grid lists the stroke wherever its half width reaches; the seed's
            // must not, where the chord misses the cell.
            if (!crosses && listed(scene.grid.levels[0], centre, 0)) ++widenedOnly;
        }
    // A line through no cell corner crosses one cell more than the cell edges it crosses.
    glm::dvec2 c1 = glm::floor((s.p1 - g.origin) / g.cellSize), c2 = glm::floor((s.p2 - g.origin) / g.cellSize);
    EXPECT_EQ(crossed, size_t(1 + std::abs(c2.x - c1.x) + std::abs(c2.y - c1.y)));
    EXPECT_GE(crossed, 15u);
    EXPECT_GT(widenedOnly, 0u) << "no cell that only the half width reaches: the test shows nothing";
    EXPECT_EQ(g.maxSegmentsPerCell, 1u);
    // The lists the shader reads beyond the cells: every scene segment.
    EXPECT_EQ(seed.grid.lists[seed.grid.sceneList], 1u);
    EXPECT_EQ(seed.grid.coarsestList, seed.grid.sceneList);
}

TEST(SeedGrid, CellTheHalfWidthReachesIsNotListed) {
    PreparedScene scene = diagonalScene();
    const Grid& g = prepareSeedScene(scene).grid.levels[0];
    const CurveSegment& s = scene.segments[0];
    // A stroke point 1.2 m off the chord (inside the 1.5 m half width) in a cell the chord
    // does not cross: tarmac's grid lists the segment there, the seed's does not.
    glm::dvec2 n{-s.dir.y, s.dir.x};
    int found = 0;
    for (int i = 1; i < 100; ++i) {
        glm::dvec2 p = s.p1 + (s.p2 - s.p1) * (i / 100.0) + 1.2 * n;
        glm::dvec2 cell = glm::floor((p - g.origin) / g.cellSize);
        glm::dvec2 lo = g.origin + cell * g.cellSize;
        if (lengthInBox(s.p1, s.p2, lo, lo + g.cellSize) > 0) continue;
        ++found;
        EXPECT_TRUE(listed(scene.grid.levels[0], p, 0));
        EXPECT_FALSE(listed(g, p, 0)) << "listed by its half width at " << p.x << "," << p.y;
    }
    EXPECT_GT(found, 0);
}

TEST(SeedGrid, ChordCellsAreContiguousAndClipped) {
    Grid g;
    g.cellSize = 2;
    g.origin = {10, 10};
    g.columns = 5, g.rows = 5;
    // From outside the grid, through it, and out: clipped to cells inside, each once, each
    // next to the one before (4-connected).
    std::vector<uint32_t> keys = chordCells(g, {5, 11}, {25, 19.5});
    ASSERT_FALSE(keys.empty());
    for (size_t i = 0; i < keys.size(); ++i) {
        int c = int(keys[i] & 0xFFFF), r = int(keys[i] >> 16);
        EXPECT_TRUE(c >= 0 && c < 5 && r >= 0 && r < 5);
        if (i > 0) {
            int pc = int(keys[i - 1] & 0xFFFF), pr = int(keys[i - 1] >> 16);
            EXPECT_EQ(std::abs(c - pc) + std::abs(r - pr), 1);
        }
    }
    std::vector<uint32_t> sorted = keys;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
    EXPECT_TRUE(chordCells(g, {0, 0}, {5, 5}).empty());
    // A chord inside one cell is in that cell alone.
    EXPECT_EQ(chordCells(g, {12.5, 12.5}, {13.5, 13.2}).size(), 1u);
}
