#include "marking/grid_pyramid.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "layout.h"
#include "marking/cell_split.h"
#include "marking/overfull_cells.h"
#include "marking/parallel.h"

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
    PhaseClock clock(p.phases);
    auto gridPhases = [&](size_t k, const Grid& g) {
        for (const PhaseTime& t : g.phases) p.phases.push_back({"level " + std::to_string(k) + " " + t.name, t.ms});
    };
    const unsigned threads = threadCount(opt.threads);
    // The scene segments' hulls and arc-length samples, once for every level.
    HullTable sceneHulls = curveHulls(segs, threads);
    CurveSamples samples = curveSamples(scene, segs, sceneHulls, threads);
    clock.mark("hulls");
    HullRefs sceneRefs;
    sceneRefs.slack = sceneHulls.slack;
    sceneRefs.deviation = sceneHulls.deviation;
    sceneRefs.vertices.resize(segs.size());
    for (size_t i = 0; i < segs.size(); ++i) sceneRefs.vertices[i] = sceneHulls.of(i);
    p.levels.push_back(buildGrid(segs, sceneRefs, opt));
    sceneRefs = {};
    clock.mark("level 0 grid");
    p.phases.pop_back();
    gridPhases(0, p.levels[0]);
    replaceOverfullCells(p.levels[0], scene, segs, p, sceneHulls, samples.arc, threads);
    clock.mark("level 0 overfull cells");
    std::vector<uint32_t> levelIds(segs.size()); // the coarsest level built so far
    for (uint32_t i = 0; i < segs.size(); ++i) levelIds[i] = i;
    double span = sceneSpan(segs);
    double margin = std::max(opt.filterMargin, 0.25);
    const uint32_t sceneMarkings = uint32_t(scene.markings.size());
    for (int k = 1; k < kMaxLevels && margin < span; ++k) {
        margin *= 2;
        LevelSegments content = levelSegments(scene, segs, margin, &samples, threads);
        const std::string level = "level " + std::to_string(k);
        std::vector<CurveSegment> levelSegs;
        const size_t levelCount = content.kept.size() + content.standIns.size();
        levelSegs.reserve(levelCount);
        levelIds.clear();
        levelIds.reserve(levelCount);
        HullRefs hulls;
        hulls.vertices.reserve(levelCount), hulls.slack.reserve(levelCount), hulls.deviation.reserve(levelCount);
        for (uint32_t i : content.kept)
            levelSegs.push_back(segs[i]), levelIds.push_back(i), hulls.vertices.push_back(sceneHulls.of(i)),
                hulls.slack.push_back(sceneHulls.slack[i]), hulls.deviation.push_back(sceneHulls.deviation[i]);
        for (CurveSegment s : content.standIns) {
            if (s.marking >= sceneMarkings) s.marking = paintFor(p, scene, content.paints[s.marking - sceneMarkings]);
            levelIds.push_back(uint32_t(segs.size() + p.standIns.size()));
            levelSegs.push_back(s);
            p.standIns.push_back(s);
        }
        // A piece that merged with none keeps its scene segment's curve, and so its hull.
        std::vector<CurveSegment> fresh;
        for (size_t i = 0; i < content.standIns.size(); ++i)
            if (content.copyOf[i] == LevelSegments::kNotACopy) fresh.push_back(content.standIns[i]);
        HullTable standInHulls = curveHulls(fresh, threads);
        for (size_t i = 0, f = 0; i < content.standIns.size(); ++i) {
            const HullTable& from = content.copyOf[i] == LevelSegments::kNotACopy ? standInHulls : sceneHulls;
            size_t at = content.copyOf[i] == LevelSegments::kNotACopy ? f++ : content.copyOf[i];
            hulls.vertices.push_back(from.of(at)), hulls.slack.push_back(from.slack[at]),
                hulls.deviation.push_back(from.deviation[at]);
        }
        clock.mark(level + " stand-ins");
        GridOptions levelOptions = opt;
        levelOptions.filterMargin = margin;
        levelOptions.cellSize = std::max(p.levels[0].cellSize, std::exp2(std::ceil(std::log2(margin))));
        Grid g = buildGrid(levelSegs, hulls, levelOptions);
        clock.mark("");
        p.phases.pop_back();
        gridPhases(size_t(k), g);
        // Local ids to global ones; ascending ids keep each marking's segments together.
        // Each list on its own, on all threads.
        std::vector<uint32_t> listStarts;
        for (uint32_t at = 0; at < g.lists.size(); at += g.lists[at] + 1) listStarts.push_back(at);
        parallelChunks(listStarts.size(), threads, 1024, [&](size_t, size_t begin, size_t end) {
            for (size_t l = begin; l < end; ++l) {
                uint32_t at = listStarts[l], n = g.lists[at];
                for (uint32_t i = 1; i <= n; ++i) g.lists[at + i] = levelIds[g.lists[at + i]];
                std::sort(g.lists.begin() + at + 1, g.lists.begin() + at + 1 + n);
            }
        });
        clock.mark(level + " global ids");
        // This level's stand-ins' polylines are their hulls' vertices.
        KnownPolylines known;
        known.first = p.standIns.size() - content.standIns.size();
        known.vertices.assign(hulls.vertices.begin() + std::ptrdiff_t(content.kept.size()), hulls.vertices.end());
        replaceOverfullCells(g, scene, segs, p, sceneHulls, samples.arc, threads, &known);
        clock.mark(level + " overfull cells");
        p.levels.push_back(std::move(g));
    }
    // Dense cells split where their lists are long, at every level, once every id they
    // may hold (overfull cells' boxes too) exists.
    std::vector<SplitShape> shapes = splitShapes(segs, p.standIns, threads);
    SplitOptions split;
    split.threads = threads;
    clock.mark("split shapes");
    for (Grid& g : p.levels) {
        if (!opt.splitDenseCells) break;
        SplitStats st = splitDenseCells(g, shapes, split);
        clock.mark("level " + std::to_string(&g - p.levels.data()) + " split cells");
        g.splitCells = st.splitCells;
        g.leafLists = st.leaves;
        g.maxSegmentsPerCell = st.maxLeaf;
        g.meanSegmentsPerCell = st.meanLeaf;
    }
    for (const Grid& g : p.levels) {
        p.tableOffsets.push_back(uint32_t(p.table.size()));
        uint32_t listBase = uint32_t(p.lists.size());
        for (glm::uvec2 e : g.table) p.table.push_back(e.x == gpu::kEmptyCellKey ? e : glm::uvec2(e.x, e.y + listBase));
        p.lists.insert(p.lists.end(), g.lists.begin(), g.lists.end());
    }
    clock.mark("flatten levels");
    std::sort(levelIds.begin(), levelIds.end());
    if (levelIds.size() > kMaxListed) {
        // Footprints beyond the coarsest margin see the whole scene as its mean ink.
        glm::dvec2 lo(1e300), hi(-1e300);
        for (const CurveSegment& s : segs) lo = glm::min(lo, s.mid - s.halfLength - s.reach), hi = glm::max(hi, s.mid + s.halfLength + s.reach);
        Polylines lines{&sceneHulls, segs.size(), &samples.arc};
        std::vector<char> used(segs.size() + p.standIns.size());
        for (uint32_t id : levelIds) used[id] = 1;
        lines.prepare(scene, p, used, threads);
        std::vector<uint32_t> boxes;
        for (const Ink& i : inkInBox(levelIds, lo, hi, scene, segs, p, lines)) {
            boxes.push_back(uint32_t(segs.size() + p.standIns.size()));
            p.standIns.push_back(inkBox(i.lo, i.hi, paintFor(p, scene, i.colour), i.amount));
        }
        levelIds = boxes;
    }
    p.coarsestList = uint32_t(p.lists.size());
    appendList(p.lists, levelIds);
    std::vector<uint32_t> all(segs.size());
    for (uint32_t i = 0; i < segs.size(); ++i) all[i] = i;
    p.sceneList = uint32_t(p.lists.size());
    appendList(p.lists, all);
    clock.mark("coarsest and scene lists");
    return p;
}

} // namespace tarmac
