#include "marking/grid_pyramid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <span>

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

// Beyond this many segments in one cell, the cell is drawn as its mean ink: the fallback
// that bounds the work of a pixel however many strokes pile up in one place.
constexpr uint32_t kMaxListed = 128;

const CurveSegment& globalSegment(const GridPyramid& p, const std::vector<CurveSegment>& segs, uint32_t id) {
    return id < segs.size() ? segs[id] : p.standIns[id - segs.size()];
}

// The paint (marking id) of a colour for boxes, shared by all boxes of that colour so the
// boxes tiling an area add up seamlessly, as the segments of one marking do.
uint32_t paintFor(GridPyramid& p, const Scene& scene, glm::vec4 colour) {
    auto it = std::find(p.paints.begin(), p.paints.end(), colour);
    if (it == p.paints.end()) p.paints.push_back(colour), it = p.paints.end() - 1;
    return uint32_t(scene.markings.size() + size_t(it - p.paints.begin()));
}

glm::vec4 colourOf(const CurveSegment& s, const Scene& scene, const GridPyramid& p) {
    return s.marking < scene.markings.size() ? scene.markings[s.marking].color
                                             : p.paints[s.marking - scene.markings.size()];
}

const Marking* styleOf(const CurveSegment& s, const Scene& scene) {
    return s.marking < scene.markings.size() ? &scene.markings[s.marking] : nullptr;
}

// Per colour, the fraction of the square [lo, lo + size] that the listed strokes cover,
// from a grid of samples (their union: piled-up strokes overlap).
std::vector<std::pair<glm::vec4, double>> coveredFraction(const Grid& g, std::span<const uint32_t> list, glm::dvec2 lo,
                                                          double size, const Scene& scene,
                                                          const std::vector<CurveSegment>& segs, const GridPyramid& p) {
    constexpr int kSamples = 8;
    std::vector<std::pair<glm::vec4, double>> out;
    for (int j = 0; j < kSamples; ++j)
        for (int i = 0; i < kSamples; ++i) {
            glm::dvec2 q = lo + (glm::dvec2(i, j) + 0.5) * (size / kSamples);
            std::vector<glm::vec4> hit;
            for (uint32_t id : list) {
                const CurveSegment& s = globalSegment(p, segs, id);
                if (glm::length(q - s.mid) > 1.5 * s.halfLength + s.reach) continue;
                glm::vec4 colour = colourOf(s, scene, p);
                if (std::find(hit.begin(), hit.end(), colour) != hit.end()) continue;
                if (strokeCovers(s, styleOf(s, scene), q)) hit.push_back(colour);
            }
            for (glm::vec4 c : hit) {
                auto it = std::find_if(out.begin(), out.end(), [&](auto& e) { return e.first == c; });
                if (it == out.end()) out.push_back({c, 0.0}), it = out.end() - 1;
                it->second += 1.0 / (kSamples * kSamples);
            }
        }
    (void)g;
    return out;
}

// Replaces each list longer than kMaxListed by the coverage of the cells a slice looked up
// there can reach (the cell and its neighbours within the margin): per cell and colour, a
// box over the cell whose density is the fraction of it the cell's strokes cover. The
// result is resolved to the cell size, and bounded in work.
void replaceOverfullCells(Grid& g, const Scene& scene, const std::vector<CurveSegment>& segs, GridPyramid& p) {
    const int ring = int(std::ceil(g.filterMargin / g.cellSize));
    std::vector<std::pair<uint32_t, std::vector<uint32_t>>> replaced; // list offset, its boxes
    std::map<uint32_t, std::vector<std::pair<glm::vec4, double>>> coverage; // by cell key
    for (const glm::uvec2& e : g.table) {
        if (e.x == gpu::kEmptyCellKey || g.lists[e.y] <= kMaxListed) continue;
        std::vector<CurveSegment> boxes;
        int col = int(e.x & 0xFFFFu), row = int(e.x >> 16);
        for (int dy = -ring; dy <= ring; ++dy)
            for (int dx = -ring; dx <= ring; ++dx) {
                glm::dvec2 cell(col + dx, row + dy);
                if (cell.x < 0 || cell.y < 0 || cell.x >= g.columns || cell.y >= g.rows) continue;
                glm::dvec2 lo = g.origin + cell * g.cellSize;
                uint32_t key = gpu::tm_cellKey(uint32_t(cell.x), uint32_t(cell.y));
                if (!coverage.count(key))
                    coverage[key] = coveredFraction(g, cellSegments(g, lo + 0.5 * g.cellSize), lo, g.cellSize, scene, segs, p);
                for (const auto& [colour, fraction] : coverage[key]) {
                    glm::dvec2 centre = lo + 0.5 * g.cellSize;
                    double half = 0.5 * g.cellSize;
                    CurveSegment box = makeSegment(centre - glm::dvec2(half, 0), {1, 0}, centre + glm::dvec2(half, 0), {1, 0});
                    box.halfWidth = box.reach = half;
                    box.flags = gpu::kSegButtStart | gpu::kSegButtEnd;
                    box.marking = paintFor(p, scene, colour);
                    box.density = fraction;
                    boxes.push_back(box);
                }
            }
        // One colour's boxes together: they add up like one marking's segments.
        std::stable_sort(boxes.begin(), boxes.end(), [](auto& a, auto& b) { return a.marking < b.marking; });
        std::vector<uint32_t> ids;
        for (const CurveSegment& b : boxes) {
            ids.push_back(uint32_t(segs.size() + p.standIns.size()));
            p.standIns.push_back(b);
        }
        replaced.push_back({e.y, ids});
    }
    // Written after all are measured: a neighbour's own list must still be its strokes.
    for (auto& [offset, ids] : replaced) {
        ids.resize(std::min<size_t>(ids.size(), g.lists[offset]));
        g.lists[offset] = uint32_t(ids.size());
        std::copy(ids.begin(), ids.end(), g.lists.begin() + offset + 1);
    }
    g.maxSegmentsPerCell = 0;
    double entries = 0;
    for (const glm::uvec2& e : g.table)
        if (e.x != gpu::kEmptyCellKey) g.maxSegmentsPerCell = std::max(g.maxSegmentsPerCell, g.lists[e.y]), entries += g.lists[e.y];
    g.meanSegmentsPerCell = g.occupiedCells ? entries / g.occupiedCells : 0;
}

void appendList(std::vector<uint32_t>& lists, const std::vector<uint32_t>& ids) {
    lists.push_back(uint32_t(ids.size()));
    lists.insert(lists.end(), ids.begin(), ids.end());
}

} // namespace

GridPyramid buildPyramid(const Scene& scene, const std::vector<CurveSegment>& segs, const GridOptions& opt) {
    GridPyramid p;
    p.levels.push_back(buildGrid(segs, opt));
    replaceOverfullCells(p.levels[0], scene, segs, p);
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
            if (s.marking >= sceneMarkings) s.marking = paintFor(p, scene, content.paints[s.marking - sceneMarkings]);
            levelIds.push_back(uint32_t(segs.size() + p.standIns.size()));
            levelSegs.push_back(s);
            p.standIns.push_back(s);
        }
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
        replaceOverfullCells(g, scene, segs, p);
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
