#include "render/screen_tiles.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "marking/segment_math.h"

namespace tarmac {

namespace {

// Up to this many cells of a level under a tile are looked into segment by segment;
// beyond, the level's occupancy alone decides.
constexpr uint64_t kMaxCellsLookedInto = 16;

// Calls f(segment id) for every id the pass can find in cell (column, row) of level
// `level` (markings.frag's cellRange: the hash probe, then every child of a split cell),
// bounded by the buffers as the pass is (a superset of what one point finds). Returns
// false when it cannot tell, and the caller assumes the worst.
template <class F> bool forListed(const PreparedScene& p, const gpu::GridLevel& l, uint32_t column, uint32_t row, F f) {
    const std::vector<glm::uvec2>& table = p.grid.table;
    const std::vector<uint32_t>& lists = p.grid.lists;
    if (l.tableOffset >= table.size() || l.hashMask >= table.size() - l.tableOffset) return true; // the pass finds nothing
    const uint32_t key = gpu::tm_cellKey(column, row);
    uint32_t slot = gpu::tm_cellHash(key) & l.hashMask;
    for (uint32_t probe = 0; probe <= std::min(l.maxProbe, l.hashMask); ++probe) {
        glm::uvec2 e = table[l.tableOffset + slot];
        if (e.x == gpu::kEmptyCellKey) return true;
        if (e.x != key) {
            slot = (slot + 1) & l.hashMask;
            continue;
        }
        auto list = [&](size_t at) {
            if (at >= lists.size() || lists[at] >= gpu::kCellSplit) return true; // the pass reads an empty list
            size_t count = std::min<size_t>(lists[at], lists.size() - at - 1);
            for (size_t i = 0; i < count; ++i) f(lists[at + 1 + i]);
            return true;
        };
        if (e.y >= lists.size()) return true;
        uint32_t head = lists[e.y];
        if (head < gpu::kCellSplit) return list(e.y);
        if ((head & 0xFu) > gpu::kMaxSplitLog2) return true;
        const size_t children = size_t(1) << (2 * (head & 0xFu));
        for (size_t c = 0; c < children; ++c) {
            if (e.y + 1 + c >= lists.size()) return false;
            if (!list(e.y + size_t(lists[e.y + 1 + c]))) return false;
        }
        return true;
    }
    return true;
}

// Can a slice centred in the convex quadrilateral `quad` (scene-local, each point within
// `pad` of it) with a reach of at most `reach` find, in the level's cells under the box
// [lo, hi], a segment its pre-test (markings.frag's addSegment) does not reject?
bool listedMayReach(const PreparedScene& p, const gpu::GridLevel& l, std::span<const glm::dvec2> quad, glm::dvec2 lo,
                    glm::dvec2 hi, double reach, double pad) {
    const CellSpan cells = cellsUnder(l, lo, hi);
    if (!cells.any) return false;
    if (uint64_t(cells.c1 - cells.c0 + 1) * (cells.r1 - cells.r0 + 1) > kMaxCellsLookedInto) return true;
    bool reached = false;
    auto test = [&](uint32_t id) {
        if (reached) return;
        if (id >= p.gpuSegments.size()) return; // the pass skips it
        const gpu::Segment& s = p.gpuSegments[id];
        if (s.marking >= p.gpuMarkings.size()) return;
        const glm::dvec2 mid(s.mid), dir(s.dir), n(-dir.y, dir.x);
        // The pre-test's region, widened by the largest reach and the quadrilateral's slack,
        // against the quadrilateral's box in the segment's frame: its offset bound falls
        // with |x|, so the box's point nearest the chord's middle bounds it.
        const double widen = double(gpu::kPastEndReach) * s.reach + reach + 1.5 * pad;
        double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
        for (const glm::dvec2& q : quad) {
            glm::dvec2 r = q - mid;
            double px = glm::dot(r, dir), py = glm::dot(r, n);
            xlo = std::min(xlo, px), xhi = std::max(xhi, px), ylo = std::min(ylo, py), yhi = std::max(yhi, py);
        }
        const double nearX = xlo <= 0 && xhi >= 0 ? 0 : std::min(std::abs(xlo), std::abs(xhi));
        const double nearY = ylo <= 0 && yhi >= 0 ? 0 : std::min(std::abs(ylo), std::abs(yhi));
        const double bulge = s.halfLength * std::max(std::abs(s.halfTan1), std::abs(s.halfTan2));
        const double slope = 1.01 * double(gpu::tm_chordSlope(s.halfTan1, s.halfTan2));
        const double offset = std::min(bulge, slope * std::max(s.halfLength - nearX + widen, 0.0));
        if (!(nearX <= (s.halfLength + widen) * (1 + 1e-4) && nearY <= (offset + widen) * (1 + 1e-4))) return;
        // A straight dashed segment adds nothing where every point's window along it lies
        // in one gap (the pass's tm_inDashGap, with room for the float rounding of its arc
        // positions): its arc position is its chord's, clamped to the segment.
        if (s.halfTan1 == 0 && s.halfTan2 == 0) {
            const gpu::Marking& m = p.gpuMarkings[s.marking];
            const double length = 2.0 * s.halfLength, start = s.arcStart;
            auto arc = [&](double x) { return start + std::clamp(x, -double(s.halfLength), double(s.halfLength)) + s.halfLength; };
            const double a0 = arc(xlo - 1.5 * pad), a1 = arc(xhi + 1.5 * pad);
            const double rounding = 1e-5 * (std::abs(start) + length);
            const double margin = double(gpu::kDashGapMargin) + 0.01 + rounding;
            if (eval64::tm_inDashGap(0.5 * (a0 + a1), 0.5 * (a1 - a0) + reach, m.dashOn, m.dashOff, start,
                                     start + length, margin))
                return;
        }
        reached = true;
    };
    for (uint32_t row = cells.r0; row <= cells.r1 && !reached; ++row)
        for (uint32_t column = cells.c0; column <= cells.c1 && !reached; ++column)
            if (!forListed(p, l, column, row, test)) return true;
    return reached;
}

glm::uvec2 tileCounts(const gpu::FrameUniforms& v) {
    return (v.imageSize + gpu::kScreenTile - 1u) / gpu::kScreenTile;
}

} // namespace

uint32_t viewTiles(const gpu::FrameUniforms& view) {
    glm::uvec2 n = tileCounts(view);
    return n.x * n.y;
}

namespace {

// A convex piece of a tile, as the rays through its corners (affine in the framebuffer, so
// a piece cut by a level of -d.z stays convex): a rectangle cut by two lines has at most 6.
struct RayPiece {
    glm::dvec3 d[8];
    int count = 0;
};

// The part of `piece` where -d.z >= z (keepAbove) or <= z.
RayPiece clipDepth(const RayPiece& piece, double z, bool keepAbove) {
    RayPiece out;
    auto inside = [&](const glm::dvec3& d) { return keepAbove ? -d.z >= z : -d.z <= z; };
    for (int i = 0; i < piece.count; ++i) {
        const glm::dvec3 &a = piece.d[i], &b = piece.d[(i + 1) % piece.count];
        if (inside(a)) out.d[out.count++] = a;
        if (inside(a) != inside(b)) out.d[out.count++] = a + (b - a) * ((-a.z - z) / (b.z - a.z));
    }
    return out;
}

// The fewest slices a pixel centred in `centres` (every ray of it meeting the ground) is
// cut into, and along which axis (markings.frag: n = ceil(major / max(minor,
// kMinSliceLength)), at most kMaxSlices, along the longer of jx and jy). Each axis is
// eye.z |N| / d.z^2 with N affine over the piece (ray.h), so their ratio is |Nx| / |Ny|:
// bounded by the norms' extremes over the piece (the least from its centroid less the
// largest step to a vertex). Where neither axis is surely the longer, one slice.
struct Slicing {
    double least = 1;    // n is at least this
    bool alongX = false; // the slices cut jx (else jy)
};

// The footprint axes' numerators at ray d (ray.h: j = eye.z N / d.z^2 up to sign), affine
// in d.
struct Numerators {
    glm::dvec2 x, y;
};
Numerators numerators(const gpu::FrameUniforms& v, const glm::dvec3& d) {
    const glm::dvec3 ax(v.rayDx), ay(v.rayDy);
    return {glm::dvec2(ax) * d.z - glm::dvec2(d) * ax.z, glm::dvec2(ay) * d.z - glm::dvec2(d) * ay.z};
}

Slicing leastSlicing(const gpu::FrameUniforms& v, const RayPiece& centres) {
    glm::dvec3 centroid(0);
    double deepest = 0;
    for (int k = 0; k < centres.count; ++k) {
        centroid += centres.d[k] / double(centres.count);
        deepest = std::max(deepest, -centres.d[k].z);
    }
    const Numerators c = numerators(v, centroid);
    double stepX = 0, stepY = 0, mostX = 0, mostY = 0;
    for (int k = 0; k < centres.count; ++k) {
        const Numerators n = numerators(v, centres.d[k]);
        stepX = std::max(stepX, glm::length(n.x - c.x)), stepY = std::max(stepY, glm::length(n.y - c.y));
        mostX = std::max(mostX, glm::length(n.x)), mostY = std::max(mostY, glm::length(n.y));
    }
    const double leastX = glm::length(c.x) - stepX, leastY = glm::length(c.y) - stepY;
    Slicing s;
    double ratio = 0, major = 0;
    if (leastX > mostY) s.alongX = true, ratio = leastX / mostY, major = leastX;
    else if (leastY > mostX) s.alongX = false, ratio = leastY / mostX, major = leastY;
    else return s;
    // Where the minor axis is shorter than kMinSliceLength, n is the major's share of it.
    const double shortestMajor = double(v.eye.z) * major / (deepest * deepest);
    const double n = std::min(ratio, shortestMajor / double(gpu::kMinSliceLength)) * (1 - 1e-3);
    s.least = std::clamp(n, 1.0, double(gpu::kMaxSlices));
    return s;
}

// The ground under a piece of a tile (every ray of it meeting the ground): its corners'
// hits, their box, the footprint numerators' largest magnitudes, the largest range and the
// smallest d.z^2; and the float rounding of the pixels' hit points, with the pad that
// covers it. `scaleZ` is the largest magnitude of d.z's terms.
struct GroundQuad {
    glm::dvec2 points[8], lo{1e300}, hi{-1e300}, nx{0}, ny{0};
    double range = 0, depth2 = 1e300, rounding = 0, pad = 0;
};
GroundQuad groundQuad(const gpu::FrameUniforms& v, const RayPiece& piece, double scaleZ) {
    const glm::dvec3 eye(v.eye);
    GroundQuad q;
    for (int k = 0; k < piece.count; ++k) {
        const glm::dvec3& dk = piece.d[k];
        double t = eye.z / -dk.z;
        q.range = std::max(q.range, t * glm::length(dk));
        glm::dvec2 p = glm::dvec2(eye) + glm::dvec2(dk) * t;
        q.points[k] = p;
        q.lo = glm::min(q.lo, p);
        q.hi = glm::max(q.hi, p);
        const Numerators n = numerators(v, dk);
        q.nx = glm::max(q.nx, glm::abs(n.x));
        q.ny = glm::max(q.ny, glm::abs(n.y));
        q.depth2 = std::min(q.depth2, dk.z * dk.z);
    }
    // The pixels' hit points carry the float rounding of their rays: of d.z above all,
    // whose relative error grows as the ray grazes the ground (t = eye.z / -d.z), up to
    // 2^-24 of each term's magnitude, so the point moves by range * rounding / |d.z|.
    q.rounding = 8.0 * std::ldexp(scaleZ, -24) / std::sqrt(q.depth2);
    q.pad = 0.05 + 1e-4 * (q.range + glm::length(glm::dvec2(eye))) + q.range * q.rounding;
    return q;
}

// Can a slice centred in `piece` (every ray of it meeting the ground) read a segment the
// pass does not reject? `slicing` holds for the pixels whose slices lie in it; `scaleZ` is
// the largest magnitude of d.z's terms (its float rounding).
bool pieceMayReach(const PreparedScene& scene, const gpu::FrameUniforms& v, const RayPiece& piece,
                   const Slicing& slicing, double scaleZ, bool nearHorizon, bool withFills = true) {
    const TileOccupancy& occupancy = scene.tileOccupancy;
    const glm::dvec3 eye(v.eye);
    const GroundQuad q = groundQuad(v, piece, scaleZ);
    const glm::dvec2 *points = q.points, nx = q.nx, ny = q.ny;
    const double range = q.range, depth2 = q.depth2, rounding = q.rounding, pad = q.pad;
    glm::dvec2 lo = q.lo, hi = q.hi;
    // Every slice's reach, 0.5 (|sx| + |sy|), with its cut axis divided by its count,
    // bounded here from its own axes' largest; 1% covers the shader's rounding of it. Near
    // the horizon, a slice reaching farther than half its range reads nothing
    // (markings.frag), so that bounds the reach of those that read.
    const double cutX = slicing.alongX ? slicing.least : 1.0, cutY = slicing.alongX ? 1.0 : slicing.least;
    const double axes = glm::length(nx) / cutX + glm::length(ny) / cutY;
    double reach = 1.01 * 0.5 * eye.z * axes / depth2;
    if (nearHorizon) reach = std::min(reach, 0.5 * range * (1.01 + rounding));
    reach += 1e-6;
    lo -= pad;
    hi += pad;
    if (!(std::isfinite(reach) && lo.x <= hi.x && lo.y <= hi.y)) return true;
    // A filled region paints where a fill level the tile's pixels read lists it, in the
    // cell of a slice's point or of the pixel's: the slices' outlines and the pixel's own
    // reach (twice its parallelogram's) pick levels up to the first whose margin covers
    // twice the reach.
    if (withFills && occupancy.fillLo.x <= occupancy.fillHi.x && lo.x - 2 * reach <= occupancy.fillHi.x &&
        lo.y - 2 * reach <= occupancy.fillHi.y && hi.x + 2 * reach >= occupancy.fillLo.x &&
        hi.y + 2 * reach >= occupancy.fillLo.y) {
        const size_t fills = std::min({size_t(v.fillLevelCount), occupancy.fillLevels.size(), scene.fills.gpuLevels.size()});
        if (fills < v.fillLevelCount) return true;
        for (size_t level = 0; level < fills; ++level) {
            if (occupiedUnder(scene.fills.gpuLevels[level], occupancy.fillLevels[level], lo, hi)) return true;
            if (scene.fills.gpuLevels[level].margin >= 2 * reach * double(gpu::kMaxSlices)) break;
        }
    }
    // A slice reads the first level whose margin covers its reach (markings.frag's
    // levelFor): those up to the one that covers `reach`.
    const size_t count = std::min({size_t(v.levelCount), occupancy.levels.size(), scene.gpuLevels.size()});
    for (size_t level = 0; level < count; ++level) {
        const gpu::GridLevel& l = scene.gpuLevels[level];
        if (occupiedUnder(l, occupancy.levels[level], lo, hi) &&
            listedMayReach(scene, l, std::span(points, piece.count), lo, hi, reach, pad))
            return true;
        if (l.margin >= reach) return false;
    }
    if (count < v.levelCount) return true; // a level the CPU does not know
    // Past the coarsest margin a slice reads the coarsest level's whole set, where its
    // footprint meets the scene's box.
    const glm::dvec2 sceneLo(v.sceneLo), sceneHi(v.sceneHi);
    return occupancy.coarsestListed && lo.x - reach <= sceneHi.x && lo.y - reach <= sceneHi.y &&
           hi.x + reach >= sceneLo.x && hi.y + reach >= sceneLo.y;
}

// The list the pass finds for cell (column, row) of a fill level (markings.frag's
// cellRangeIn): its count word's offset in the GPU's lists, kNoList for an empty cell, or
// kUnknownList where the CPU cannot tell (a split cell, a list past the buffers).
constexpr uint32_t kNoList = 0xFFFFFFFFu, kUnknownList = 0xFFFFFFFEu;
uint32_t fillListAt(const PreparedScene& p, const gpu::GridLevel& l, uint32_t column, uint32_t row) {
    const std::vector<glm::uvec2>& table = p.fills.table;
    const size_t tableBase = p.grid.table.size();
    if (l.tableOffset < tableBase || l.tableOffset - tableBase >= table.size() ||
        l.hashMask >= table.size() - (l.tableOffset - tableBase))
        return kUnknownList;
    const uint32_t key = gpu::tm_cellKey(column, row);
    uint32_t slot = gpu::tm_cellHash(key) & l.hashMask;
    for (uint32_t probe = 0; probe <= std::min(l.maxProbe, l.hashMask); ++probe) {
        const glm::uvec2 e = table[l.tableOffset - tableBase + slot];
        if (e.x == key) return e.y;
        if (e.x == gpu::kEmptyCellKey) return kNoList;
        slot = (slot + 1) & l.hashMask;
    }
    return kNoList;
}

// Whether every pixel of a tile (its corners' rays `piece`, every one meeting the ground)
// finds the filled regions whole, as markings.frag's fillsWhole says: its far half-pixel
// edge lies within twice its range (-d.z at least the larger ray step's z, with room for
// rounding), so the pass asks, and in each fill level fillsWhole can read (the finest, for
// its clearance word, and those up to the first whose margin holds the largest pixel
// reach) every piece listed in a cell under the tile is farther from all of it than that
// reach, so its test rejects none. Then the fills-only variant paints what the whole pass
// does there, by the same code.
constexpr uint64_t kMaxFillCellsLookedInto = 64;
bool fillsWholeAllOver(const PreparedScene& scene, const gpu::FrameUniforms& v, const RayPiece& piece, double scaleZ) {
    const glm::dvec3 eye(v.eye), ax(v.rayDx), ay(v.rayDy);
    const double step = std::max(std::abs(ax.z), std::abs(ay.z));
    for (int k = 0; k < piece.count; ++k)
        if (!(-piece.d[k].z >= 1.1 * step + 8.0 * std::ldexp(scaleZ, -24))) return false;
    const GroundQuad q = groundQuad(v, piece, scaleZ);
    const glm::dvec2 lo = q.lo, hi = q.hi, *points = q.points;
    const double pad = q.pad;
    // As pieceMayReach bounds a slice's reach: here the pixel's, |jx| + |jy|.
    const double reach = 1.01 * eye.z * (glm::length(q.nx) + glm::length(q.ny)) / q.depth2 + 1e-6;
    const std::vector<gpu::GridLevel>& levels = scene.fills.gpuLevels;
    if (!std::isfinite(reach) || levels.size() < v.fillLevelCount) return false;
    const std::vector<uint32_t>& lists = scene.fills.lists;
    const std::vector<gpu::FillPiece>& pieces = scene.fills.gpuPieces;
    const size_t listBase = scene.grid.lists.size();
    // Is every point of the tile's ground outside the piece's box widened by the reach?
    auto farFrom = [&](const gpu::FillPiece& fp) {
        const glm::dvec2 p1(fp.p1), p2(fp.p2), chord = p2 - p1;
        const double halfLength = 0.5 * glm::length(chord);
        if (!(halfLength > 0)) return true; // the pass skips it
        const glm::dvec2 dir = chord / (2 * halfLength), n(-dir.y, dir.x), mid = 0.5 * (p1 + p2);
        const double bulge = halfLength * std::max(std::abs(double(fp.halfTan1)), std::abs(double(fp.halfTan2)));
        double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
        for (int k = 0; k < piece.count; ++k) {
            const glm::dvec2 r = points[k] - mid;
            const double x = glm::dot(r, dir), y = glm::dot(r, n);
            xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
        }
        const double nearX = xlo <= 0 && xhi >= 0 ? 0 : std::min(std::abs(xlo), std::abs(xhi));
        const double nearY = ylo <= 0 && yhi >= 0 ? 0 : std::min(std::abs(ylo), std::abs(yhi));
        return nearX > (halfLength + reach) * (1 + 1e-4) + pad || nearY > (bulge + reach) * (1 + 1e-4) + pad;
    };
    for (size_t level = 0;; ++level) {
        if (level >= v.fillLevelCount) return false; // no level's margin holds the reach: the slices run
        const gpu::GridLevel& l = levels[level];
        const glm::dvec2 origin(l.origin);
        const glm::dvec2 g0 = (lo - pad - origin) / double(l.cellSize), g1 = (hi + pad - origin) / double(l.cellSize);
        // Outside the level's cells its answer is another (level 0: its clearance's bound).
        if (!(g0.x >= 0 && g0.y >= 0 && g1.x < double(l.columns) && g1.y < double(l.rows))) return false;
        const uint32_t c0 = uint32_t(g0.x), c1 = uint32_t(g1.x), r0 = uint32_t(g0.y), r1 = uint32_t(g1.y);
        if (uint64_t(c1 - c0 + 1) * (r1 - r0 + 1) > kMaxFillCellsLookedInto) return false;
        for (uint32_t row = r0; row <= r1; ++row)
            for (uint32_t column = c0; column <= c1; ++column) {
                const uint32_t at = fillListAt(scene, l, column, row);
                if (at == kUnknownList) return false;
                if (at == kNoList) continue;
                if (at < listBase || at - listBase >= lists.size()) return false;
                const size_t i = at - listBase;
                const uint32_t count = lists[i];
                if (count >= gpu::kCellSplit || count >= lists.size() - i) return false;
                for (uint32_t w = 0; w < count; ++w) {
                    const uint32_t word = lists[i + 1 + w];
                    if ((word & gpu::kFillHeader) != 0 || word >= pieces.size()) continue;
                    if (!farFrom(pieces[word])) return false;
                }
            }
        if (double(l.margin) >= reach) return true;
    }
}

// The farthest point from the eye's foot that a slice's pre-test can accept with no reach
// (TileOccupancy::inkLo, inkHi), or a negative number when none can.
double farthestInk(const PreparedScene& scene, const gpu::FrameUniforms& v) {
    const TileOccupancy& o = scene.tileOccupancy;
    if (!(o.inkLo.x <= o.inkHi.x && o.inkLo.y <= o.inkHi.y)) return -1;
    const glm::dvec2 eye(v.eye);
    return glm::length(glm::max(glm::abs(o.inkLo - eye), glm::abs(o.inkHi - eye)));
}

} // namespace

TileKind classifyTile(const PreparedScene& scene, const gpu::FrameUniforms& v, uint32_t x, uint32_t y) {
    const glm::dvec3 eye(v.eye), base(v.rayBase), ax(v.rayDx), ay(v.rayDy);
    if (!(eye.z > 0)) return TileKind::Sky; // every ray misses the ground
    const glm::dvec2 origin(v.viewOrigin);
    const glm::dvec2 f0 = origin + glm::dvec2(x, y) * double(gpu::kScreenTile);
    const glm::dvec2 f1 = origin + glm::min(glm::dvec2(x + 1, y + 1) * double(gpu::kScreenTile), glm::dvec2(v.imageSize));
    RayPiece tile;
    tile.count = 4;
    bool allUp = true, allDown = true;
    double scaleZ = 0, range = 0; // the largest magnitude of d.z's terms, for its float rounding
    for (int k = 0; k < 4; ++k) {
        // Around the rectangle, so the pieces cut from it are polygons in order.
        glm::dvec2 f(k == 1 || k == 2 ? f1.x : f0.x, k >= 2 ? f1.y : f0.y);
        const glm::dvec3 d = base + f.x * ax + f.y * ay;
        tile.d[k] = d;
        // Far beyond the float rounding of the pixels' own rays. The sign of d.z is affine
        // over the tile, so one sign at every corner holds inside.
        double tolerance = 1e-4 * (glm::length(base) + std::abs(f.x) * glm::length(ax) + std::abs(f.y) * glm::length(ay));
        allUp = allUp && d.z >= tolerance;
        allDown = allDown && d.z <= -tolerance;
        scaleZ = std::max(scaleZ, std::abs(base.z) + std::abs(f.x * ax.z) + std::abs(f.y * ay.z));
        if (d.z < 0) range = std::max(range, eye.z / -d.z * glm::length(d));
    }
    if (allUp) return TileKind::Sky;
    // Every ray of the tile meets the ground well inside the pass's cut-off (the range is
    // quasi-convex over the tile: largest at a corner).
    // The bound on the slices' count tightens the reach, at a cost: only where the pixel's
    // own reach leaves the tile unproven (a smaller reach proves a superset).
    // Where no marking reaches it but a region may, the fills-only variant paints it where
    // every pixel is proven to find the regions whole.
    if (allDown && range < 0.5 * double(gpu::kMaxRange)) {
        const Slicing least = leastSlicing(v, tile);
        if (pieceMayReach(scene, v, tile, Slicing{}, scaleZ, false, false) &&
            pieceMayReach(scene, v, tile, least, scaleZ, false, false))
            return v.fillLevelCount > 0 && fillsWholeAllOver(scene, v, tile, scaleZ) ? TileKind::ReachedFillsWhole
                                                                                    : TileKind::Reached;
        if (!pieceMayReach(scene, v, tile, Slicing{}, scaleZ, false) || !pieceMayReach(scene, v, tile, least, scaleZ, false))
            return TileKind::Ground;
        return fillsWholeAllOver(scene, v, tile, scaleZ) ? TileKind::Filled : TileKind::Reached;
    }
    // The horizon crosses the tile (or the cut-off is near). A slice that reads keeps its
    // reach r within half its range (markings.frag), and its point lies nearly its range
    // rho from the eye's foot; its pre-test accepts only points within r sqrt 2 of the ink's
    // box, so it reads nothing once 0.99 rho - 0.71 rho exceeds the farthest ink, surely
    // once rho > 4 times it. Nothing is left to prove where -d.z is below `keep`: half of
    // that level for float rounding (rho = eye.z |d| / -d.z, and |d| is at least its
    // centre's length less the half-diagonal's).
    const double ink = farthestInk(scene, v);
    if (ink < 0) return TileKind::Horizon; // no segment passes a pre-test anywhere
    const glm::dvec2 half = 0.5 * (f1 - f0);
    const double shortest = glm::length(base + (f0.x + half.x) * ax + (f0.y + half.y) * ay) -
                            half.x * glm::length(ax) - half.y * glm::length(ay);
    const double keep = 0.5 * eye.z * shortest / (4.0 * ink + 1.0) - 8.0 * std::ldexp(scaleZ, -24);
    // Where -d.z is that small, a ray is well within kHorizonSine of level (the pass's
    // rule applies, and the 0.99 above holds).
    const double horizon = 0.5 * double(gpu::kHorizonSine) * shortest;
    if (!(shortest > 0 && keep > 0 && keep < horizon)) return TileKind::Reached;
    RayPiece near = clipDepth(tile, keep, true);
    if (near.count == 0) return TileKind::Horizon;
    // In bands of -d.z halving towards the horizon, each with its own bound on the reach.
    double top = 0;
    for (int k = 0; k < near.count; ++k) top = std::max(top, -near.d[k].z);
    // A pixel's slices lie within half a pixel of its centre along one axis, where -d.z
    // changes by at most `step`: the centres of the pixels cut into a band lie in it,
    // widened by that (and meet the ground: the others have no slices).
    const double step = 0.5 * (std::abs(ax.z) + std::abs(ay.z));
    const RayPiece below = clipDepth(tile, 0.0, true);
    for (double upper = top; upper > keep; upper *= 0.5) {
        const double lower = std::max(keep, 0.5 * upper);
        const RayPiece band = clipDepth(clipDepth(near, lower, true), upper, false);
        if (band.count == 0) continue;
        const bool nearHorizon = upper <= horizon;
        if (!pieceMayReach(scene, v, band, Slicing{}, scaleZ, nearHorizon)) continue;
        const RayPiece centres = clipDepth(clipDepth(below, lower - step, true), upper + step, false);
        if (pieceMayReach(scene, v, band, leastSlicing(v, centres), scaleZ, nearHorizon)) return TileKind::Reached;
    }
    return TileKind::Horizon;
}

namespace {

// Appends the rectangles covering the tiles of `kind` in `kinds` (rows of n.x): runs along
// each row, a run extended down while the next row has the same run.
uint32_t appendRects(const std::vector<TileKind>& kinds, glm::uvec2 n, TileKind kind, std::vector<uint32_t>& out) {
    struct Open {
        uint32_t x0, x1, y0, at; // `at`: its second word in `out`
    };
    std::vector<Open> open, next;
    uint32_t rects = 0;
    for (uint32_t y = 0; y < n.y; ++y) {
        next.clear();
        size_t o = 0; // open runs are in x order, as this row's are found
        for (uint32_t x = 0; x < n.x;) {
            if (kinds[size_t(y) * n.x + x] != kind) {
                ++x;
                continue;
            }
            uint32_t x1 = x;
            while (x1 < n.x && kinds[size_t(y) * n.x + x1] == kind) ++x1;
            while (o < open.size() && open[o].x0 < x) ++o;
            if (o < open.size() && open[o].x0 == x && open[o].x1 == x1) {
                out[open[o].at] = x1 | ((y + 1) << 16); // one row longer
                next.push_back(open[o]);
            } else {
                out.push_back(x | (y << 16));
                out.push_back(x1 | ((y + 1) << 16));
                next.push_back({x, x1, y, uint32_t(out.size() - 1)});
                ++rects;
            }
            x = x1;
        }
        std::swap(open, next);
    }
    return rects;
}

} // namespace

TileCounts listTiles(const PreparedScene& scene, const gpu::FrameUniforms& view, std::vector<uint32_t>& out) {
    const glm::uvec2 n = tileCounts(view);
    std::vector<TileKind> kinds(size_t(n.x) * n.y);
    std::vector<uint32_t> cut, fillsWhole, fillsWholeCut;
    TileCounts counts;
    out.clear();
    for (uint32_t y = 0; y < n.y; ++y)
        for (uint32_t x = 0; x < n.x; ++x) {
            const TileKind kind = kinds[size_t(y) * n.x + x] = classifyTile(scene, view, x, y);
            counts.filledTiles += kind == TileKind::Filled;
            if (kind != TileKind::Reached && kind != TileKind::ReachedFillsWhole) continue;
            uint32_t packed = x | (y << 16);
            bool whole = (x + 1) * gpu::kScreenTile <= view.imageSize.x && (y + 1) * gpu::kScreenTile <= view.imageSize.y;
            if (kind == TileKind::Reached) whole ? out.push_back(packed) : cut.push_back(packed);
            else whole ? fillsWhole.push_back(packed) : fillsWholeCut.push_back(packed);
        }
    counts.reachedWhole = uint32_t(out.size());
    out.insert(out.end(), cut.begin(), cut.end());
    counts.reachedAny = uint32_t(out.size());
    counts.fillsWholeWhole = uint32_t(fillsWhole.size());
    out.insert(out.end(), fillsWhole.begin(), fillsWhole.end());
    out.insert(out.end(), fillsWholeCut.begin(), fillsWholeCut.end());
    counts.reached = uint32_t(out.size());
    counts.groundRects = appendRects(kinds, n, TileKind::Ground, out);
    counts.horizonRects = appendRects(kinds, n, TileKind::Horizon, out);
    counts.skyRects = appendRects(kinds, n, TileKind::Sky, out);
    counts.filledRects = appendRects(kinds, n, TileKind::Filled, out);
    return counts;
}

} // namespace tarmac
