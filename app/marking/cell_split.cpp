#include "marking/cell_split.h"

#include <algorithm>
#include <cmath>

#include "layout.h"
#include "marking/box_distance.h"
#include "marking/parallel.h"

namespace tarmac {

namespace {

// One cell's n x n children: (child, id) pairs in id order, and per child its count.
struct Children {
    uint32_t log2 = 0;
    std::vector<uint32_t> child, id, count;
    size_t words() const { // and a count per non-empty child
        size_t w = 2 + count.size() + id.size(); // head, offsets, empty list, ids
        for (uint32_t c : count) w += c > 0;
        return w;
    }
};

// Lists each id in the children its stroke comes within `margin` of. Conservative: a
// child lies within half its diagonal of its centre, so the centre's distance less that
// bounds the child's from below; a few strokes that only pass near a corner are listed
// too, which costs a little work and never a missing stroke. The curve is its chord
// widened by the deviation bound. Each id visits only the children its box reaches.
void listChildren(const std::vector<uint32_t>& ids, const std::vector<SplitShape>& shapes, glm::dvec2 cellLo,
                  double cell, uint32_t log2, double margin, Children& out) {
    const int n = 1 << log2;
    out.log2 = log2;
    out.child.clear();
    out.id.clear();
    out.count.assign(size_t(n) * size_t(n), 0);
    const double size = cell / n, halfDiagonal = size * (0.5 * std::sqrt(2.0) + 1e-9);
    for (uint32_t id : ids) {
        const SplitShape& s = shapes[id];
        double r = s.reach + s.deviation + margin;
        int x0 = std::max(0, int(std::floor((s.lo.x - r - cellLo.x) / size)));
        int x1 = std::min(n - 1, int(std::floor((s.hi.x + r - cellLo.x) / size)));
        int y0 = std::max(0, int(std::floor((s.lo.y - r - cellLo.y) / size)));
        int y1 = std::min(n - 1, int(std::floor((s.hi.y + r - cellLo.y) / size)));
        // Squared distances against the squared bound: no root per child.
        const glm::dvec2 ab = s.b - s.a;
        const double len2 = glm::dot(ab, ab), within2 = (r + halfDiagonal) * (r + halfDiagonal);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                glm::dvec2 centre = cellLo + (glm::dvec2(x, y) + 0.5) * size;
                double t = len2 > 0 ? std::clamp(glm::dot(centre - s.a, ab) / len2, 0.0, 1.0) : 0.0;
                glm::dvec2 d = centre - (s.a + t * ab);
                if (glm::dot(d, d) <= within2) {
                    out.child.push_back(uint32_t(y * n + x));
                    out.id.push_back(id);
                    ++out.count[size_t(y * n + x)];
                }
            }
    }
}

// The split as list words, offsets counted from its head; each child's ids ascend, as
// the pairs came in id order.
std::vector<uint32_t> splitWords(const Children& c) {
    std::vector<uint32_t> w(c.words());
    w[0] = gpu::kCellSplit | c.log2;
    const uint32_t empty = uint32_t(1 + c.count.size());
    w[empty] = 0;
    std::vector<uint32_t> fill(c.count.size());
    uint32_t at = empty + 1;
    for (size_t i = 0; i < c.count.size(); ++i) {
        if (c.count[i] == 0) {
            w[1 + i] = empty;
            continue;
        }
        w[1 + i] = at;
        w[at] = c.count[i];
        fill[i] = at + 1;
        at += 1 + c.count[i];
    }
    for (size_t k = 0; k < c.id.size(); ++k) w[fill[c.child[k]]++] = c.id[k];
    return w;
}

} // namespace

std::vector<SplitShape> splitShapes(const std::vector<CurveSegment>& segs, const std::vector<CurveSegment>& standIns,
                                    unsigned threads) {
    std::vector<SplitShape> shapes(segs.size() + standIns.size());
    parallelChunks(shapes.size(), threadCount(threads), 8192, [&](size_t, size_t begin, size_t end) {
        for (size_t id = begin; id < end; ++id) {
            const CurveSegment& c = id < segs.size() ? segs[id] : standIns[id - segs.size()];
            // Each support arc stays within its sagitta (L/2) |s| / (1 + c) of the chord, and
            // the curve blends the two; a hair more for rounding.
            double sagitta = c.halfLength * std::max(std::abs(c.s1) / (1 + c.c1), std::abs(c.s2) / (1 + c.c2));
            shapes[id] = {c.p1, c.p2, glm::min(c.p1, c.p2), glm::max(c.p1, c.p2), sagitta * 1.001 + 1e-6, c.reach};
        }
    });
    return shapes;
}

SplitStats splitDenseCells(Grid& g, const std::vector<SplitShape>& shapes, const SplitOptions& opt) {
    std::vector<size_t> slots; // the cells to split
    for (size_t slot = 0; slot < g.table.size(); ++slot)
        if (g.table[slot].x != gpu::kEmptyCellKey && g.lists[g.table[slot].y] > opt.splitAbove) slots.push_back(slot);
    // The GPU finds the child from the cell coordinate in float, whose rounding grows with
    // the coordinate: a few of its ulps at the grid's far side, in metres, widen every test.
    const double margin = g.filterMargin + 5e-7 * double(std::max(g.columns, g.rows)) * g.cellSize + 1e-4;
    // Children much smaller than the margin list nearly what their parent does: a list
    // holds everything within the margin of any of its points.
    uint32_t maxLog2 = 0;
    while (maxLog2 < gpu::kMaxSplitLog2 && g.cellSize / double(2u << maxLog2) >= opt.minChildOfMargin * g.filterMargin)
        ++maxLog2;
    std::vector<std::vector<uint32_t>> splits(slots.size()); // empty: not worth splitting
    std::vector<double> means(slots.size());
    parallelChunks(slots.size(), threadCount(opt.threads), 64, [&](size_t, size_t begin, size_t end) {
        Children best, trial;
        for (size_t k = begin; k < end; ++k) {
            glm::uvec2 e = g.table[slots[k]];
            std::vector<uint32_t> ids(g.lists.begin() + e.y + 1, g.lists.begin() + e.y + 1 + g.lists[e.y]);
            glm::dvec2 cellLo = g.origin + glm::dvec2(e.x & 0xFFFFu, e.x >> 16) * g.cellSize;
            double mean = double(ids.size());
            bool have = false;
            for (uint32_t log2 = 1; log2 <= maxLog2; ++log2) {
                listChildren(ids, shapes, cellLo, g.cellSize, log2, margin, trial);
                double m = double(trial.id.size()) / double(trial.count.size());
                if (m > opt.gain * mean || double(trial.words()) > opt.wordsPerEntry * double(ids.size()) + 64) break;
                std::swap(best, trial);
                have = true;
                mean = m;
                if (m <= opt.targetMean) break;
            }
            means[k] = mean;
            if (have) splits[k] = splitWords(best);
        }
    });
    // The lists again, in slot order, each reachable one once: a split cell's long list
    // goes, as do lists left behind by earlier rewrites (overfull cells).
    std::vector<uint32_t> lists;
    lists.reserve(g.lists.size());
    SplitStats stats;
    double meanSum = 0;
    size_t occupied = 0, next = 0;
    for (size_t slot = 0; slot < g.table.size(); ++slot) {
        glm::uvec2& e = g.table[slot];
        if (e.x == gpu::kEmptyCellKey) continue;
        ++occupied;
        bool candidate = next < slots.size() && slots[next] == slot;
        const std::vector<uint32_t>* split = candidate && !splits[next].empty() ? &splits[next] : nullptr;
        uint32_t at = uint32_t(lists.size());
        if (split) {
            lists.insert(lists.end(), split->begin(), split->end());
            ++stats.splitCells;
            uint32_t children = 1u << (2 * ((*split)[0] & 0xFu));
            for (uint32_t c = 0; c < children; ++c) {
                uint32_t count = lists[at + lists[at + 1 + c]];
                stats.leaves += count > 0;
                stats.maxLeaf = std::max(stats.maxLeaf, count);
            }
            meanSum += means[next];
        } else {
            uint32_t count = g.lists[e.y];
            lists.insert(lists.end(), g.lists.begin() + e.y, g.lists.begin() + e.y + 1 + count);
            ++stats.leaves;
            stats.maxLeaf = std::max(stats.maxLeaf, count);
            meanSum += count;
        }
        e.y = at;
        if (candidate) ++next;
    }
    g.lists = std::move(lists);
    stats.meanLeaf = occupied ? meanSum / double(occupied) : 0;
    return stats;
}

uint32_t leafAt(const Grid& g, uint32_t head, glm::dvec2 cellLo, glm::dvec2 world) {
    if (g.lists[head] < gpu::kCellSplit) return head;
    int n = 1 << (g.lists[head] & 0xFu);
    glm::ivec2 c = glm::clamp(glm::ivec2(glm::floor((world - cellLo) / g.cellSize * double(n))), 0, n - 1);
    return head + g.lists[head + 1 + uint32_t(c.y * n + c.x)];
}

} // namespace tarmac
