// The CPU's check of the buffers a prepared scene sends to the GPU: clean on real scenes
// (the default airport, split cells, a coarse pyramid), and each kind of corruption the
// marking pass would otherwise read found and named.
#include <gtest/gtest.h>

#include <functional>

#include "airport/default_airport.h"
#include "airport/synthetic_scene.h"
#include "marking/gpu_image_check.h"

using namespace tarmac;

namespace {

const PreparedScene& airport() {
    static const PreparedScene p = prepareScene(defaultAirport());
    return p;
}

// The first occupied slot of level 0 and its list's head offset.
glm::uvec2 firstCell(const PreparedScene& p, bool wantSplit) {
    for (size_t slot = 0; slot <= p.gpuLevels[0].hashMask; ++slot) {
        glm::uvec2 e = p.grid.table[p.gpuLevels[0].tableOffset + slot];
        if (e.x == gpu::kEmptyCellKey) continue;
        bool split = p.grid.lists[e.y] >= gpu::kCellSplit;
        if (split == wantSplit && (split || p.grid.lists[e.y] >= 2)) return {uint32_t(slot), e.y};
    }
    ADD_FAILURE() << "no such cell";
    return {0, 0};
}

std::string corrupted(const std::function<void(PreparedScene&)>& change) {
    PreparedScene p = airport();
    change(p);
    return checkGpuImages(p).problem;
}

} // namespace

TEST(GpuImageCheck, RealScenesAreClean) {
    EXPECT_EQ(checkGpuImages(airport()).problem, "");
    EXPECT_EQ(checkGpuImages(airport()).longestCellList, airport().longestCellList);
    EXPECT_GT(airport().longestCellList, 10u);
    // Dense enough to split cells and to build coarse levels with stand-ins.
    PreparedScene dense = prepareScene(syntheticScene(6000, 200));
    EXPECT_GT(dense.gpuLevels.size(), 2u);
    EXPECT_EQ(checkGpuImages(dense).problem, "");
}

TEST(GpuImageCheck, EachCorruptionIsNamed) {
    auto has = [](const std::string& message, const std::string& part) {
        EXPECT_NE(message.find(part), std::string::npos) << "'" << message << "' lacks '" << part << "'";
    };
    has(corrupted([](PreparedScene& p) { p.grid.lists[firstCell(p, false).y] = 0x7FFFFFFFu; }), "run past the lists");
    has(corrupted([](PreparedScene& p) { p.grid.lists[firstCell(p, false).y + 1] = uint32_t(p.gpuSegments.size()); }),
        "past the segments");
    has(corrupted([](PreparedScene& p) {
            uint32_t at = firstCell(p, false).y;
            std::swap(p.grid.lists[at + 1], p.grid.lists[at + 2]);
        }),
        "not ascending");
    has(corrupted([](PreparedScene& p) { p.grid.table[p.gpuLevels[0].tableOffset + firstCell(p, false).x].y = 1u << 30; }),
        "past the lists");
    has(corrupted([](PreparedScene& p) { p.gpuLevels[0].maxProbe = p.gpuLevels[0].hashMask + 1; }), "probe limit");
    has(corrupted([](PreparedScene& p) { p.gpuLevels[0].tableOffset = uint32_t(p.grid.table.size()); }), "past the cell table");
    has(corrupted([](PreparedScene& p) { p.gpuSegments[3].marking = uint32_t(p.gpuMarkings.size()); }), "marking id");
    has(corrupted([](PreparedScene& p) { p.gpuMarkings[0].lines = 9; }), "parallel lines");
    has(corrupted([](PreparedScene& p) { p.grid.coarsestList = uint32_t(p.grid.lists.size()); }), "coarsest");
    has(corrupted([](PreparedScene& p) {
            // A cell moved to the slot before its home: the probe from its hash never finds it.
            const gpu::GridLevel& l = p.gpuLevels[0];
            uint32_t slot = firstCell(p, false).x;
            glm::uvec2& e = p.grid.table[l.tableOffset + slot];
            uint32_t home = gpu::tm_cellHash(e.x) & l.hashMask, before = (home + l.hashMask) & l.hashMask;
            std::swap(e, p.grid.table[l.tableOffset + before]);
        }),
        "cell");
}

TEST(GpuImageCheck, SplitCellsAreChecked) {
    PreparedScene dense = prepareScene(syntheticScene(6000, 200));
    glm::uvec2 cell = firstCell(dense, true);
    PreparedScene bad = dense;
    bad.grid.lists[cell.y] = gpu::kCellSplit | 9u;
    EXPECT_NE(checkGpuImages(bad).problem.find("is not one"), std::string::npos) << checkGpuImages(bad).problem;
    bad = dense;
    bad.grid.lists[cell.y + 1] = uint32_t(bad.grid.lists.size());
    EXPECT_NE(checkGpuImages(bad).problem.find("child 0"), std::string::npos) << checkGpuImages(bad).problem;
}
