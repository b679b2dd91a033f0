#include "render/screen_tiles.h"

#include <algorithm>
#include <cmath>

namespace tarmac {

namespace {

constexpr double kMaxRange = 1.0e7; // ray.h's: farther hits are the horizon

glm::uvec2 tileCounts(const gpu::FrameUniforms& v) {
    return (v.imageSize + gpu::kScreenTile - 1u) / gpu::kScreenTile;
}

} // namespace

uint32_t viewTiles(const gpu::FrameUniforms& view) {
    glm::uvec2 n = tileCounts(view);
    return n.x * n.y;
}

bool tileMayReach(const TileOccupancy& occupancy, const gpu::FrameUniforms& v, uint32_t x, uint32_t y) {
    const glm::dvec3 eye(v.eye), base(v.rayBase), ax(v.rayDx), ay(v.rayDy);
    if (!(eye.z > 0)) return false; // every ray misses the ground: sky or nothing, either way
    const glm::dvec2 origin(v.viewOrigin);
    const glm::dvec2 f0 = origin + glm::dvec2(x, y) * double(gpu::kScreenTile);
    const glm::dvec2 f1 = origin + glm::min(glm::dvec2(x + 1, y + 1) * double(gpu::kScreenTile), glm::dvec2(v.imageSize));
    glm::dvec3 d[4];
    bool allUp = true, allDown = true;
    for (int k = 0; k < 4; ++k) {
        glm::dvec2 f((k & 1) ? f1.x : f0.x, (k & 2) ? f1.y : f0.y);
        d[k] = base + f.x * ax + f.y * ay;
        // Far beyond the float rounding of the pixels' own rays. The sign of d.z is affine
        // over the tile, so one sign at every corner holds inside.
        double tolerance = 1e-4 * (glm::length(base) + std::abs(f.x) * glm::length(ax) + std::abs(f.y) * glm::length(ay));
        allUp = allUp && d[k].z >= tolerance;
        allDown = allDown && d[k].z <= -tolerance;
    }
    if (allUp) return false;   // sky alone
    if (!allDown) return true; // the horizon crosses it
    glm::dvec2 lo(1e300), hi(-1e300), nx(0), ny(0);
    double range = 0, depth2 = 1e300;
    for (const glm::dvec3& dk : d) {
        double t = eye.z / -dk.z;
        range = std::max(range, t * glm::length(dk));
        glm::dvec2 p = glm::dvec2(eye) + glm::dvec2(dk) * t;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        nx = glm::max(nx, glm::abs(glm::dvec2(ax) * dk.z - glm::dvec2(dk) * ax.z));
        ny = glm::max(ny, glm::abs(glm::dvec2(ay) * dk.z - glm::dvec2(dk) * ay.z));
        depth2 = std::min(depth2, dk.z * dk.z);
    }
    if (!(range < 0.5 * kMaxRange)) return true; // near the pass's cut-off
    // Every slice's reach, 0.5 (|sx| + |sy|), is at most the pixel's, bounded here; 1%
    // covers the shader's rounding of it.
    const double reach = 1.01 * 0.5 * eye.z * (glm::length(nx) + glm::length(ny)) / depth2 + 1e-6;
    const double pad = 0.05 + 1e-4 * (range + glm::length(glm::dvec2(eye)));
    lo -= pad;
    hi += pad;
    if (!(std::isfinite(reach) && lo.x <= hi.x && lo.y <= hi.y)) return true;
    // A slice reads the first level whose margin covers its reach (markings.frag's
    // levelFor): those up to the one that covers `reach`.
    const size_t count = std::min<size_t>(v.levelCount, occupancy.levels.size());
    for (size_t level = 0; level < count; ++level) {
        const LevelOccupancy& l = occupancy.levels[level];
        if (occupiedUnder(l, lo, hi)) return true;
        if (l.margin >= reach) return false;
    }
    if (count < v.levelCount) return true; // a level the CPU does not know
    // Past the coarsest margin a slice reads the coarsest level's whole set, where its
    // footprint meets the scene's box.
    const glm::dvec2 sceneLo(v.sceneLo), sceneHi(v.sceneHi);
    return occupancy.coarsestListed && lo.x - reach <= sceneHi.x && lo.y - reach <= sceneHi.y &&
           hi.x + reach >= sceneLo.x && hi.y + reach >= sceneLo.y;
}

uint32_t listTiles(const TileOccupancy& occupancy, const gpu::FrameUniforms& view, std::span<uint32_t> out) {
    const glm::uvec2 n = tileCounts(view);
    size_t front = 0, back = size_t(n.x) * n.y;
    for (uint32_t y = 0; y < n.y; ++y)
        for (uint32_t x = 0; x < n.x; ++x) {
            uint32_t packed = x | (y << 16);
            if (tileMayReach(occupancy, view, x, y)) out[front++] = packed;
            else out[--back] = packed;
        }
    return uint32_t(front);
}

} // namespace tarmac
