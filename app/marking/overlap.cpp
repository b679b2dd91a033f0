#include "marking/overlap.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <unordered_map>

#include "marking/parallel.h"
#include "marking/segment_math.h"
#include "marking/stand_ins.h"

namespace tarmac {

namespace {

// Candidates are found through a uniform grid of this cell size (metres).
constexpr double kBinSize = 8.0;
// The smallest square, per half width of the thinnest stroke involved.
constexpr double kLeafPerHalfWidth = 1.0;
// Strokes whose slab is longer or wider than this (metres) are left out of the shares, and
// so is a segment needing more than kMostSquares first squares along it.
constexpr double kLongestStroke = 20000.0;
constexpr size_t kMostSquares = size_t(1) << 20;
// Coverages of a smallest square this close (or this close to complements) are an edge
// both strokes share.
constexpr double kSharedEdge = 1e-3;
// A coverage this close to 1 is a square wholly inside.
constexpr double kWhole = 1 - 1e-9;

// The curve's largest distance from its chord: its support arcs' larger sagitta.
double bulgeOf(const CurveSegment& s) {
    return s.halfLength * std::max(std::abs(s.s1 / (1 + s.c1)), std::abs(s.s2 / (1 + s.c2)));
}

// A rectangle in a segment's chord frame holding everything its stroke can cover: far
// tighter than the world box of a long diagonal segment.
struct Slab {
    glm::dvec2 centre, dir, half; // half extents along dir and its left normal
};

Slab strokeSlab(const CurveSegment& s) {
    double pad = gpu::kPastEndReach * s.reach;
    return {s.mid, s.dir, {s.halfLength + pad, bulgeOf(s) + pad}};
}

// Whether two rectangles meet: by the separating axes, each one's two edge directions.
bool overlaps(const Slab& a, const Slab& b) {
    glm::dvec2 d = b.centre - a.centre;
    for (const Slab* r : {&a, &b}) {
        glm::dvec2 axes[2] = {r->dir, {-r->dir.y, r->dir.x}};
        for (glm::dvec2 axis : axes) {
            auto radius = [&](const Slab& q) {
                glm::dvec2 qn{-q.dir.y, q.dir.x};
                return q.half.x * std::abs(glm::dot(q.dir, axis)) + q.half.y * std::abs(glm::dot(qn, axis));
            };
            if (std::abs(glm::dot(d, axis)) > radius(a) + radius(b)) return false;
        }
    }
    return true;
}

// A marking hides what lies under it unless it is a core on its rim: the rim hides.
bool hides(const Marking& m) { return m.rim.w <= 0 && m.color.w > 0; }

// The fraction of the square (centre c, edges u and v in the world) the segment covers.
double squareCoverage(const CurveSegment& s, const Marking& m, glm::dvec2 c, glm::dvec2 u, glm::dvec2 v) {
    eval64::TM_Shape d{s.halfLength, s.c1, s.s1, s.c2, s.s2};
    eval64::TM_Style st{s.halfWidth, uint32_t(std::max(m.lines, 1)), m.spacing, m.dashOn, m.dashOff,
                        s.arcStart, s.joinTurn1, s.joinTurn2};
    glm::dvec2 n{-s.dir.y, s.dir.x};
    glm::dvec2 fx{glm::dot(u, s.dir), glm::dot(u, n)}, fy{glm::dot(v, s.dir), glm::dot(v, n)};
    return eval64::tm_segmentCoverage(d, st, s.flags & 0xFu, toChordFrame(s, c), fx, fy);
}

// The bins (keys of kBinSize squares) a slab can reach: those around points along its
// chord, kBinSize / 2 apart.
std::vector<int64_t> binsOf(const Slab& r) {
    std::vector<int64_t> keys;
    const double reach = r.half.y + 0.5 * kBinSize;
    // A stroke longer or wider than any airport's is neither a candidate nor measured.
    if (!(r.half.x <= kLongestStroke && reach <= kLongestStroke)) return keys;
    const int steps = int(std::ceil(2 * r.half.x / (0.5 * kBinSize)));
    for (int k = 0; k <= steps; ++k) {
        glm::dvec2 p = r.centre + (-r.half.x + 2 * r.half.x * k / std::max(steps, 1)) * r.dir;
        glm::i64vec2 lo(glm::floor((p - reach) / kBinSize)), hi(glm::floor((p + reach) / kBinSize));
        for (int64_t y = lo.y; y <= hi.y; ++y)
            for (int64_t x = lo.x; x <= hi.x; ++x) keys.push_back(int64_t(uint64_t(x) << 32 ^ uint64_t(uint32_t(y))));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    return keys;
}

// The area of one segment that later markings hide, weighted by their opacity: over
// squares along its chord, subdivided where an edge crosses them. A square wholly inside
// the segment and wholly inside or outside each later marking is counted exactly, and
// what is whole in a square is whole in its quarters, so the work follows the edges.
struct HiddenArea {
    const Scene& scene;
    const std::vector<CurveSegment>& segs;
    const std::vector<Slab>& slabs;
    const CurveSegment& s;
    const Marking& m;
    glm::dvec2 n{-s.dir.y, s.dir.x};
    double leaf = 0;
    double hidden = 0;

    double opacity(uint32_t marking) const { return scene.markings[marking].color.w; }

    // `from`: the later segments that may partly cover the square, in ascending order;
    // `wholeThrough`: what shows through the markings wholly over it.
    void visit(glm::dvec2 centre, double side, const std::vector<uint32_t>& from, double wholeThrough, bool ownWhole) {
        glm::dvec2 u = side * s.dir, v = side * n;
        const Slab square{centre, s.dir, glm::dvec2(0.5 * side)};
        if (std::none_of(from.begin(), from.end(), [&](uint32_t i) { return overlaps(slabs[i], square); })) return;
        double own = ownWhole ? 1.0 : squareCoverage(s, m, centre, u, v);
        if (own <= 0) return;
        ownWhole = own >= kWhole;
        std::vector<uint32_t> under;
        double through = 1, lastCoverage = 0; // through the partial ones
        size_t partialMarkings = 0;
        for (size_t k = 0; k < from.size();) {
            uint32_t marking = segs[from[k]].marking;
            size_t first = under.size(), end = k;
            double c = 0;
            for (; end < from.size() && segs[from[end]].marking == marking; ++end) {
                uint32_t i = from[end];
                if (!overlaps(slabs[i], square)) continue;
                double ci = squareCoverage(segs[i], scene.markings[marking], centre, u, v);
                if (ci > 0) c += ci, under.push_back(i);
            }
            k = end;
            c = std::min(c, 1.0);
            if (c >= kWhole) {
                wholeThrough *= 1 - opacity(marking);
                under.resize(first);
            } else if (c > 0) {
                through *= 1 - opacity(marking) * c;
                lastCoverage = c;
                ++partialMarkings;
            }
        }
        if (wholeThrough * through >= 1) return;
        if (under.empty()) {
            hidden += own * (1 - wholeThrough) * side * side;
            return;
        }
        // Wholly inside the segment, one later marking's edges cut it exactly.
        if (partialMarkings == 1 && ownWhole) {
            hidden += (1 - wholeThrough * through) * side * side;
            return;
        }
        if (side > 1.5 * leaf) {
            for (glm::dvec2 d : {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(-1, 1), glm::dvec2(1, 1)})
                visit(centre + 0.25 * (d.x * u + d.y * v), 0.5 * side, under, wholeThrough, ownWhole);
            return;
        }
        // A smallest square edges still cross. One partial marking with the segment's own
        // coverage, or its complement, is an edge they share (a line drawn twice, two
        // strokes side by side): the same ground, or none of it.
        if (partialMarkings == 1) {
            double a = opacity(segs[under[0]].marking);
            if (std::abs(lastCoverage - own) < kSharedEdge) {
                hidden += own * (1 - wholeThrough * (1 - a)) * side * side;
                return;
            }
            if (std::abs(lastCoverage + own - 1) < kSharedEdge) {
                hidden += own * (1 - wholeThrough) * side * side;
                return;
            }
        }
        // Else edges that cross in the square, as if independent: a small corner of a
        // crossing.
        hidden += own * (1 - wholeThrough * through) * side * side;
    }

    // Every square along the chord, as wide as the stroke's box.
    double of(const std::vector<uint32_t>& found) {
        double thinnest = s.halfWidth;
        for (uint32_t i : found) thinnest = std::min(thinnest, segs[i].halfWidth);
        leaf = std::max(thinnest / kLeafPerHalfWidth, 1e-4);
        const Slab own = strokeSlab(s);
        const glm::dvec2 half = own.half;
        const double top = leaf * std::exp2(std::ceil(std::log2(std::max(2 * half.y, leaf) / leaf)));
        const glm::dvec2 origin = s.mid - half.x * s.dir - half.y * n;
        // One row of squares (top spans the slab across); each lists the candidates whose
        // rectangle reaches its stretch of the chord, in ascending order.
        const size_t count = size_t(std::ceil(2 * half.x / top));
        if (count > kMostSquares) return 0; // a hair-thin stroke kilometres long: not measured
        std::vector<std::vector<uint32_t>> lists(count);
        for (uint32_t i : found) {
            const Slab& r = slabs[i];
            glm::dvec2 rn{-r.dir.y, r.dir.x};
            double mid = glm::dot(r.centre - origin, s.dir);
            double radius = r.half.x * std::abs(glm::dot(r.dir, s.dir)) + r.half.y * std::abs(glm::dot(rn, s.dir));
            double lo = mid - radius, hi = mid + radius;
            size_t first = size_t(std::clamp(std::floor(lo / top), 0.0, double(count)));
            size_t end = size_t(std::clamp(std::floor(hi / top) + 1, 0.0, double(count)));
            for (size_t k = first; k < end; ++k) lists[k].push_back(i);
        }
        for (size_t k = 0; k < count; ++k)
            if (!lists[k].empty()) visit(origin + (double(k) + 0.5) * top * s.dir + half.y * n, top, lists[k], 1.0, false);
        return hidden;
    }
};

} // namespace

OverlapStats shareOverlaps(const Scene& scene, std::vector<CurveSegment>& segs, unsigned threads) {
    OverlapStats stats;
    std::vector<Slab> slabs(segs.size());
    for (size_t i = 0; i < segs.size(); ++i) slabs[i] = strokeSlab(segs[i]);
    // Candidates through a uniform grid: each segment in the bins its slab crosses
    // (along its chord, not its world box: a long diagonal line's box is mostly empty).
    std::vector<std::vector<int64_t>> keys(segs.size());
    parallelChunks(segs.size(), threadCount(threads), 1024, [&](size_t, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) keys[i] = binsOf(slabs[i]);
    });
    std::unordered_map<int64_t, std::vector<uint32_t>> bins;
    for (uint32_t i = 0; i < segs.size(); ++i)
        if (hides(scene.markings[segs[i].marking]))
            for (int64_t k : keys[i]) bins[k].push_back(i); // only markings that hide are candidates
    // Each segment's later candidates whose slab meets its own, ascending (which keeps
    // each marking's segments together: they partition it).
    // Collection stops once the pairs are over the budget, which the total then is
    // whatever the threads' order.
    std::vector<std::vector<uint32_t>> found(segs.size());
    std::atomic<size_t> pairs{0};
    parallelChunks(segs.size(), threadCount(threads), 1024, [&](size_t, size_t begin, size_t end) {
        for (size_t j = begin; j < end && pairs.load(std::memory_order_relaxed) <= kMaxOverlapPairs; ++j) {
            std::vector<uint32_t>& f = found[j];
            for (int64_t k : keys[j]) {
                auto bin = bins.find(k);
                if (bin == bins.end()) continue;
                for (uint32_t i : bin->second)
                    if (segs[i].marking > segs[j].marking && overlaps(slabs[i], slabs[j])) f.push_back(i);
            }
            std::sort(f.begin(), f.end());
            f.erase(std::unique(f.begin(), f.end()), f.end());
            pairs += f.size();
        }
    });
    stats.measured = pairs <= kMaxOverlapPairs;
    if (!stats.measured) return stats;
    stats.pairs = pairs;
    for (const std::vector<uint32_t>& f : found) stats.segments += !f.empty();
    std::vector<double> share(segs.size(), 1.0);
    parallelChunks(segs.size(), threadCount(threads), 256, [&](size_t, size_t begin, size_t end) {
        for (size_t j = begin; j < end; ++j) {
            if (found[j].empty()) continue;
            const CurveSegment& s = segs[j];
            const Marking& m = scene.markings[s.marking];
            double hidden = HiddenArea{scene, segs, slabs, s, m}.of(found[j]);
            double ink = segmentInk(s, &m);
            if (ink > 0) share[j] = std::clamp(1 - hidden / ink, 0.0, 1.0);
        }
    });
    for (size_t j = 0; j < segs.size(); ++j) segs[j].farShare = share[j];
    return stats;
}

} // namespace tarmac
