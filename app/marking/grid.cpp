#include "marking/grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "layout.h"
#include "marking/box_distance.h"
#include "marking/cell_split.h"
#include "marking/parallel.h"

namespace tarmac {

namespace {

struct Frame {
    glm::dvec2 origin;
    double cell;
    uint32_t columns, rows;
};

// Appends the keys of every cell within `reach` of the segment's curve (its hull: the
// kHullVertices vertices at `v`, the slack and the deviation).
void appendCells(const glm::dvec2* v, double slack, double deviation, double reach, const Frame& f,
                 std::vector<uint32_t>& keys) {
    double r = reach + slack;
    // A hair over half the diagonal, so that rounding never rejects a cell the exact test
    // would keep.
    const double halfDiagonal = f.cell * (0.5 * std::sqrt(2.0) + 1e-9);
    // A curve this close to its chord (against the cell size) is tested as the chord
    // widened by the deviation: every sub-chord lies within it, so no cell is lost, the
    // few extra cells are harmless, and each cell is tested once instead of once per
    // overlapping sub-chord.
    glm::dvec2 chord[2] = {v[0], v[kHullVertices - 1]};
    const glm::dvec2* pieces = v;
    int count = kHullVertices;
    if (deviation <= 0.05 * f.cell) {
        pieces = chord;
        count = 2;
        r += deviation;
    }
    for (int i = 0; i + 1 < count; ++i) {
        glm::dvec2 a = pieces[i], b = pieces[i + 1];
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
                if (centre <= r || segmentNearBox(a, b, boxLo, boxLo + f.cell, r))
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

// The cells of each segment for one cell size, without repeats, in segment order: per
// chunk of segments (one per thread) the keys and where each segment's end.
struct Cells {
    struct Chunk {
        size_t first = 0;
        std::vector<uint32_t> keys, ends;
    };
    std::vector<Chunk> chunks;
    size_t total = 0;
};

// SIZE_MAX once over `budget` entries (the chunks are then incomplete). The chunks count
// their entries together, so a listing over the budget stops as soon as it is, on every
// thread; one within it never stops, whatever the threads.
size_t collectCells(const std::vector<CurveSegment>& segs, const HullRefs& hulls, double margin, const Frame& f,
                    size_t budget, unsigned threads, Cells& out) {
    out.chunks.assign(threads, {});
    std::atomic<size_t> listed{0};
    size_t used = parallelChunks(segs.size(), threads, 2048, [&](size_t c, size_t begin, size_t end) {
        Cells::Chunk& chunk = out.chunks[c];
        chunk.first = begin;
        chunk.ends.reserve(end - begin);
        std::vector<uint32_t> keys;
        for (size_t i = begin; i < end; ++i) {
            keys.clear();
            appendCells(hulls.vertices[i], hulls.slack[i], hulls.deviation[i], segs[i].reach + margin, f, keys);
            std::sort(keys.begin(), keys.end());
            keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
            chunk.keys.insert(chunk.keys.end(), keys.begin(), keys.end());
            chunk.ends.push_back(uint32_t(chunk.keys.size()));
            if (listed.fetch_add(keys.size(), std::memory_order_relaxed) + keys.size() > budget) return;
        }
    });
    out.chunks.resize(used);
    out.total = 0;
    for (size_t c = 0; c < used; ++c) {
        if (out.chunks[c].ends.size() != (c + 1 == used ? segs.size() : out.chunks[c + 1].first) - out.chunks[c].first)
            return SIZE_MAX; // stopped over the budget
        out.total += out.chunks[c].keys.size();
    }
    return out.total > budget ? SIZE_MAX : out.total;
}

// (cell key << 32 | segment), ascending: the cells' keys in segment order, sorted stably by
// key in two 16-bit counting passes, so each cell's segments stay ascending.
std::vector<uint64_t> sortedEntries(const Cells& cells) {
    std::vector<uint64_t> a(cells.total), b(cells.total);
    size_t at = 0;
    for (const Cells::Chunk& chunk : cells.chunks) {
        uint32_t begin = 0;
        for (size_t k = 0; k < chunk.ends.size(); ++k) {
            uint64_t seg = chunk.first + k;
            for (uint32_t e = begin; e < chunk.ends[k]; ++e) a[at++] = (uint64_t(chunk.keys[e]) << 32) | seg;
            begin = chunk.ends[k];
        }
    }
    std::vector<size_t> count(65537);
    for (int shift : {32, 48}) {
        std::fill(count.begin(), count.end(), 0);
        for (uint64_t e : a) ++count[((e >> shift) & 0xFFFFu) + 1];
        for (size_t d = 1; d < count.size(); ++d) count[d] += count[d - 1];
        for (uint64_t e : a) b[count[(e >> shift) & 0xFFFFu]++] = e;
        a.swap(b);
    }
    return a;
}

} // namespace

void fillSortedCells(Grid& g, const std::vector<uint64_t>& entries) {
    g.lists.clear();
    g.maxProbe = 0;
    g.maxSegmentsPerCell = 0;
    size_t occupied = 0;
    for (size_t i = 0; i < entries.size(); ++i)
        if (i == 0 || (entries[i] >> 32) != (entries[i - 1] >> 32)) ++occupied;
    size_t tableSize = 2;
    while (tableSize < 2 * occupied) tableSize *= 2;
    g.table.assign(tableSize, glm::uvec2(gpu::kEmptyCellKey, 0));
    g.lists.reserve(entries.size() + occupied);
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
    g.occupiedCells = uint32_t(occupied);
    g.meanSegmentsPerCell = occupied ? double(entries.size()) / double(occupied) : 0;
}

void fillCells(Grid& g, std::vector<uint64_t> entries) {
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
    fillSortedCells(g, entries);
}

Grid buildGrid(const std::vector<CurveSegment>& segs, const GridOptions& opt) {
    HullTable table = curveHulls(segs, opt.threads);
    HullRefs refs;
    refs.slack = table.slack;
    refs.deviation = table.deviation;
    for (size_t i = 0; i < segs.size(); ++i) refs.vertices.push_back(table.of(i));
    return buildGrid(segs, refs, opt);
}

Grid buildGrid(const std::vector<CurveSegment>& segs, const HullRefs& hulls, const GridOptions& opt) {
    Grid g;
    PhaseClock clock(g.phases);
    const unsigned threads = threadCount(opt.threads);
    g.filterMargin = opt.filterMargin;
    Extent ext;
    // Per segment, its hull's box grown by everything appendCells may add to it: a bound
    // on the cells it lists, which settles most cell-size candidates without listing them
    // (only a search for the cell size needs them). The extent is a minimum and maximum,
    // the same whichever way the chunks' are combined.
    const bool search = !(opt.cellSize > 0);
    std::vector<glm::dvec4> bounds(search ? segs.size() : 0);
    std::vector<Extent> parts(threads);
    size_t used = parallelChunks(segs.size(), threads, 4096, [&](size_t c, size_t begin, size_t end) {
        Extent& part = parts[c];
        for (size_t i = begin; i < end; ++i) {
            double reach = segs[i].reach + opt.filterMargin + hulls.slack[i];
            const glm::dvec2* v = hulls.vertices[i];
            glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
            for (int k = 0; k < kHullVertices; ++k) {
                part.lo = glm::min(part.lo, v[k] - reach);
                part.hi = glm::max(part.hi, v[k] + reach);
                lo = glm::min(lo, v[k]), hi = glm::max(hi, v[k]);
            }
            double grow = reach + hulls.deviation[i];
            if (search) bounds[i] = glm::dvec4(lo - grow, hi + grow);
        }
    });
    for (size_t c = 0; c < used; ++c) ext.lo = glm::min(ext.lo, parts[c].lo), ext.hi = glm::max(ext.hi, parts[c].hi);
    // At most this many entries for the frame: the cells of every segment's bound.
    // A count, so the chunks' add up the same whatever the threads.
    auto entryBound = [&](const Frame& fr) {
        std::vector<size_t> totals(threads, 0);
        size_t chunks = parallelChunks(bounds.size(), threads, 16384, [&](size_t c, size_t begin, size_t end) {
            size_t total = 0;
            for (size_t i = begin; i < end; ++i) {
                const glm::dvec4& b = bounds[i];
                glm::dvec2 lo = (glm::dvec2(b.x, b.y) - fr.origin) / fr.cell, hi = (glm::dvec2(b.z, b.w) - fr.origin) / fr.cell;
                int c0 = std::max(0, int(std::floor(lo.x))), c1 = std::min(int(fr.columns) - 1, int(std::floor(hi.x)));
                int r0 = std::max(0, int(std::floor(lo.y))), r1 = std::min(int(fr.rows) - 1, int(std::floor(hi.y)));
                if (c1 >= c0 && r1 >= r0) total += size_t(c1 - c0 + 1) * size_t(r1 - r0 + 1);
            }
            totals[c] = total;
        });
        size_t total = 0;
        for (size_t c = 0; c < chunks; ++c) total += totals[c];
        return total;
    };
    clock.mark("extent");
    Frame f{};
    if (segs.empty()) {
        g.table.assign(2, glm::uvec2(gpu::kEmptyCellKey, 0));
        return g;
    }
    Cells cells; // of frame f once `have`: the last candidate that fitted is f
    bool have = false;
    if (opt.cellSize > 0) {
        if (!makeFrame(ext, opt.cellSize, f))
            throw InputError("cell size " + std::to_string(opt.cellSize) + " m gives more than 65535 cells per axis");
    } else {
        size_t budget = std::max(opt.minEntries, size_t(opt.entriesPerSegment * double(segs.size())));
        bool found = false;
        Cells trial;
        for (int k = 10; k >= -2; --k) {
            Frame candidate{};
            if (!makeFrame(ext, std::ldexp(1.0, k), candidate)) break;
            if (entryBound(candidate) <= budget) { // fits without listing its cells
                f = candidate;
                found = true;
                have = false;
                continue;
            }
            if (collectCells(segs, hulls, opt.filterMargin, candidate, budget, threads, trial) == SIZE_MAX) {
                if (!found) f = candidate; // nothing fits the budget: the coarsest frame
                break;
            }
            f = candidate;
            found = have = true;
            std::swap(cells, trial);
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
    if (!have) collectCells(segs, hulls, opt.filterMargin, f, SIZE_MAX, threads, cells);
    clock.mark("cells");
    std::vector<uint64_t> entries = sortedEntries(cells); // cell key << 32 | segment, ascending
    cells = {};
    clock.mark("sort");

    fillSortedCells(g, entries);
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
        if (e.x == key) {
            uint32_t at = leafAt(g, e.y, g.origin + c * g.cellSize, world);
            return {g.lists.data() + at + 1, g.lists[at]};
        }
        if (e.x == gpu::kEmptyCellKey) break;
        slot = (slot + 1) & mask;
    }
    return {};
}

} // namespace tarmac
