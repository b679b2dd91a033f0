#include "marking/fill_grid.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tarmac {

namespace {

// Level 0's cells: coarse enough that a large apron's inside is a few thousand headers,
// fine enough that a cell holds a handful of boundary pieces.
constexpr double kBaseCell = 16.0;
constexpr int kMaxFillLevels = 24;
// Metres a cell's reference point keeps from every chord listed there: far beyond the
// float rounding of the pass's side test (about 1 mm at 5 km from the scene's centre).
constexpr double kClearance = 0.05;

glm::dvec2 endPoint(const gpu::FillPiece& p, int end) { return glm::dvec2(end == 0 ? p.p1 : p.p2); }

double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

// A region's pieces in horizontal bands, so that the +x ray's crossings are counted over
// the pieces whose chords span the point's y, not over the whole region.
struct Bands {
    double y0 = 0, height = 1;
    std::vector<std::vector<uint32_t>> ids;
    const std::vector<uint32_t>& at(double y) const {
        long k = std::clamp(long(std::floor((y - y0) / height)), 0L, long(ids.size()) - 1);
        return ids[size_t(k)];
    }
};

Bands bandsOf(const std::vector<gpu::FillPiece>& pieces, const std::vector<uint32_t>& ids) {
    Bands b;
    double lo = 1e300, hi = -1e300;
    for (uint32_t i : ids)
        for (int e = 0; e < 2; ++e) lo = std::min(lo, endPoint(pieces[i], e).y), hi = std::max(hi, endPoint(pieces[i], e).y);
    size_t count = std::clamp<size_t>(ids.size() / 4, 1, 4096);
    b.y0 = lo;
    b.height = std::max((hi - lo) / double(count), 1e-6);
    b.ids.resize(count);
    for (uint32_t i : ids) {
        double a = endPoint(pieces[i], 0).y, c = endPoint(pieces[i], 1).y;
        long k0 = std::clamp(long(std::floor((std::min(a, c) - b.y0) / b.height)), 0L, long(count) - 1);
        long k1 = std::clamp(long(std::floor((std::max(a, c) - b.y0) / b.height)), 0L, long(count) - 1);
        for (long k = k0; k <= k1; ++k) b.ids[size_t(k)].push_back(i);
    }
    return b;
}

// How far a piece's curve can leave its chord: the larger support arc's sagitta.
double bulgeOf(const gpu::FillPiece& p) {
    return 0.5 * glm::length(glm::dvec2(p.p2 - p.p1)) * std::max(std::abs(double(p.halfTan1)), std::abs(double(p.halfTan2)));
}

struct Frame {
    glm::dvec2 origin{0};
    double cell = 1;
    uint32_t columns = 0, rows = 0;
};

Frame frameFor(glm::dvec2 lo, glm::dvec2 hi, double margin, double cell) {
    Frame f;
    for (;; cell *= 2) {
        f.cell = cell;
        f.origin = glm::floor((lo - margin) / cell) * cell;
        glm::dvec2 n = glm::ceil((hi + margin - f.origin) / cell);
        if (n.x <= double(gpu::kMaxCellsPerAxis) && n.y <= double(gpu::kMaxCellsPerAxis)) {
            f.columns = uint32_t(std::max(n.x, 1.0)), f.rows = uint32_t(std::max(n.y, 1.0));
            return f;
        }
    }
}

// One list entry before sorting: by cell, region, header before pieces.
struct Entry {
    uint64_t order; // key << 32 | (region + 1) << 1 | (0 header, 1 piece); key << 32: the clearance word
    uint32_t word;
    bool operator<(const Entry& o) const { return order != o.order ? order < o.order : word < o.word; }
};

uint32_t headerWord(uint32_t region, int winding, uint32_t point) {
    uint32_t w = uint32_t(std::clamp(winding + int(gpu::kFillWindingBias), 0, 255));
    return gpu::kFillHeader | point << gpu::kFillPointShift | w << gpu::kFillWindingShift | region;
}

// The level's lists: every piece in the cells its box (with bulge) widened by the margin
// meets, a header per (cell, region) with pieces, and a header alone in every cell inside
// a region that none of its pieces reaches.
// Squared distances along one row or column to the nearest zero of f (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas), in place.
void distanceTransform1D(std::vector<double>& f) {
    const size_t n = f.size();
    std::vector<double> d(n), z(n + 1);
    std::vector<size_t> v(n);
    size_t k = 0;
    v[0] = 0, z[0] = -1e300, z[1] = 1e300;
    for (size_t q = 1; q < n; ++q) {
        double s;
        for (;;) {
            size_t p = v[k];
            s = ((f[q] + double(q) * double(q)) - (f[p] + double(p) * double(p))) / (2.0 * double(q) - 2.0 * double(p));
            if (s > z[k] || k == 0) break;
            --k;
        }
        if (s <= z[k]) { // k == 0 and the new parabola is lower everywhere
            v[0] = q, z[0] = -1e300, z[1] = 1e300;
            continue;
        }
        ++k;
        v[k] = q, z[k] = s, z[k + 1] = 1e300;
    }
    k = 0;
    for (size_t q = 0; q < n; ++q) {
        while (z[k + 1] < double(q)) ++k;
        double dq = double(q) - double(v[k]);
        d[q] = dq * dq + f[v[k]];
    }
    f = std::move(d);
}

// Per cell of the frame, a lower bound (metres) on the distance from any of its points to
// any piece: over the cell's 4 x 4 sub-cells, the exact distance between a sub-cell's
// centre and the nearest sub-cell that a piece's lens may touch, less both sub-cells'
// half-diagonals (5.7 m of a 16 m cell: the whole cell's would cost 23 m).
std::vector<double> cellClearance(const FillGrid& fg, const Frame& f) {
    constexpr size_t kSub = 4;
    const double sub = f.cell / double(kSub);
    const size_t w = f.columns * kSub, h = f.rows * kSub;
    std::vector<double> d(w * h, 1e30);
    for (const gpu::FillPiece& p : fg.gpuPieces) {
        double pad = bulgeOf(p) + 0.7072 * sub;
        glm::dvec2 a = glm::min(endPoint(p, 0), endPoint(p, 1)) - pad, b = glm::max(endPoint(p, 0), endPoint(p, 1)) + pad;
        glm::dvec2 g0 = glm::clamp(glm::floor((a - f.origin) / sub), glm::dvec2(0), glm::dvec2(w - 1, h - 1));
        glm::dvec2 g1 = glm::clamp(glm::floor((b - f.origin) / sub), glm::dvec2(0), glm::dvec2(w - 1, h - 1));
        for (size_t y = size_t(g0.y); y <= size_t(g1.y); ++y)
            for (size_t x = size_t(g0.x); x <= size_t(g1.x); ++x) {
                glm::dvec2 centre = f.origin + sub * (glm::dvec2(x, y) + 0.5);
                if (segmentDistance(centre, endPoint(p, 0), endPoint(p, 1)) <= pad) d[y * w + x] = 0;
            }
    }
    std::vector<double> line;
    for (size_t y = 0; y < h; ++y) {
        line.assign(d.begin() + long(y * w), d.begin() + long((y + 1) * w));
        distanceTransform1D(line);
        std::copy(line.begin(), line.end(), d.begin() + long(y * w));
    }
    line.resize(h);
    for (size_t x = 0; x < w; ++x) {
        for (size_t y = 0; y < h; ++y) line[y] = d[y * w + x];
        distanceTransform1D(line);
        for (size_t y = 0; y < h; ++y) d[y * w + x] = line[y];
    }
    std::vector<double> out(size_t(f.columns) * f.rows, 1e300);
    for (size_t y = 0; y < h; ++y)
        for (size_t x = 0; x < w; ++x) {
            double& c = out[(y / kSub) * f.columns + x / kSub];
            c = std::min(c, std::max(0.0, std::sqrt(d[y * w + x]) * sub - 1.4143 * sub));
        }
    return out;
}

Grid buildLevel(const FillGrid& fg, const std::vector<std::vector<uint32_t>>& regionPieces,
                const std::vector<Bands>& bands, const std::vector<FillRule>& rules, glm::dvec2 lo, glm::dvec2 hi,
                double margin, double cell, bool withClearance, FillGridStats& stats) {
    // The finest level reaches as far as its clearance words can say.
    const double reach = withClearance ? double(gpu::kFillClearanceMax) * double(gpu::kFillClearanceStep) : margin;
    const Frame f = frameFor(lo - (reach - margin), hi + (reach - margin), margin, cell);
    Grid g;
    g.cellSize = f.cell;
    g.filterMargin = margin;
    g.origin = f.origin;
    g.columns = f.columns;
    g.rows = f.rows;
    auto cellRange = [&](glm::dvec2 a, glm::dvec2 b, glm::uvec2& c0, glm::uvec2& c1) {
        glm::dvec2 g0 = glm::floor((a - f.origin) / f.cell), g1 = glm::floor((b - f.origin) / f.cell);
        g0 = glm::clamp(g0, glm::dvec2(0), glm::dvec2(f.columns - 1, f.rows - 1));
        g1 = glm::clamp(g1, glm::dvec2(0), glm::dvec2(f.columns - 1, f.rows - 1));
        c0 = glm::uvec2(g0), c1 = glm::uvec2(g1);
    };
    std::vector<Entry> entries;
    for (uint32_t i = 0; i < fg.gpuPieces.size(); ++i) {
        const gpu::FillPiece& p = fg.gpuPieces[i];
        double pad = bulgeOf(p) + margin;
        glm::dvec2 a = glm::min(endPoint(p, 0), endPoint(p, 1)) - pad, b = glm::max(endPoint(p, 0), endPoint(p, 1)) + pad;
        glm::uvec2 c0, c1;
        cellRange(a, b, c0, c1);
        // The cells within reach of the piece's lens (within its bulge of the chord), not
        // every cell of its box: a long diagonal edge's box holds a whole apron.
        const double within = pad + 0.7072 * f.cell;
        for (uint32_t y = c0.y; y <= c1.y; ++y)
            for (uint32_t x = c0.x; x <= c1.x; ++x) {
                glm::dvec2 centre = f.origin + f.cell * (glm::dvec2(x, y) + 0.5);
                if (segmentDistance(centre, endPoint(p, 0), endPoint(p, 1)) > within) continue;
                entries.push_back({uint64_t(gpu::tm_cellKey(x, y)) << 32 | uint64_t(p.region + 1) << 1 | 1u, i});
            }
    }
    std::sort(entries.begin(), entries.end());
    stats.pieceEntries += entries.size();
    // Headers of the cells with pieces, and per region the cells that have them.
    std::vector<std::vector<uint32_t>> occupied(regionPieces.size());
    const size_t pieceEntries = entries.size();
    for (size_t i = 0; i < pieceEntries;) {
        size_t j = i;
        while (j < pieceEntries && entries[j].order == entries[i].order) ++j;
        uint32_t key = uint32_t(entries[i].order >> 32), region = (uint32_t(entries[i].order >> 1) & 0x7FFFFFFFu) - 1;
        glm::dvec2 corner = f.origin + f.cell * glm::dvec2(key & 0xFFFFu, key >> 16);
        uint32_t best = 0;
        double bestClearance = -1;
        for (uint32_t k = 0; k < 4 && bestClearance < kClearance; ++k) {
            glm::dvec2 c = corner + f.cell * glm::dvec2(gpu::tm_fillPoint(k));
            double clearance = 1e300;
            for (size_t e = i; e < j; ++e) {
                const gpu::FillPiece& p = fg.gpuPieces[entries[e].word];
                clearance = std::min(clearance, segmentDistance(c, endPoint(p, 0), endPoint(p, 1)));
            }
            if (clearance > bestClearance) bestClearance = clearance, best = k;
        }
        if (bestClearance < kClearance) ++stats.crowdedPoints;
        glm::dvec2 c = corner + f.cell * glm::dvec2(gpu::tm_fillPoint(best));
        int w = chordWinding(fg.gpuPieces, bands[region].at(c.y), c);
        entries.push_back({entries[i].order & ~uint64_t(1), headerWord(region, w, best)});
        occupied[region].push_back(key);
        ++stats.headers;
        i = j;
    }
    // Inside cells: along each row, the cells between two with pieces share one winding
    // (no chord crosses between their centres), found once per run.
    for (uint32_t r = 0; r < regionPieces.size(); ++r) {
        if (regionPieces[r].empty()) continue;
        glm::dvec2 a(1e300), b(-1e300);
        for (uint32_t i : regionPieces[r])
            for (int e = 0; e < 2; ++e) a = glm::min(a, endPoint(fg.gpuPieces[i], e)), b = glm::max(b, endPoint(fg.gpuPieces[i], e));
        glm::uvec2 c0, c1;
        cellRange(a, b, c0, c1);
        const std::vector<uint32_t>& taken = occupied[r];
        size_t next = 0;
        for (uint32_t y = c0.y; y <= c1.y; ++y) {
            bool runKnown = false, runInside = false;
            int runWinding = 0;
            for (uint32_t x = c0.x; x <= c1.x; ++x) {
                uint32_t key = gpu::tm_cellKey(x, y);
                while (next < taken.size() && taken[next] < key) ++next;
                if (next < taken.size() && taken[next] == key) {
                    runKnown = false;
                    continue;
                }
                if (!runKnown) {
                    glm::dvec2 c = f.origin + f.cell * (glm::dvec2(x, y) + glm::dvec2(gpu::tm_fillPoint(0)));
                    runWinding = chordWinding(fg.gpuPieces, bands[r].at(c.y), c);
                    runInside = windingInside(runWinding, rules[r]);
                    runKnown = true;
                }
                if (!runInside) continue;
                entries.push_back({uint64_t(key) << 32 | uint64_t(r + 1) << 1, headerWord(r, runWinding, 0)});
                ++stats.headers;
                ++stats.insideCells;
            }
        }
    }
    if (withClearance) {
        std::vector<double> c = cellClearance(fg, f);
        for (uint32_t y = 0; y < f.rows; ++y)
            for (uint32_t x = 0; x < f.columns; ++x) {
                double steps = std::floor(c[size_t(y) * f.columns + x] / double(gpu::kFillClearanceStep));
                uint32_t q = uint32_t(std::clamp(steps, 0.0, double(gpu::kFillClearanceMax)));
                // Before every region's entries: order 0, the regions' count from 1.
                entries.push_back({uint64_t(gpu::tm_cellKey(x, y)) << 32,
                                   gpu::kFillHeader | gpu::kFillClearanceRegion | q << gpu::kFillClearanceShift});
            }
    }
    std::sort(entries.begin(), entries.end());
    std::vector<uint64_t> words;
    words.reserve(entries.size());
    for (const Entry& e : entries) words.push_back((e.order >> 32) << 32 | e.word);
    fillSortedCells(g, words);
    return g;
}

double signedArea(const std::vector<glm::dvec2>& pts) {
    double a = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
        glm::dvec2 p = pts[i], q = pts[(i + 1) % pts.size()];
        a += p.x * q.y - p.y * q.x;
    }
    return 0.5 * a;
}

bool insidePolygon(const std::vector<glm::dvec2>& pts, glm::dvec2 p) {
    bool in = false;
    for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++)
        if ((pts[i].y > p.y) != (pts[j].y > p.y) &&
            p.x < pts[j].x + (p.y - pts[j].y) * (pts[i].x - pts[j].x) / (pts[i].y - pts[j].y))
            in = !in;
    return in;
}

// An even-odd region's rings turned so that the winding number is 0 or 1 everywhere (for
// rings that do not cross): counter-clockwise where a ring lies inside an even number of
// the others, clockwise where odd. The pass's footprint area is linear in the winding,
// so it is exact only then; even-odd does not care which way a ring runs.
std::vector<Ring> orientedRings(const Region& region) {
    std::vector<Ring> rings = region.rings;
    if (region.rule != FillRule::EvenOdd) return rings;
    for (size_t i = 0; i < rings.size(); ++i) {
        int depth = 0;
        for (size_t j = 0; j < rings.size(); ++j)
            if (j != i && !rings[i].points.empty() && rings[j].points.size() >= 3)
                depth += insidePolygon(rings[j].points, rings[i].points.front()) ? 1 : 0;
        bool wantCounterClockwise = depth % 2 == 0;
        if ((signedArea(rings[i].points) > 0) != wantCounterClockwise) {
            std::reverse(rings[i].points.begin(), rings[i].points.end());
            std::reverse(rings[i].normals.begin(), rings[i].normals.end());
            // Run backwards, a point is left along what it was arrived at by, reversed.
            std::vector<glm::dvec2> leaving(rings[i].arriving.rbegin(), rings[i].arriving.rend());
            std::vector<glm::dvec2> arriving(rings[i].leaving.rbegin(), rings[i].leaving.rend());
            for (glm::dvec2& t : leaving) t = -t;
            for (glm::dvec2& t : arriving) t = -t;
            rings[i].leaving = std::move(leaving);
            rings[i].arriving = std::move(arriving);
        }
    }
    return rings;
}

} // namespace

int chordWinding(const std::vector<gpu::FillPiece>& pieces, const std::vector<uint32_t>& ids, glm::dvec2 p) {
    int w = 0;
    for (uint32_t i : ids) {
        glm::dvec2 a = endPoint(pieces[i], 0), b = endPoint(pieces[i], 1);
        if ((a.y > p.y) == (b.y > p.y)) continue;
        double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (x > p.x) w += b.y > a.y ? 1 : -1;
    }
    return w;
}

FillGrid buildFillGrid(const Scene& scene, glm::dvec2 localOrigin, double margin, uint32_t tableBase,
                       uint32_t listBase) {
    FillGrid fg;
    if (scene.regions.size() > gpu::kFillRegionMask)
        throw InputError(scene.source + ": more than " + std::to_string(gpu::kFillRegionMask) + " filled regions");
    std::vector<std::vector<uint32_t>> regionPieces(scene.regions.size());
    std::vector<FillRule> rules;
    for (uint32_t r = 0; r < scene.regions.size(); ++r) {
        const Region& region = scene.regions[r];
        rules.push_back(region.rule);
        fg.gpuRegions.push_back({region.color, region.rule == FillRule::NonZero ? gpu::kFillNonZero : gpu::kFillEvenOdd, 0, 0, 0});
        for (const Ring& ring : orientedRings(region))
            for (CurveSegment s : ringSegments(ring)) {
                s.marking = r;
                regionPieces[r].push_back(uint32_t(fg.pieces.size()));
                fg.pieces.push_back(s);
                gpu::FillPiece g{};
                g.p1 = glm::vec2(s.p1 - localOrigin);
                g.p2 = glm::vec2(s.p2 - localOrigin);
                g.halfTan1 = float(s.s1 / (1 + s.c1)), g.halfTan2 = float(s.s2 / (1 + s.c2)); // c > 0 (end angles <= 80 deg)
                g.region = r;
                fg.gpuPieces.push_back(g);
            }
    }
    fg.stats.pieces = fg.pieces.size();
    if (fg.pieces.empty()) return fg;
    glm::dvec2 lo(1e300), hi(-1e300); // scene-local
    for (const gpu::FillPiece& p : fg.gpuPieces) {
        double b = bulgeOf(p);
        lo = glm::min(lo, glm::min(endPoint(p, 0), endPoint(p, 1)) - b);
        hi = glm::max(hi, glm::max(endPoint(p, 0), endPoint(p, 1)) + b);
    }
    fg.lo = lo + localOrigin, fg.hi = hi + localOrigin;
    std::vector<Bands> bands;
    for (const std::vector<uint32_t>& ids : regionPieces) bands.push_back(bandsOf(fg.gpuPieces, ids));
    const double span = glm::length(hi - lo);
    double m = std::max(margin, 0.25);
    for (int k = 0; k < kMaxFillLevels; ++k, m *= 2) {
        fg.levels.push_back(
            buildLevel(fg, regionPieces, bands, rules, lo, hi, m, std::max(kBaseCell, 2 * m), k == 0, fg.stats));
        if (m >= span) break;
    }
    for (const Grid& g : fg.levels) {
        gpu::GridLevel l{};
        l.origin = glm::vec2(g.origin);
        l.cellSize = float(g.cellSize);
        l.margin = float(g.filterMargin);
        l.columns = g.columns;
        l.rows = g.rows;
        l.tableOffset = tableBase + uint32_t(fg.table.size());
        l.hashMask = uint32_t(g.table.size() - 1);
        l.maxProbe = g.maxProbe;
        fg.gpuLevels.push_back(l);
        const uint32_t base = listBase + uint32_t(fg.lists.size());
        for (glm::uvec2 e : g.table) fg.table.push_back(e.x == gpu::kEmptyCellKey ? e : glm::uvec2(e.x, e.y + base));
        fg.lists.insert(fg.lists.end(), g.lists.begin(), g.lists.end());
        fg.longestList = std::max(fg.longestList, g.maxSegmentsPerCell);
    }
    return fg;
}

} // namespace tarmac
