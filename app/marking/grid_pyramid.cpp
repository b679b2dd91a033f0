#include "marking/grid_pyramid.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <span>

#include "layout.h"
#include "marking/cell_split.h"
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

// Fraction of the polyline's length inside the box [lo, hi] (Liang-Barsky clipping); the
// inside parts' extent grows [extentLo, extentHi].
double insideFraction(std::span<const glm::dvec2> line, glm::dvec2 lo, glm::dvec2 hi, glm::dvec2& extentLo,
                      glm::dvec2& extentHi) {
    double total = 0, inside = 0;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        glm::dvec2 a = line[i], d = line[i + 1] - a;
        double t0 = 0, t1 = 1;
        for (int axis = 0; axis < 2; ++axis) {
            if (std::abs(d[axis]) < 1e-15) {
                if (a[axis] < lo[axis] || a[axis] > hi[axis]) t1 = -1;
                continue;
            }
            double ta = (lo[axis] - a[axis]) / d[axis], tb = (hi[axis] - a[axis]) / d[axis];
            t0 = std::max(t0, std::min(ta, tb));
            t1 = std::min(t1, std::max(ta, tb));
        }
        double len = glm::length(d);
        total += len;
        if (t1 > t0) {
            inside += (t1 - t0) * len;
            extentLo = glm::min(extentLo, glm::min(a + t0 * d, a + t1 * d));
            extentHi = glm::max(extentHi, glm::max(a + t0 * d, a + t1 * d));
        }
    }
    return total > 0 ? inside / total : 0;
}

// The curves as 16 chords each: the scene segments' hull vertices (the same points),
// stand-ins' computed once on demand.
struct Polylines {
    const HullTable* scene = nullptr;
    size_t sceneCount = 0;
    const std::vector<double>* sceneArcs = nullptr; // the scene segments' arc lengths
    double ink(uint32_t id, const CurveSegment& s, const Marking* m) const {
        return id < sceneCount ? segmentInk(s, m, (*sceneArcs)[id]) : segmentInk(s, m);
    }
    std::vector<std::vector<glm::dvec2>> byId; // stand-ins, by id - sceneCount
    std::span<const glm::dvec2> of(uint32_t id, const CurveSegment& s) {
        if (id < sceneCount) return {scene->of(id), size_t(kHullVertices)};
        size_t at = id - sceneCount;
        if (at >= byId.size()) byId.resize(at + 1);
        if (byId[at].empty())
            for (int k = 0; k <= 16; ++k) byId[at].push_back(curvePoint(s, s.halfLength * (-1.0 + k / 8.0)));
        return byId[at];
    }
};

// Per colour: ink (square metres) and the extent it lies in.
struct Ink {
    glm::vec4 colour;
    double amount = 0;
    glm::dvec2 lo{1e300}, hi{-1e300};
};
using InkByColour = std::vector<Ink>;

void addInk(InkByColour& ink, glm::vec4 colour, double amount, glm::dvec2 lo, glm::dvec2 hi) {
    auto it = std::find_if(ink.begin(), ink.end(), [&](auto& e) { return e.colour == colour; });
    if (it == ink.end()) ink.push_back({colour}), it = ink.end() - 1;
    it->amount += amount;
    it->lo = glm::min(it->lo, lo), it->hi = glm::max(it->hi, hi);
}

// Per colour, the ink of the listed strokes inside the box [lo, hi] (length clipped to
// it, dashes by their duty cycle, stand-ins by their density) and the part of the box it
// lies in.
InkByColour inkInBox(std::span<const uint32_t> list, glm::dvec2 lo, glm::dvec2 hi, const Scene& scene,
                     const std::vector<CurveSegment>& segs, const GridPyramid& p, Polylines& lines) {
    InkByColour out;
    for (uint32_t id : list) {
        const CurveSegment& s = globalSegment(p, segs, id);
        glm::dvec2 extentLo(1e300), extentHi(-1e300);
        double inside = insideFraction(lines.of(id, s), lo, hi, extentLo, extentHi);
        if (inside > 0)
            addInk(out, colourOf(s, scene, p), lines.ink(id, s, styleOf(s, scene)) * inside,
                   glm::max(lo, extentLo - s.reach), glm::min(hi, extentHi + s.reach));
    }
    return out;
}

// A box over [lo, hi] of one colour with `ink` square metres of strokes in it. Strokes
// piled up this densely overlap: their union covers 1 - exp(-ink / area) of it if they
// lie at random (and ink / area, to first order, when they are sparse and disjoint).
CurveSegment inkBox(glm::dvec2 lo, glm::dvec2 hi, uint32_t paint, double ink) {
    glm::dvec2 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    CurveSegment box = makeSegment(centre - glm::dvec2(half.x, 0), {1, 0}, centre + glm::dvec2(half.x, 0), {1, 0});
    box.halfWidth = box.reach = half.y;
    box.flags = gpu::kSegButtStart | gpu::kSegButtEnd;
    box.marking = paint;
    box.density = std::clamp(1.0 - std::exp(-ink / (4 * half.x * half.y)), 1e-6, 1.0);
    return box;
}

// Replaces each list longer than kMaxListed by the mean ink of the cells a slice looked up
// there can reach (the cell and its neighbours within the margin): per cell and colour, a
// box over the cell whose density is the ink of that cell's strokes clipped to it over its
// area (overlapping strokes saturate). The picture is then resolved to the cell size, and
// the work bounded; where even the boxes are too many, one box per colour over them all.
void replaceOverfullCells(Grid& g, const Scene& scene, const std::vector<CurveSegment>& segs, GridPyramid& p,
                          const HullTable& hulls, const std::vector<double>& arcs) {
    const int ring = int(std::ceil(g.filterMargin / g.cellSize));
    std::vector<std::pair<size_t, std::vector<CurveSegment>>> replaced; // table slot, its boxes
    std::unordered_map<uint32_t, InkByColour> cellInk;
    Polylines lines{&hulls, segs.size(), &arcs};
    for (size_t slot = 0; slot < g.table.size(); ++slot) {
        glm::uvec2 e = g.table[slot];
        if (e.x == gpu::kEmptyCellKey || g.lists[e.y] <= kMaxListed) continue;
        // Blocks of cells, as small as keep the boxes within the bound.
        int col = int(e.x & 0xFFFFu), row = int(e.x >> 16);
        std::vector<CurveSegment> boxes;
        for (int block = 1;; block *= 2) {
            boxes.clear();
            for (int by = -ring; by <= ring; by += block)
                for (int bx = -ring; bx <= ring; bx += block) {
                    InkByColour ink;
                    for (int dy = by; dy < std::min(by + block, ring + 1); ++dy)
                        for (int dx = bx; dx < std::min(bx + block, ring + 1); ++dx) {
                            glm::dvec2 cell(col + dx, row + dy);
                            if (cell.x < 0 || cell.y < 0 || cell.x >= g.columns || cell.y >= g.rows) continue;
                            glm::dvec2 cellLo = g.origin + cell * g.cellSize, cellHi = cellLo + g.cellSize;
                            uint32_t key = gpu::tm_cellKey(uint32_t(cell.x), uint32_t(cell.y));
                            if (!cellInk.count(key))
                                cellInk[key] = inkInBox(cellSegments(g, 0.5 * (cellLo + cellHi)), cellLo, cellHi, scene,
                                                        segs, p, lines);
                            for (const Ink& i : cellInk[key]) addInk(ink, i.colour, i.amount, i.lo, i.hi);
                        }
                    for (const Ink& i : ink) boxes.push_back(inkBox(i.lo, i.hi, paintFor(p, scene, i.colour), i.amount));
                }
            if (boxes.size() <= kMaxListed || block > 2 * ring + 1) break;
        }
        // One colour's boxes together: they add up like one marking's segments.
        std::stable_sort(boxes.begin(), boxes.end(), [](auto& a, auto& b) { return a.marking < b.marking; });
        replaced.push_back({slot, boxes});
    }
    // New lists go at the end, once every cell is measured: a neighbour's own list must
    // still be its strokes while it is measured.
    for (auto& [slot, boxes] : replaced) {
        g.table[slot].y = uint32_t(g.lists.size());
        g.lists.push_back(uint32_t(boxes.size()));
        for (const CurveSegment& b : boxes) {
            g.lists.push_back(uint32_t(segs.size() + p.standIns.size()));
            p.standIns.push_back(b);
        }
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
    PhaseClock clock(p.phases);
    auto gridPhases = [&](size_t k, const Grid& g) {
        for (const PhaseTime& t : g.phases) p.phases.push_back({"level " + std::to_string(k) + " " + t.name, t.ms});
    };
    const unsigned threads = threadCount(opt.threads);
    // The scene segments' hulls and arc-length samples, once for every level.
    HullTable sceneHulls = curveHulls(segs, threads);
    CurveSamples samples = curveSamples(segs, sceneHulls, threads);
    clock.mark("hulls");
    HullRefs sceneRefs;
    sceneRefs.slack = sceneHulls.slack;
    sceneRefs.vertices.resize(segs.size());
    for (size_t i = 0; i < segs.size(); ++i) sceneRefs.vertices[i] = sceneHulls.of(i);
    p.levels.push_back(buildGrid(segs, sceneRefs, opt));
    sceneRefs = {};
    clock.mark("level 0 grid");
    p.phases.pop_back();
    gridPhases(0, p.levels[0]);
    replaceOverfullCells(p.levels[0], scene, segs, p, sceneHulls, samples.arc);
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
        levelSegs.reserve(content.kept.size() + content.standIns.size());
        levelIds.clear();
        HullRefs hulls;
        for (uint32_t i : content.kept)
            levelSegs.push_back(segs[i]), levelIds.push_back(i), hulls.vertices.push_back(sceneHulls.of(i)),
                hulls.slack.push_back(sceneHulls.slack[i]);
        for (CurveSegment s : content.standIns) {
            if (s.marking >= sceneMarkings) s.marking = paintFor(p, scene, content.paints[s.marking - sceneMarkings]);
            levelIds.push_back(uint32_t(segs.size() + p.standIns.size()));
            levelSegs.push_back(s);
            p.standIns.push_back(s);
        }
        HullTable standInHulls = curveHulls(content.standIns, threads);
        for (size_t i = 0; i < content.standIns.size(); ++i)
            hulls.vertices.push_back(standInHulls.of(i)), hulls.slack.push_back(standInHulls.slack[i]);
        clock.mark(level + " stand-ins");
        GridOptions levelOptions = opt;
        levelOptions.filterMargin = margin;
        levelOptions.cellSize = std::max(p.levels[0].cellSize, std::exp2(std::ceil(std::log2(margin))));
        Grid g = buildGrid(levelSegs, hulls, levelOptions);
        clock.mark("");
        p.phases.pop_back();
        gridPhases(size_t(k), g);
        // Local ids to global ones; ascending ids keep each marking's segments together.
        for (uint32_t at = 0; at < g.lists.size();) {
            uint32_t n = g.lists[at];
            for (uint32_t i = 1; i <= n; ++i) g.lists[at + i] = levelIds[g.lists[at + i]];
            std::sort(g.lists.begin() + at + 1, g.lists.begin() + at + 1 + n);
            at += n + 1;
        }
        clock.mark(level + " global ids");
        replaceOverfullCells(g, scene, segs, p, sceneHulls, samples.arc);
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
