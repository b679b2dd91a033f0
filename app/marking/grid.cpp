#include "marking/grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "layout.h"

namespace tarmac {

namespace {

constexpr int kHullPieces = 16;

double pointSegmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

bool segmentsIntersect(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Distance from the segment ab to the axis-aligned box [lo, hi].
double segmentBoxDistance(glm::dvec2 a, glm::dvec2 b, glm::dvec2 lo, glm::dvec2 hi) {
    auto inside = [&](glm::dvec2 p) { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; };
    if (inside(a) || inside(b)) return 0;
    glm::dvec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i) {
        glm::dvec2 c = corners[i], d = corners[(i + 1) % 4];
        if (segmentsIntersect(a, b, c, d)) return 0;
        best = std::min({best, pointSegmentDistance(c, a, b), pointSegmentDistance(a, c, d),
                         pointSegmentDistance(b, c, d)});
    }
    return best;
}

struct Frame {
    glm::dvec2 origin;
    double cell;
    uint32_t columns, rows;
};

// Appends the keys of every cell within `reach` of the segment's curve.
void appendCells(const CurveHull& hull, double reach, const Frame& f, std::vector<uint32_t>& keys) {
    double r = reach + hull.slack;
    // A hair over half the diagonal, so that rounding never rejects a cell the exact test
    // would keep.
    const double halfDiagonal = f.cell * (0.5 * std::sqrt(2.0) + 1e-9);
    // A curve this close to its chord (against the cell size) is tested as the chord
    // widened by the deviation: every sub-chord lies within it, so no cell is lost, the
    // few extra cells are harmless, and each cell is tested once instead of once per
    // overlapping sub-chord.
    glm::dvec2 first = hull.vertices.front(), last = hull.vertices.back();
    double deviation = 0;
    for (glm::dvec2 v : hull.vertices) deviation = std::max(deviation, pointSegmentDistance(v, first, last));
    std::vector<glm::dvec2> chord;
    const std::vector<glm::dvec2>* pieces = &hull.vertices;
    if (deviation <= 0.05 * f.cell) {
        chord = {first, last};
        pieces = &chord;
        r += deviation;
    }
    for (size_t i = 0; i + 1 < pieces->size(); ++i) {
        glm::dvec2 a = (*pieces)[i], b = (*pieces)[i + 1];
        glm::dvec2 lo = (glm::min(a, b) - r - f.origin) / f.cell;
        glm::dvec2 hi = (glm::max(a, b) + r - f.origin) / f.cell;
        int c0 = std::max(0, int(std::floor(lo.x))), c1 = std::min(int(f.columns) - 1, int(std::floor(hi.x)));
        int r0 = std::max(0, int(std::floor(lo.y))), r1 = std::min(int(f.rows) - 1, int(std::floor(hi.y)));
        for (int row = r0; row <= r1; ++row) {
            // Only the columns near the sub-chord's part in this row's band (widened by
            // r) can be within r of it: a diagonal chord (a long runway stripe at an
            // angle) would otherwise test its whole bounding box at fine cell sizes.
            double yLo = f.origin.y + row * f.cell - r, yHi = yLo + f.cell + 2 * r;
            double xLo = std::min(a.x, b.x), xHi = std::max(a.x, b.x);
            if (a.y != b.y) {
                double t0 = std::clamp((yLo - a.y) / (b.y - a.y), 0.0, 1.0), t1 = std::clamp((yHi - a.y) / (b.y - a.y), 0.0, 1.0);
                double x0 = a.x + (b.x - a.x) * t0, x1 = a.x + (b.x - a.x) * t1;
                xLo = std::min(x0, x1), xHi = std::max(x0, x1);
            }
            // One column more each side: the distance test below decides ties.
            int cLo = std::max(c0, int(std::floor((xLo - r - f.origin.x) / f.cell)) - 1);
            int cHi = std::min(c1, int(std::floor((xHi + r - f.origin.x) / f.cell)) + 1);
            for (int col = cLo; col <= cHi; ++col) {
                glm::dvec2 boxLo = f.origin + glm::dvec2(col, row) * f.cell;
                // The box is within half its diagonal of its centre: the centre's distance
                // settles most cells, the exact box distance only the ring between.
                double centre = pointSegmentDistance(boxLo + 0.5 * f.cell, a, b);
                if (centre > r + halfDiagonal) continue;
                if (centre <= r || segmentBoxDistance(a, b, boxLo, boxLo + f.cell) <= r)
                    keys.push_back(gpu::tm_cellKey(uint32_t(col), uint32_t(row)));
            }
        }
    }
}

struct Extent {
    glm::dvec2 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
};

bool makeFrame(const Extent& e, double cell, Frame& f) {
    f.cell = cell;
    f.origin = e.lo;
    glm::dvec2 n = glm::ceil((e.hi - e.lo) / cell) + 1.0;
    if (n.x > gpu::kMaxCellsPerAxis || n.y > gpu::kMaxCellsPerAxis) return false;
    f.columns = uint32_t(n.x);
    f.rows = uint32_t(n.y);
    return true;
}

// List entries (segment, cell) for one cell size, or SIZE_MAX once over `budget`.
size_t countEntries(const std::vector<CurveHull>& hulls, const std::vector<CurveSegment>& segs,
                    double margin, const Frame& f, size_t budget) {
    size_t total = 0;
    std::vector<uint32_t> keys;
    for (size_t i = 0; i < segs.size(); ++i) {
        keys.clear();
        appendCells(hulls[i], segs[i].reach + margin, f, keys);
        std::sort(keys.begin(), keys.end());
        total += size_t(std::unique(keys.begin(), keys.end()) - keys.begin());
        if (total > budget) return SIZE_MAX;
    }
    return total;
}

} // namespace

CurveHull curveHull(const CurveSegment& s) {
    CurveHull h;
    h.slack = 0;
    for (int i = 0; i <= kHullPieces; ++i)
        h.vertices.push_back(curvePoint(s, s.halfLength * (-1.0 + 2.0 * i / kHullPieces)));
    // The curve is smooth between sample points; measure its deviation from each sub-chord
    // densely and keep a 50% safety factor on top.
    for (int i = 0; i < kHullPieces; ++i)
        for (int k = 1; k < 8; ++k) {
            double x = s.halfLength * (-1.0 + 2.0 * (i + k / 8.0) / kHullPieces);
            h.slack = std::max(h.slack, pointSegmentDistance(curvePoint(s, x), h.vertices[i], h.vertices[i + 1]));
        }
    h.slack = 1.5 * h.slack + 1e-9 * s.halfLength + 1e-6;
    return h;
}

Grid buildGrid(const std::vector<CurveSegment>& segs, const GridOptions& opt) {
    Grid g;
    PhaseClock clock(g.phases);
    g.filterMargin = opt.filterMargin;
    std::vector<CurveHull> hulls;
    Extent ext;
    for (const CurveSegment& s : segs) {
        hulls.push_back(curveHull(s));
        double reach = s.reach + opt.filterMargin + hulls.back().slack;
        for (glm::dvec2 v : hulls.back().vertices) {
            ext.lo = glm::min(ext.lo, v - reach);
            ext.hi = glm::max(ext.hi, v + reach);
        }
    }
    clock.mark("hulls");
    Frame f{};
    if (segs.empty()) {
        g.table.assign(2, glm::uvec2(gpu::kEmptyCellKey, 0));
        return g;
    }
    if (opt.cellSize > 0) {
        if (!makeFrame(ext, opt.cellSize, f))
            throw InputError("cell size " + std::to_string(opt.cellSize) + " m gives more than 65535 cells per axis");
    } else {
        size_t budget = std::max(opt.minEntries, size_t(opt.entriesPerSegment * double(segs.size())));
        bool found = false;
        for (int k = 10; k >= -2; --k) {
            Frame candidate{};
            if (!makeFrame(ext, std::ldexp(1.0, k), candidate)) break;
            if (countEntries(hulls, segs, opt.filterMargin, candidate, budget) == SIZE_MAX) {
                if (!found) f = candidate; // nothing fits the budget: the coarsest frame
                break;
            }
            f = candidate;
            found = true;
        }
        if (f.cell == 0) {
            // Even the coarsest power of two has too many cells: widen to fit.
            double cell = std::ldexp(1.0, 10);
            while (!makeFrame(ext, cell, f)) cell *= 2;
        }
    }
    clock.mark("cell size");
    g.cellSize = f.cell;
    g.origin = f.origin;
    g.columns = f.columns;
    g.rows = f.rows;

    std::vector<uint64_t> entries; // cell key << 32 | segment
    std::vector<uint32_t> keys;
    for (size_t i = 0; i < segs.size(); ++i) {
        keys.clear();
        appendCells(hulls[i], segs[i].reach + opt.filterMargin, f, keys);
        for (uint32_t k : keys) entries.push_back((uint64_t(k) << 32) | i);
    }
    clock.mark("cells");
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
    clock.mark("sort");

    size_t cells = 0;
    for (size_t i = 0; i < entries.size(); ++i)
        if (i == 0 || (entries[i] >> 32) != (entries[i - 1] >> 32)) ++cells;
    size_t tableSize = 2;
    while (tableSize < 2 * cells) tableSize *= 2;
    g.table.assign(tableSize, glm::uvec2(gpu::kEmptyCellKey, 0));
    uint32_t mask = uint32_t(tableSize - 1);
    for (size_t i = 0; i < entries.size();) {
        uint32_t key = uint32_t(entries[i] >> 32);
        size_t j = i;
        while (j < entries.size() && uint32_t(entries[j] >> 32) == key) ++j;
        uint32_t slot = gpu::tm_cellHash(key) & mask, probe = 0;
        while (g.table[slot].x != gpu::kEmptyCellKey) {
            slot = (slot + 1) & mask;
            ++probe;
        }
        g.maxProbe = std::max(g.maxProbe, probe);
        g.table[slot] = glm::uvec2(key, uint32_t(g.lists.size()));
        g.lists.push_back(uint32_t(j - i));
        for (size_t k = i; k < j; ++k) g.lists.push_back(uint32_t(entries[k] & 0xFFFFFFFFu));
        g.maxSegmentsPerCell = std::max(g.maxSegmentsPerCell, uint32_t(j - i));
        i = j;
    }
    g.occupiedCells = uint32_t(cells);
    g.meanSegmentsPerCell = cells ? double(entries.size()) / double(cells) : 0;
    clock.mark("hash");
    return g;
}

std::span<const uint32_t> cellSegments(const Grid& g, glm::dvec2 world) {
    glm::dvec2 c = glm::floor((world - g.origin) / g.cellSize);
    if (!(c.x >= 0 && c.y >= 0 && c.x < g.columns && c.y < g.rows)) return {};
    uint32_t key = gpu::tm_cellKey(uint32_t(c.x), uint32_t(c.y));
    uint32_t mask = uint32_t(g.table.size() - 1);
    uint32_t slot = gpu::tm_cellHash(key) & mask;
    for (uint32_t probe = 0; probe <= g.maxProbe; ++probe) {
        glm::uvec2 e = g.table[slot];
        if (e.x == key) return {g.lists.data() + e.y + 1, g.lists[e.y]};
        if (e.x == gpu::kEmptyCellKey) break;
        slot = (slot + 1) & mask;
    }
    return {};
}

} // namespace tarmac
