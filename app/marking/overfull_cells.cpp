#include "marking/overfull_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "layout.h"
#include "marking/parallel.h"

namespace tarmac {

namespace {

const CurveSegment& globalSegment(const GridPyramid& p, const std::vector<CurveSegment>& segs, uint32_t id) {
    return id < segs.size() ? segs[id] : p.standIns[id - segs.size()];
}

Paint colourOf(const CurveSegment& s, const Scene& scene, const GridPyramid& p) {
    if (s.marking >= scene.markings.size()) return p.paints[s.marking - scene.markings.size()];
    const Marking& m = scene.markings[s.marking];
    return {m.color, m.rim};
}

const Marking* styleOf(const CurveSegment& s, const Scene& scene) {
    return s.marking < scene.markings.size() ? &scene.markings[s.marking] : nullptr;
}

// Total length of a polyline's chords, summed as insideFraction always did, and its box.
Outline outlineOf(std::span<const glm::dvec2> line) {
    Outline o;
    o.length = 0;
    o.lo = o.hi = line[0];
    for (size_t i = 0; i + 1 < line.size(); ++i) o.length += glm::length(line[i + 1] - line[i]);
    for (glm::dvec2 v : line) o.lo = glm::min(o.lo, v), o.hi = glm::max(o.hi, v);
    return o;
}

// Fraction of the polyline's length (`total`, outlineOf's) inside the box [lo, hi]
// (Liang-Barsky clipping); the inside parts' extent grows [extentLo, extentHi]. A chord
// with both ends beyond one side cannot reach the box, and one with both ends in it is
// clipped to [0, 1]: the clipping's divisions give exactly that (rounding is monotone),
// so both skip them.
double insideFraction(std::span<const glm::dvec2> line, double total, glm::dvec2 lo, glm::dvec2 hi,
                      glm::dvec2& extentLo, glm::dvec2& extentHi) {
    double inside = 0;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        glm::dvec2 a = line[i], b = line[i + 1];
        if ((a.x < lo.x && b.x < lo.x) || (a.x > hi.x && b.x > hi.x) || (a.y < lo.y && b.y < lo.y) ||
            (a.y > hi.y && b.y > hi.y))
            continue;
        glm::dvec2 d = b - a;
        double t0 = 0, t1 = 1;
        bool within = a.x >= lo.x && a.x <= hi.x && b.x >= lo.x && b.x <= hi.x && a.y >= lo.y && a.y <= hi.y &&
                      b.y >= lo.y && b.y <= hi.y;
        for (int axis = 0; axis < 2 && !within; ++axis) {
            if (std::abs(d[axis]) < 1e-15) {
                if (a[axis] < lo[axis] || a[axis] > hi[axis]) t1 = -1;
                continue;
            }
            double ta = (lo[axis] - a[axis]) / d[axis], tb = (hi[axis] - a[axis]) / d[axis];
            t0 = std::max(t0, std::min(ta, tb));
            t1 = std::min(t1, std::max(ta, tb));
        }
        if (t1 > t0) {
            inside += (t1 - t0) * glm::length(d);
            extentLo = glm::min(extentLo, glm::min(a + t0 * d, a + t1 * d));
            extentHi = glm::max(extentHi, glm::max(a + t0 * d, a + t1 * d));
        }
    }
    return total > 0 ? inside / total : 0;
}

void addInk(InkByColour& ink, const Paint& colour, double amount, glm::dvec2 lo, glm::dvec2 hi) {
    auto it = std::find_if(ink.begin(), ink.end(), [&](auto& e) { return e.colour == colour; });
    if (it == ink.end()) ink.push_back({colour}), it = ink.end() - 1;
    it->amount += amount;
    it->lo = glm::min(it->lo, lo), it->hi = glm::max(it->hi, hi);
}

} // namespace

void Polylines::prepare(const Scene& scene, const GridPyramid& p, const std::vector<char>& used, unsigned threads) {
    threads = threadCount(threads);
    size_t standIns = used.size() > sceneCount ? used.size() - sceneCount : 0;
    if (row.size() < standIns) row.resize(standIns, kNone);
    std::vector<uint32_t> fresh; // stand-in indices, each given the next row
    for (size_t i = 0; i < standIns; ++i)
        if (used[sceneCount + i] && row[i] == kNone) row[i] = uint32_t(inks.size() + fresh.size()), fresh.push_back(uint32_t(i));
    size_t base = inks.size();
    inks.resize(base + fresh.size());
    outlines.resize(inks.size());
    rowPoints.resize(inks.size());
    std::vector<size_t> at(fresh.size(), SIZE_MAX); // into this call's block, for those not known
    size_t own = 0;
    for (size_t f = 0; f < fresh.size(); ++f) {
        size_t i = fresh[f];
        if (known && i >= known->first && i - known->first < known->vertices.size())
            rowPoints[base + f] = known->vertices[i - known->first];
        else
            at[f] = own++;
    }
    owned.emplace_back(own * kHullVertices);
    glm::dvec2* block = owned.back().data();
    parallelChunks(fresh.size(), threads, 1024, [&](size_t, size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            const CurveSegment& s = p.standIns[fresh[f]];
            if (at[f] == SIZE_MAX) {
                // The hull's vertices are curvePoint's at the same parameters, and every
                // second one is arcLength's sample: the same ink as strokeInk(s, m).
                const glm::dvec2* v = rowPoints[base + f];
                double arc = 0;
                for (int q = 1; q < kHullVertices; q += 2) arc += glm::length(v[q + 1] - v[q - 1]);
                outlines[base + f] = outlineOf({v, size_t(kHullVertices)});
                inks[base + f] = strokeInk(s, styleOf(s, scene), arc);
                continue;
            }
            glm::dvec2* v = block + at[f] * kHullVertices;
            for (int k = 0; k <= 16; ++k) v[k] = curvePoint(s, s.halfLength * (-1.0 + k / 8.0));
            rowPoints[base + f] = v;
            outlines[base + f] = outlineOf({v, size_t(kHullVertices)});
            inks[base + f] = strokeInk(s, styleOf(s, scene));
        }
    });
    if (sceneOutlines.empty()) sceneOutlines.resize(sceneCount);
    parallelChunks(std::min(sceneCount, used.size()), threads, 4096, [&](size_t, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i)
            if (used[i] && std::isnan(sceneOutlines[i].length)) sceneOutlines[i] = outlineOf(of(uint32_t(i)));
    });
}

std::span<const glm::dvec2> Polylines::of(uint32_t id) const {
    if (id < sceneCount) return {hulls->of(id), size_t(kHullVertices)};
    return {rowPoints[row[id - sceneCount]], size_t(kHullVertices)};
}

const Outline& Polylines::outline(uint32_t id) const {
    return id < sceneCount ? sceneOutlines[id] : outlines[row[id - sceneCount]];
}

double Polylines::ink(uint32_t id, const CurveSegment& s, const Scene& scene) const {
    return id < sceneCount ? strokeInk(s, styleOf(s, scene), (*sceneArcs)[id]) : inks[row[id - sceneCount]];
}

InkByColour inkInBox(std::span<const uint32_t> list, glm::dvec2 lo, glm::dvec2 hi, const Scene& scene,
                     const std::vector<CurveSegment>& segs, const GridPyramid& p, const Polylines& lines) {
    InkByColour out;
    for (uint32_t id : list) {
        // Every chord of a polyline whose box is beyond one side of this one has both ends
        // beyond it: insideFraction would give 0.
        const Outline& o = lines.outline(id);
        if (o.hi.x < lo.x || o.lo.x > hi.x || o.hi.y < lo.y || o.lo.y > hi.y) continue;
        const CurveSegment& s = globalSegment(p, segs, id);
        glm::dvec2 extentLo(1e300), extentHi(-1e300);
        double inside = insideFraction(lines.of(id), o.length, lo, hi, extentLo, extentHi);
        if (inside > 0)
            addInk(out, colourOf(s, scene, p), lines.ink(id, s, scene) * inside, glm::max(lo, extentLo - s.reach),
                   glm::min(hi, extentHi + s.reach));
    }
    return out;
}

// Strokes piled up this densely overlap: their union covers 1 - exp(-ink / area) of the
// box if they lie at random (and ink / area, to first order, when they are sparse and
// disjoint).
CurveSegment inkBox(glm::dvec2 lo, glm::dvec2 hi, uint32_t paint, double ink) {
    glm::dvec2 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    CurveSegment box = makeSegment(centre - glm::dvec2(half.x, 0), {1, 0}, centre + glm::dvec2(half.x, 0), {1, 0});
    box.halfWidth = box.reach = half.y;
    box.flags = gpu::kSegButtStart | gpu::kSegButtEnd;
    box.marking = paint;
    box.density = std::clamp(1.0 - std::exp(-ink / (4 * half.x * half.y)), 1e-6, 1.0);
    return box;
}

// Shared by all boxes of a colour so the boxes tiling an area add up seamlessly, as the
// segments of one marking do.
uint32_t paintFor(GridPyramid& p, const Scene& scene, const Paint& colour) {
    auto it = std::find(p.paints.begin(), p.paints.end(), colour);
    if (it == p.paints.end()) p.paints.push_back(colour), it = p.paints.end() - 1;
    return uint32_t(scene.markings.size() + size_t(it - p.paints.begin()));
}

// Per cell and colour, a box over the cell whose density is the ink of that cell's
// strokes clipped to it over its area (overlapping strokes saturate). The picture is then
// resolved to the cell size, and the work bounded; where even the boxes are too many, one
// box per colour over them all. Every cell's ink is measured first, on all threads, each
// from its own list alone; the boxes are then made in slot order, which gives the paints.
void replaceOverfullCells(Grid& g, const Scene& scene, const std::vector<CurveSegment>& segs, GridPyramid& p,
                          const HullTable& hulls, const std::vector<double>& arcs, unsigned threads,
                          const KnownPolylines* known) {
    const int ring = int(std::ceil(g.filterMargin / g.cellSize));
    std::vector<size_t> overfull; // table slots, ascending
    for (size_t slot = 0; slot < g.table.size(); ++slot) {
        glm::uvec2 e = g.table[slot];
        if (e.x != gpu::kEmptyCellKey && g.lists[e.y] > kMaxListed) overfull.push_back(slot);
    }
    auto inRange = [&](int col, int row) { return col >= 0 && row >= 0 && col < int(g.columns) && row < int(g.rows); };
    // The cells the boxes measure: each overfull cell's neighbours within the ring.
    std::vector<uint32_t> keys;
    for (size_t slot : overfull) {
        int col = int(g.table[slot].x & 0xFFFFu), row = int(g.table[slot].x >> 16);
        for (int dy = -ring; dy <= ring; ++dy)
            for (int dx = -ring; dx <= ring; ++dx)
                if (inRange(col + dx, row + dy)) keys.push_back(gpu::tm_cellKey(uint32_t(col + dx), uint32_t(row + dy)));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    auto cellBox = [&](uint32_t key, glm::dvec2& lo, glm::dvec2& hi) {
        lo = g.origin + glm::dvec2(key & 0xFFFFu, key >> 16) * g.cellSize, hi = lo + g.cellSize;
    };
    std::vector<std::span<const uint32_t>> cellLists(keys.size());
    std::vector<char> used(keys.empty() ? 0 : segs.size() + p.standIns.size()); // by global id
    for (size_t i = 0; i < keys.size(); ++i) {
        glm::dvec2 lo, hi;
        cellBox(keys[i], lo, hi);
        cellLists[i] = cellSegments(g, 0.5 * (lo + hi));
        for (uint32_t id : cellLists[i]) used[id] = 1;
    }
    Polylines lines{&hulls, segs.size(), &arcs};
    lines.known = known;
    lines.prepare(scene, p, used, threads);
    std::vector<InkByColour> cellInk(keys.size());
    parallelChunks(keys.size(), threadCount(threads), 64, [&](size_t, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            glm::dvec2 lo, hi;
            cellBox(keys[i], lo, hi);
            cellInk[i] = inkInBox(cellLists[i], lo, hi, scene, segs, p, lines);
        }
    });
    auto inkOf = [&](uint32_t key) -> const InkByColour& {
        return cellInk[size_t(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin())];
    };
    std::vector<std::pair<size_t, std::vector<CurveSegment>>> replaced; // table slot, its boxes
    for (size_t slot : overfull) {
        // Blocks of cells, as small as keep the boxes within the bound.
        int col = int(g.table[slot].x & 0xFFFFu), row = int(g.table[slot].x >> 16);
        std::vector<CurveSegment> boxes;
        for (int block = 1;; block *= 2) {
            boxes.clear();
            for (int by = -ring; by <= ring; by += block)
                for (int bx = -ring; bx <= ring; bx += block) {
                    InkByColour ink;
                    for (int dy = by; dy < std::min(by + block, ring + 1); ++dy)
                        for (int dx = bx; dx < std::min(bx + block, ring + 1); ++dx) {
                            if (!inRange(col + dx, row + dy)) continue;
                            for (const Ink& i : inkOf(gpu::tm_cellKey(uint32_t(col + dx), uint32_t(row + dy))))
                                addInk(ink, i.colour, i.amount, i.lo, i.hi);
                        }
                    for (const Ink& i : ink) boxes.push_back(inkBox(i.lo, i.hi, paintFor(p, scene, i.colour), i.amount));
                }
            if (boxes.size() <= kMaxListed || block > 2 * ring + 1) break;
        }
        // One colour's boxes together: they add up like one marking's segments.
        std::stable_sort(boxes.begin(), boxes.end(), [](auto& a, auto& b) { return a.marking < b.marking; });
        replaced.push_back({slot, std::move(boxes)});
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

} // namespace tarmac
