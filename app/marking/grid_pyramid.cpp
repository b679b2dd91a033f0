#include "marking/grid_pyramid.h"

#include <algorithm>
#include <cmath>

#include "layout.h"

namespace tarmac {

namespace {

constexpr int kMaxLevels = 24;

double sceneSpan(const std::vector<CurveSegment>& segs) {
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const CurveSegment& s : segs) {
        double r = s.reach + s.halfLength; // the bulge stays within the chord's half length
        lo = glm::min(lo, glm::min(s.p1, s.p2) - r);
        hi = glm::max(hi, glm::max(s.p1, s.p2) + r);
    }
    return segs.empty() ? 0 : std::max(hi.x - lo.x, hi.y - lo.y);
}

void appendList(std::vector<uint32_t>& lists, const std::vector<uint32_t>& ids) {
    lists.push_back(uint32_t(ids.size()));
    lists.insert(lists.end(), ids.begin(), ids.end());
}

} // namespace

GridPyramid buildPyramid(const Scene& scene, const std::vector<CurveSegment>& segs, const GridOptions& opt) {
    GridPyramid p;
    p.levels.push_back(buildGrid(segs, opt));
    std::vector<uint32_t> levelIds(segs.size()); // the coarsest level built so far
    for (uint32_t i = 0; i < segs.size(); ++i) levelIds[i] = i;
    double span = sceneSpan(segs);
    double margin = std::max(opt.filterMargin, 0.25);
    const uint32_t sceneMarkings = uint32_t(scene.markings.size());
    for (int k = 1; k < kMaxLevels && margin < span; ++k) {
        margin *= 2;
        LevelSegments content = levelSegments(scene, segs, margin);
        std::vector<CurveSegment> levelSegs;
        levelIds.clear();
        for (uint32_t i : content.kept) levelSegs.push_back(segs[i]), levelIds.push_back(i);
        for (CurveSegment s : content.standIns) {
            if (s.marking >= sceneMarkings) s.marking += uint32_t(p.paints.size());
            levelIds.push_back(uint32_t(segs.size() + p.standIns.size()));
            levelSegs.push_back(s);
            p.standIns.push_back(s);
        }
        p.paints.insert(p.paints.end(), content.paints.begin(), content.paints.end());
        GridOptions level = opt;
        level.filterMargin = margin;
        level.cellSize = std::max(p.levels[0].cellSize, std::exp2(std::ceil(std::log2(margin))));
        Grid g = buildGrid(levelSegs, level);
        // Local ids to global ones; ascending ids keep each marking's segments together.
        for (uint32_t at = 0; at < g.lists.size();) {
            uint32_t n = g.lists[at];
            for (uint32_t i = 1; i <= n; ++i) g.lists[at + i] = levelIds[g.lists[at + i]];
            std::sort(g.lists.begin() + at + 1, g.lists.begin() + at + 1 + n);
            at += n + 1;
        }
        p.levels.push_back(std::move(g));
    }
    for (const Grid& g : p.levels) {
        p.tableOffsets.push_back(uint32_t(p.table.size()));
        uint32_t listBase = uint32_t(p.lists.size());
        for (glm::uvec2 e : g.table) p.table.push_back(e.x == gpu::kEmptyCellKey ? e : glm::uvec2(e.x, e.y + listBase));
        p.lists.insert(p.lists.end(), g.lists.begin(), g.lists.end());
    }
    std::sort(levelIds.begin(), levelIds.end());
    p.coarsestList = uint32_t(p.lists.size());
    appendList(p.lists, levelIds);
    std::vector<uint32_t> all(segs.size());
    for (uint32_t i = 0; i < segs.size(); ++i) all[i] = i;
    p.sceneList = uint32_t(p.lists.size());
    appendList(p.lists, all);
    return p;
}

} // namespace tarmac
