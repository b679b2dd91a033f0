#include "render/screen_tiles.h"

#include <algorithm>
#include <cmath>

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
bool listedMayReach(const PreparedScene& p, const gpu::GridLevel& l, const glm::dvec2 quad[4], glm::dvec2 lo,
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
        // The pre-test's box, widened by the largest reach and the quadrilateral's slack.
        const double widen = double(gpu::kPastEndReach) * s.reach + reach + 1.5 * pad;
        const double x = (s.halfLength + widen) * (1 + 1e-4);
        const double y = (s.halfLength * std::max(std::abs(s.halfTan1), std::abs(s.halfTan2)) + widen) * (1 + 1e-4);
        double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
        for (int k = 0; k < 4; ++k) {
            glm::dvec2 r = quad[k] - mid;
            double px = glm::dot(r, dir), py = glm::dot(r, n);
            xlo = std::min(xlo, px), xhi = std::max(xhi, px), ylo = std::min(ylo, py), yhi = std::max(yhi, py);
        }
        if (!(xlo > x || xhi < -x || ylo > y || yhi < -y)) reached = true;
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

TileKind classifyTile(const PreparedScene& scene, const gpu::FrameUniforms& v, uint32_t x, uint32_t y) {
    const TileOccupancy& occupancy = scene.tileOccupancy;
    const glm::dvec3 eye(v.eye), base(v.rayBase), ax(v.rayDx), ay(v.rayDy);
    if (!(eye.z > 0)) return TileKind::Sky; // every ray misses the ground
    const glm::dvec2 origin(v.viewOrigin);
    const glm::dvec2 f0 = origin + glm::dvec2(x, y) * double(gpu::kScreenTile);
    const glm::dvec2 f1 = origin + glm::min(glm::dvec2(x + 1, y + 1) * double(gpu::kScreenTile), glm::dvec2(v.imageSize));
    glm::dvec3 d[4];
    bool allUp = true, allDown = true;
    double scaleZ = 0; // the largest magnitude of d.z's terms, for its float rounding below
    for (int k = 0; k < 4; ++k) {
        glm::dvec2 f((k & 1) ? f1.x : f0.x, (k & 2) ? f1.y : f0.y);
        d[k] = base + f.x * ax + f.y * ay;
        // Far beyond the float rounding of the pixels' own rays. The sign of d.z is affine
        // over the tile, so one sign at every corner holds inside.
        double tolerance = 1e-4 * (glm::length(base) + std::abs(f.x) * glm::length(ax) + std::abs(f.y) * glm::length(ay));
        allUp = allUp && d[k].z >= tolerance;
        allDown = allDown && d[k].z <= -tolerance;
        scaleZ = std::max(scaleZ, std::abs(base.z) + std::abs(f.x * ax.z) + std::abs(f.y * ay.z));
    }
    if (allUp) return TileKind::Sky;
    if (!allDown) return TileKind::Reached; // the horizon crosses it
    glm::dvec2 lo(1e300), hi(-1e300), nx(0), ny(0), quad[4];
    double range = 0, depth2 = 1e300;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec3& dk = d[k];
        double t = eye.z / -dk.z;
        range = std::max(range, t * glm::length(dk));
        glm::dvec2 p = glm::dvec2(eye) + glm::dvec2(dk) * t;
        quad[k] = p;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        nx = glm::max(nx, glm::abs(glm::dvec2(ax) * dk.z - glm::dvec2(dk) * ax.z));
        ny = glm::max(ny, glm::abs(glm::dvec2(ay) * dk.z - glm::dvec2(dk) * ay.z));
        depth2 = std::min(depth2, dk.z * dk.z);
    }
    // Near the pass's cut-off; below it every ray of the tile hits the ground.
    if (!(range < 0.5 * double(gpu::kMaxRange))) return TileKind::Reached;
    // Every slice's reach, 0.5 (|sx| + |sy|), is at most the pixel's, bounded here; 1%
    // covers the shader's rounding of it.
    const double reach = 1.01 * 0.5 * eye.z * (glm::length(nx) + glm::length(ny)) / depth2 + 1e-6;
    // The pixels' hit points carry the float rounding of their rays: of d.z above all,
    // whose relative error grows as the ray grazes the ground (t = eye.z / -d.z), up to
    // 2^-24 of each term's magnitude, so the point moves by range * rounding / |d.z|.
    const double grazing = range * 8.0 * std::ldexp(scaleZ, -24) / std::sqrt(depth2);
    const double pad = 0.05 + 1e-4 * (range + glm::length(glm::dvec2(eye))) + grazing;
    lo -= pad;
    hi += pad;
    if (!(std::isfinite(reach) && lo.x <= hi.x && lo.y <= hi.y)) return TileKind::Reached;
    // A slice reads the first level whose margin covers its reach (markings.frag's
    // levelFor): those up to the one that covers `reach`.
    const size_t count = std::min({size_t(v.levelCount), occupancy.levels.size(), scene.gpuLevels.size()});
    for (size_t level = 0; level < count; ++level) {
        const gpu::GridLevel& l = scene.gpuLevels[level];
        if (occupiedUnder(l, occupancy.levels[level], lo, hi) && listedMayReach(scene, l, quad, lo, hi, reach, pad))
            return TileKind::Reached;
        if (l.margin >= reach) return TileKind::Ground;
    }
    if (count < v.levelCount) return TileKind::Reached; // a level the CPU does not know
    // Past the coarsest margin a slice reads the coarsest level's whole set, where its
    // footprint meets the scene's box.
    const glm::dvec2 sceneLo(v.sceneLo), sceneHi(v.sceneHi);
    bool meets = occupancy.coarsestListed && lo.x - reach <= sceneHi.x && lo.y - reach <= sceneHi.y &&
                 hi.x + reach >= sceneLo.x && hi.y + reach >= sceneLo.y;
    return meets ? TileKind::Reached : TileKind::Ground;
}

TileCounts listTiles(const PreparedScene& scene, const gpu::FrameUniforms& view, std::span<uint32_t> out) {
    const glm::uvec2 n = tileCounts(view);
    // Reached tiles from the front, the sky's from the back, the ground's between (kept
    // apart from the others until the end).
    std::vector<uint32_t> cut, ground;
    size_t front = 0, back = size_t(n.x) * n.y;
    for (uint32_t y = 0; y < n.y; ++y)
        for (uint32_t x = 0; x < n.x; ++x) {
            uint32_t packed = x | (y << 16);
            bool whole = (x + 1) * gpu::kScreenTile <= view.imageSize.x && (y + 1) * gpu::kScreenTile <= view.imageSize.y;
            switch (classifyTile(scene, view, x, y)) {
            case TileKind::Reached: whole ? void(out[front++] = packed) : cut.push_back(packed); break;
            case TileKind::Ground: ground.push_back(packed); break;
            case TileKind::Sky: out[--back] = packed; break;
            }
        }
    TileCounts counts{uint32_t(front + cut.size()), uint32_t(front), uint32_t(ground.size())};
    std::copy(cut.begin(), cut.end(), out.begin() + front);
    std::copy(ground.begin(), ground.end(), out.begin() + front + cut.size());
    return counts;
}

} // namespace tarmac
