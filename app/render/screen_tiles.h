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
// every point of the quadrilateral, so it adds nothing. A slice's reach is its pixel's
// with the cut axis divided by the fewest slices its pixel can be cut into (the ratio of
// the axes is that of their affine numerators, bounded over the tile).
//
// Where the horizon crosses a tile (or the pass's cut-off is near), the ground under it
// is unbounded. There a slice that reads keeps its reach within half its range
// (markings.frag), so past 4 times the farthest ink's distance nothing can be read, and
// the rest is proven in bands of the ray's depth halving towards the horizon, each with
// its own quadrilateral and reach bound. A tile proven so is drawn by the variant (it
// paints the sky where its rays miss the ground). Anything unproven (a buffer the
// CPU cannot read as the pass does, an eye too low for the bands' rounding) runs the
// whole pass.
//
// The tiles no marking reaches are drawn as rectangles of tiles, merged along rows and
// down (a sky of 1,800 tiles is a few rectangles): as tiles, their two triangles each cost
// the sky of a 1280x720 view 12.5 ms on lavapipe against 8.3 ms as rectangles. Where every
// ray misses the ground, sky.frag writes the sky's constant at the depth its vertices
// give, without the variant's rays and gl_FragDepth.
#pragma once
#include <cstdint>
#include <vector>

#include "layout.h"
#include "marking/prepared_scene.h"

namespace tarmac {

// The view's tiles in rows, packed x | y << 16 from its corner.
uint32_t viewTiles(const gpu::FrameUniforms& view);

enum class TileKind {
    Reached, // some pixel may read a segment the pass does not reject: the whole pass
    ReachedFillsWhole, // as Reached, and every pixel finds the filled regions whole: the
                       // whole pass compiled without the slices' fill areas
    Filled,  // no marking reaches it, and every pixel finds the regions whole (no boundary
             // within its reach): the fills-only variant, which paints what the pass would
    Ground,  // every pixel hits the ground and none reaches a marking: transparent black
    Horizon, // none reaches a marking, and some of its rays may miss the ground: the sky
             // there (or nothing), transparent black on its ground
    Sky,     // every ray misses the ground: the sky, or nothing
};
TileKind classifyTile(const PreparedScene& scene, const gpu::FrameUniforms& view, uint32_t x, uint32_t y);

// Lists every tile of the view into `out` (what FrameUniforms says of tileLists): the
// reached ones, one word each (those of TileKind::Reached, whole tiles first, then those
// cut by the view's edge; then those of ReachedFillsWhole, in the same order), then
// the rest as rectangles of tiles, two words each: the ground's, the horizon's, the
// sky's, then the filled ones'. At most 2 viewTiles(view) words.
struct TileCounts {
    uint32_t reached = 0;      // every reached tile, of both kinds
    uint32_t reachedWhole = 0; // of TileKind::Reached, the whole ones, first
    uint32_t reachedAny = 0;   // of TileKind::Reached, whole and cut
    uint32_t fillsWholeWhole = 0; // of ReachedFillsWhole (after them), the whole ones first
    uint32_t groundRects = 0, horizonRects = 0, skyRects = 0, filledRects = 0;
    uint32_t filledTiles = 0;
};
TileCounts listTiles(const PreparedScene& scene, const gpu::FrameUniforms& view, std::vector<uint32_t>& out);

} // namespace tarmac
