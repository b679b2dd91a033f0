// Which screen tiles of a view the marking pass must evaluate. lavapipe (and any GPU whose
// lanes run in lockstep) runs a fragment shader's every loop and branch for a group of
// pixels even where none of them takes it, so a pixel far from any marking paid nearly
// the whole pass (issue 21); only not rasterising it is free. So the pass is drawn as
// tiles of kScreenTile pixels (shaders/tiles.vert): the tiles where some pixel may read a
// segment the pass does not reject run the whole pass, the rest a variant without the
// lookups, whose output there is the same. Blended over the host's image, the ground's
// tiles among the rest are not drawn at all (they would add transparent black), nor the
// sky's unless the view paints the sky.
//
// A tile is skipped only where that is proven, in double precision with room for the
// shader's float rounding: the ground under it is the convex quadrilateral of its
// corners' hits (a plane seen through a rectangle); a slice's reach is bounded from the
// corners, since each footprint axis is an affine function over the square of the ray's
// depth (ray.h: d p0 = t (dv - v dv.z / v.z) with t = eye.z / -v.z), so the largest
// numerator and the smallest denominator lie at corners; and under the quadrilateral's
// box, in the levels those reaches choose, no cell lists anything (the level's
// occupancy) or, where few cells lie under it, every segment they list is rejected by
// the pass's own pre-test (its box around the stroke, widened by the largest reach) for
// every point of the quadrilateral, so it adds nothing. Anything unproven (the horizon
// crossing a tile, a range near the pass's cut-off, a buffer the CPU cannot read as the
// pass does) runs the whole pass.
#pragma once
#include <cstdint>
#include <span>

#include "layout.h"
#include "marking/prepared_scene.h"

namespace tarmac {

// The view's tiles in rows, packed x | y << 16 from its corner.
uint32_t viewTiles(const gpu::FrameUniforms& view);

enum class TileKind {
    Reached, // some pixel may read a segment the pass does not reject: the whole pass
    Ground,  // every pixel hits the ground and none reaches a marking: transparent black
    Sky,     // every ray misses the ground: the sky, or nothing
};
TileKind classifyTile(const PreparedScene& scene, const gpu::FrameUniforms& view, uint32_t x, uint32_t y);

// Writes every tile of the view into `out` (viewTiles(view) words): the reached ones
// (whole tiles first, then those cut by the view's edge), then the ground's, then the
// sky's.
struct TileCounts {
    uint32_t reached = 0, reachedWhole = 0, ground = 0;
};
TileCounts listTiles(const PreparedScene& scene, const gpu::FrameUniforms& view, std::span<uint32_t> out);

} // namespace tarmac
