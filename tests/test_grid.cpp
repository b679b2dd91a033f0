// Grid tests: the cell lists must hold every segment whose widened stroke reaches a
// point, exactly as brute force over all segments finds them, at random points and on
// cell edges and corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "marking/grid.h"
#include "reference/reference.h"

using namespace tarmac;

namespace {

Scene randomScene(std::mt19937& rng, int markings) {
    std::uniform_real_distribution<double> pos(-60, 60), step(-15, 15), width(0.1, 3.0);
    Scene s;
    for (int m = 0; m < markings; ++m) {
        Marking mk;
        glm::dvec2 p{pos(rng), pos(rng)};
        int n = 2 + int(rng() % 6);
        for (int i = 0; i < n; ++i) mk.points.push_back(p), p += glm::dvec2(step(rng), step(rng));
        mk.width = width(rng);
        mk.smooth = rng() % 4 != 0;
        mk.closed = n > 3 && rng() % 5 == 0;
        mk.cap = rng() % 2 ? Cap::Butt : Cap::Round;
        s.markings.push_back(mk);
    }
    return s;
}

struct Scenario {
    std::vector<CurveSegment> segs;
    std::vector<glm::dvec4> boxes; // per segment: a box no reaching point lies outside
};

Scenario scenario(const Scene& scene, double margin) {
    Scenario sc{buildSegments(scene), {}};
    for (const CurveSegment& s : sc.segs) {
        glm::dvec2 lo(1e300), hi(-1e300);
        for (int i = 0; i <= 400; ++i) {
            glm::dvec2 p = curvePoint(s, s.halfLength * (-1 + i / 200.0));
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
        double r = s.reach + margin + 0.01 * s.halfLength + 1e-6;
        sc.boxes.emplace_back(lo - r, hi + r);
    }
    return sc;
}

// Every segment whose stroke, widened by the margin, reaches p must be listed: brute
// force over all segments decides which.
void expectListed(const Grid& g, const Scenario& sc, glm::dvec2 p) {
    const std::vector<CurveSegment>& segs = sc.segs;
    std::span<const uint32_t> listed = cellSegments(g, p);
    for (size_t i = 0; i < segs.size(); ++i) {
        const glm::dvec4& b = sc.boxes[i];
        if (p.x < b.x || p.y < b.y || p.x > b.z || p.y > b.w) continue;
        double d = exactCurveDistance(segs[i], p);
        if (d <= segs[i].reach + g.filterMargin) {
            ASSERT_TRUE(std::find(listed.begin(), listed.end(), uint32_t(i)) != listed.end())
                << "segment " << i << " at distance " << d << " from (" << p.x << ", " << p.y << ") not listed";
        }
    }
    EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end()));
}

} // namespace

TEST(Grid, FindsEveryStrokeBruteForceFinds) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 12; ++trial) {
        Scene scene = randomScene(rng, 4 + trial * 3);
        GridOptions opt;
        opt.filterMargin = trial % 3 == 0 ? 0.0 : 2.0;
        Scenario segs = scenario(scene, opt.filterMargin);
        Grid g = buildGrid(segs.segs, opt);
        std::uniform_real_distribution<double> pos(-90, 90);
        for (int i = 0; i < 3000; ++i) expectListed(g, segs, {pos(rng), pos(rng)});
        // Cell edges and corners, and just either side of them.
        for (int i = 0; i < 600; ++i) {
            glm::dvec2 corner = g.origin + g.cellSize * glm::dvec2(rng() % g.columns, rng() % g.rows);
            for (double ex : {-1e-9, 0.0, 1e-9})
                for (double ey : {-1e-9, 0.0, 1e-9}) expectListed(g, segs, corner + glm::dvec2(ex, ey) * g.cellSize);
            expectListed(g, segs, corner + glm::dvec2(0.5 * g.cellSize, 0));
            expectListed(g, segs, corner + glm::dvec2(0, 0.37 * g.cellSize));
        }
    }
}

TEST(Grid, FixedCellSizeAndLookupOutside) {
    Scene s;
    s.markings.push_back({.points = {{0, 0}, {100, 0}}, .width = 1});
    std::vector<CurveSegment> segs = buildSegments(s);
    Grid g = buildGrid(segs, {.filterMargin = 1, .cellSize = 4});
    EXPECT_EQ(g.cellSize, 4);
    EXPECT_TRUE(cellSegments(g, {50, 30}).empty());
    EXPECT_TRUE(cellSegments(g, {-1e9, 0}).empty());
    EXPECT_EQ(cellSegments(g, {50, 0.2}).size(), 1u);
    EXPECT_EQ(cellSegments(g, {50, 1.4}).size(), 1u); // inside half width + margin
}

TEST(Grid, MemoryGrowsWithMarkingsNotArea) {
    // The same two short lines, 10 m apart and then 50 km apart: the spread-out scene may
    // not cost more than a few bytes more per cell of its far larger area.
    auto bytes = [](double gap) {
        Scene s;
        s.markings.push_back({.points = {{0, 0}, {30, 0}}});
        s.markings.push_back({.points = {{gap, 0}, {gap + 30, 0}}});
        Grid g = buildGrid(buildSegments(s), {.cellSize = 4});
        return g.table.size() * sizeof(glm::uvec2) + g.lists.size() * 4;
    };
    EXPECT_EQ(bytes(40), bytes(50000));
}

TEST(Grid, ChosenCellSizeKeepsListsShort) {
    std::mt19937 rng(3);
    Scene scene = randomScene(rng, 60);
    std::vector<CurveSegment> segs = buildSegments(scene);
    for (size_t floor : {size_t(0), size_t(16384)}) {
        GridOptions opt;
        opt.minEntries = floor;
        Grid g = buildGrid(segs, opt);
        double budget = std::max(double(floor), 4.0 * double(segs.size()));
        EXPECT_LE(double(g.lists.size() - g.occupiedCells), budget);
        // The next smaller power of two would have exceeded the budget (or hit the floor).
        if (g.cellSize > 0.25) {
            opt.cellSize = g.cellSize / 2;
            Grid finer = buildGrid(segs, opt);
            EXPECT_GT(double(finer.lists.size() - finer.occupiedCells), budget);
        }
    }
}
