// Buffer layouts, binding numbers and constants shared by the C++ host and the GLSL
// shaders. Storage buffers and push constants are std430, FrameUniforms (a uniform
// buffer) is std140; vec3 is never used and every struct is built from 16-byte vec4s
// and 4-byte scalars in an order that needs no padding, so both rules give the C++
// layout. The static_asserts below check sizes and offsets.
#ifndef TARMAC_LAYOUT_H
#define TARMAC_LAYOUT_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace tarmac::gpu {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uvec2 = glm::uvec2;
using uint = uint32_t;
#define TM_CONST constexpr uint32_t
#define TM_FLOAT constexpr float
#define TM_INLINE inline constexpr
#else
#define TM_CONST const uint
#define TM_FLOAT const float
#define TM_INLINE
#endif

TM_CONST kBindingFrame = 0;     // uniform FrameUniforms
TM_CONST kBindingSegments = 1;  // readonly buffer Segment[]
TM_CONST kBindingMarkings = 2;  // readonly buffer Marking[]
TM_CONST kBindingCellTable = 3; // readonly buffer uvec2[] (list1: hash table of cells)
TM_CONST kBindingCellLists = 4; // readonly buffer uint[] (list2: count, then segment ids)
TM_CONST kBindingFillPieces = 5; // readonly buffer FillPiece[] (the filled regions' boundaries)
TM_CONST kBindingLevels = 6;    // readonly buffer GridLevel[] (the grid pyramid, finest first)
TM_CONST kBindingStats = 7;     // buffer PassStats: segments evaluated, when asked for
TM_CONST kBindingTileLists = 8; // readonly buffer uint[]: the frame slot's views' screen tiles
TM_CONST kBindingFillRegions = 9; // readonly buffer FillRegion[] (colour and fill rule)
// Set 1, ground pass only: the material's base colour texture.
TM_CONST kBindingMaterialTexture = 0;
// Set 2, the bitmap method's marking pass only (shaders/bitmap.frag).
TM_CONST kBindingBitmapInfo = 0;   // uniform BitmapInfo
TM_CONST kBindingBitmapTiles = 1;  // sampler2DArray: the fine tiles, one layer each, mipmapped
TM_CONST kBindingBitmapCoarse = 2; // sampler2D: the whole baked area at a coarser texel
TM_CONST kBindingBitmapTable = 3;  // readonly buffer uint[]: tile (column, row) -> layer + 1, 0 = empty
// Set 2, tarmac's draped pass only (shaders/surface.h): the host's ground depth, read by
// texelFetch at framebuffer positions.
TM_CONST kBindingSurfaceDepth = 0; // sampler2D: the depth aspect the host drew its ground into

// Ground triangles with every vertex within this height of z = 0 lie on the ground; the
// rest are raised (buildings) and hide the markings behind them.
#ifdef __cplusplus
constexpr float kFlatHeight = 0.01f;
#endif

// Segment.flags
TM_CONST kSegButtStart = 1u; // open end at p1 with a butt cap
TM_CONST kSegButtEnd = 2u;   // open end at p2 with a butt cap
TM_CONST kSegRoundStart = 4u; // open end at p1 with a round cap
TM_CONST kSegRoundEnd = 8u;   // open end at p2 with a round cap
// A join at either end turns sharply: the strokes of the two segments overlap beyond the
// cut, so close up they combine by max rather than add.
TM_CONST kSegSharpJoin = 16u;
// Beyond this half turn (radians; 30 degrees, a 60 degree turn) a join is sharp: its cut is
// not applied, both ends keep their round discs and the marking pass combines them by
// max close up. The GPU compares the half-float Segment.joinTurns against it, so the CPU
// sets kSegSharpJoin from those same half floats (marking/curve.cpp, setJoinCut).
TM_FLOAT kSharpHalfTurn = 0.5235988f;
// Past the end of a segment its stroke runs on to the join's cut, at most 30 degrees from
// the end's normal (sharper joins are not cut): within 1.155 reach of the chord's frame
// box on either axis (reach (tan 30 sin + cos) <= reach sqrt(4/3)). The pass rejects
// segments beyond it, and the overlap shares look no further (marking/overlap.cpp).
TM_FLOAT kPastEndReach = 1.2f;
// The marking pass leaves footprints shorter than this (metres) along their long axis
// whole (markings.frag): the straight-edge model is exact enough there, and slicing costs
// a lookup per slice. The screen tiles' proof counts the slices the same way.
TM_FLOAT kMinSliceLength = 0.5f;
// A slice's ray within this sine of level (about 6 degrees) is near the horizon, where a
// slice whose footprint reaches past half its range reads nothing (markings.frag); the
// screen tiles' proof relies on it.
TM_FLOAT kHorizonSine = 0.1f;
// Rays meeting the ground farther than this (metres) are treated as the horizon (ray.h);
// the screen tiles' proof keeps clear of it.
TM_FLOAT kMaxRange = 1.0e7f;
// The upper 16 bits scale the segment's coverage: 0 for scene segments (density 1), else
// the IEEE half-float bits of a stand-in's density, the painted fraction of its area.
TM_CONST kSegDensityShift = 16u;

// Parallel copies of one marking at most (scene.h's kMaxParallelLines): the shader's
// bound on Marking.lines, whatever the buffer says.
TM_CONST kMaxLinesPerMarking = 8u;

// A pixel's footprint is cut into at most this many slices along its long screen axis,
// each looked up and filtered on its own (bounded work per pixel).
TM_CONST kMaxSlices = 8u;

// The marking pass is drawn as square tiles of this many pixels (render/screen_tiles.h):
// those no marking can reach run the pass without its lookups.
TM_CONST kScreenTile = 16u;
// markings.frag's specialisation constant: false in the variant for those tiles.
TM_CONST kSpecEvaluateMarkings = 0u;
// tiles.vert's: true where each tile is one point of kScreenTile pixels (gpu/device.h's
// pointTiles), false where it is two triangles.
TM_CONST kSpecPointTiles = 1u;
// tiles.vert's: true where each entry is a rectangle of tiles (two words, its first and
// one-past-last tile, packed x | y << 16), drawn as two triangles: the tiles no marking
// reaches, merged (a sky of thousands of tiles is a few rectangles).
TM_CONST kSpecRectTiles = 2u;
// tiles.vert's: true for the sky's rectangles, whose vertices lie at the view's depthFar.
TM_CONST kSpecSkyRects = 3u;
// markings.frag's: true in the fills-only variant, drawn over the tiles no marking reaches
// where every pixel finds the filled regions whole (render/screen_tiles.h).
TM_CONST kSpecFillsOnly = 4u;
// markings.frag's: true in the whole pass drawn over the reached tiles where every pixel
// finds the filled regions whole (render/screen_tiles.h): the regions are taken once per
// pixel, and the slices' fill areas are not compiled in.
TM_CONST kSpecFillsWhole = 5u;

// A cell key no real cell can have (cells are 16-bit per axis).
TM_CONST kEmptyCellKey = 0xFFFFFFFFu;
TM_CONST kMaxCellsPerAxis = 65535u;
// A cell's list head (list2) at or above kCellSplit is not a count: the cell is split into
// n x n children, n = 2^(head & 0xF) at most kMaxSplit, and the next n^2 words say where
// each child's list is, child (x, y) at n y + x, counted from the split's own head (so
// levels are concatenated without rewriting). A two-level grid: children are not split.
TM_CONST kCellSplit = 0x80000000u;
TM_CONST kMaxSplitLog2 = 4u;

// Cell key: the cell's column and row (its lower-left corner in cell units) packed 16:16.
TM_INLINE uint tm_cellKey(uint column, uint row) { return column | (row << 16u); }

// Slot of a key in the open-addressing cell table (murmur3's finaliser: cheap, and
// neighbouring cells land far apart so runs stay short).
TM_INLINE uint tm_cellHash(uint key) {
    uint h = key;
    h ^= h >> 16u;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13u;
    h *= 0xC2B2AE35u;
    h ^= h >> 16u;
    return h;
}

// FrameUniforms.variant: the marking pass's code paths (see shaders/markings.frag)
TM_CONST kVariantGrid = 0u;       // cell lookup, listed segments only
TM_CONST kVariantBruteForce = 1u; // every segment for every pixel (the seed without list2)

// FrameUniforms.outputKind
TM_CONST kOutputColor = 0u;    // premultiplied linear colour and alpha (blended over, or written)
TM_CONST kOutputCoverage = 1u; // linear coverage of the union of all markings in red

// One marking segment in its chord frame: the curve is y(x) over x in [-L/2, L/2] with
// x along `dir` from the chord midpoint and y along the left normal (METHOD.md's stable
// closed form; c and s are the cosine and sine terms of the two support circles).
struct Segment {
    vec2 mid;        // chord midpoint, scene-local metres
    vec2 dir;        // unit chord direction e
    float halfLength;
    float halfWidth;
    // The support circles at p1 and p2 as the tangent of half their end angle,
    // t = s / (1 + c) (tm_supportCircle gives c and s back): the arc's sagitta is (L/2) |t|,
    // and two floats hold what four did.
    float halfTan1, halfTan2;
    uint marking;    // index into Marking[]
    uint flags;      // kSegButt*, kSegRound*, density above kSegDensityShift
    float arcStart;  // running chord length of the polyline at p1 (dash phase)
    float reach;     // half width plus the offset of the outermost parallel copy
    // At a join, the angle (radians, left positive) from the end's outward tangent to the
    // cut that splits the stroke with the neighbour segment: half the turn between the
    // two tangents, 0 at a smooth (C1) join; unused at open ends. Both ends as half floats
    // (packHalf2x16: end 1 low): 0.05% of the angle moves a cut 0.3 mm a metre out.
    uint joinTurns;
    // The fraction of its ink no later marking paints over (marking/overlap.h): where the
    // pass sums coverages, far away, it adds only that.
    float farShare;
};

// (c, s) of a support circle from t = s / (1 + c), the tangent of half its angle.
TM_INLINE vec2 tm_supportCircle(float t) {
    float q = 1.0f + t * t;
    return vec2((1.0f - t * t) / q, 2.0f * t / q);
}

// Metres a footprint's window along a dashed segment keeps from the dashes around the gap
// it lies in, for the marking pass's pre-test to skip it (segment_eval.h's tm_inDashGap):
// far beyond float's rounding of an arc position (0.25 mm at 2 km).
TM_FLOAT kDashGapMargin = 0.01f;

// How steeply a segment's curve can leave its chord: each support arc of less than a half
// turn lies inside the triangle its end tangents make with the chord, so the curve (their
// blend) lies within (halfLength - |x|) times this of the chord at x, as well as within its
// sagitta, halfLength max |t|. Huge where an arc is nearly a half turn or more.
TM_INLINE float tm_chordSlope(float t1, float t2) {
    float t = t1 < 0.0f ? -t1 : t1;
    float u = t2 < 0.0f ? -t2 : t2;
    t = t > u ? t : u;
    return t < 0.99f ? 2.0f * t / (1.0f - t * t) : 1e30f;
}

// Filled regions (pavement, shoulders, grass: marking/fill_grid.h) have their own grid
// pyramid, after the markings' levels in the same buffers. A cell's list holds, for each
// region that reaches it, a header word and then the ids of that region's boundary pieces
// that reach the cell widened by the level's margin (none where the cell lies inside).
// The header carries the winding number, at the cell's reference point, of the polygon
// of the pieces' chords, from which the pass finds the winding at any point of the cell.
TM_CONST kFillHeader = 0x80000000u;
TM_CONST kFillRegionMask = 0x1FFFFFu;  // bits 0-20: the region
TM_CONST kFillWindingShift = 21u;      // bits 21-28: winding + kFillWindingBias
TM_CONST kFillWindingBias = 128u;
TM_CONST kFillPointShift = 29u;        // bits 29-30: which reference point (kFillPoints)
// The first word of every list of the finest fill level: a header of this region (none
// has it) whose bits 21-30 hold how far, in kFillClearanceStep metres and rounded down, the
// cell keeps from every boundary piece (at most kFillClearanceMax steps: that far or more).
// The level covers the pieces' box widened by the most, so a point outside it is at
// least that far from every region. A pixel whose whole footprint lies within it knows
// every region is wholly in or out of it without walking a coarse level's long list.
TM_CONST kFillClearanceRegion = 0x1FFFFFu;
TM_CONST kFillClearanceShift = 21u;
TM_CONST kFillClearanceMax = 1023u;
TM_FLOAT kFillClearanceStep = 0.5f;
// FillRegion.rule
TM_CONST kFillEvenOdd = 0u;
TM_CONST kFillNonZero = 1u;

// A cell's reference points, in cell units from its lower-left corner: the first that keeps
// clear of every chord listed there (marking/fill_grid.cpp), so that the pass's float
// test of which side of a chord it lies on agrees with the CPU's exact winding.
TM_INLINE vec2 tm_fillPoint(uint k) {
    return k == 0u ? vec2(0.5f, 0.5f) : k == 1u ? vec2(0.8137f, 0.6711f) : k == 2u ? vec2(0.2719f, 0.7923f) : vec2(0.6329f, 0.1787f);
}

// One boundary piece of a filled region: its curve is a Segment's (the chord p1 p2 and the
// support circles' half-angle tangents), oriented along its ring. The end points are
// stored, not the chord frame, so that the piece after it starts at the very same float
// point: the pass counts a ray through a shared vertex once.
struct FillPiece {
    vec2 p1;  // scene-local metres
    vec2 p2;
    float halfTan1, halfTan2;
    uint region; // index into FillRegion[]
    uint pad0;
};

struct FillRegion {
    vec4 color; // linear RGB, alpha = opacity
    uint rule;  // kFillEvenOdd or kFillNonZero
    uint pad0, pad1, pad2;
};

// One level of the grid pyramid: square cells that list every segment whose stroke,
// widened by `margin`, reaches them. A footprint slice whose reach is at most `margin`
// finds everything that can cover it in the cell holding its centre.
struct GridLevel {
    vec2 origin;      // scene-local corner of cell (0, 0)
    float cellSize;   // metres
    float margin;     // metres
    uint columns;     // cells per axis: a point outside them is in no cell
    uint rows;
    uint tableOffset; // this level's first slot in the cell table
    uint hashMask;    // its table size - 1 (a power of two)
    uint maxProbe;    // its longest probe sequence
    uint pad0, pad1, pad2;
};

// Filled by the marking pass when FrameUniforms.collectStats is set. The totals are 64-bit
// (a brute-force frame exceeds 2^32 evaluations) from 32-bit atomics, which every device
// has: each is a low word and a high word, and the add that wraps the low word carries
// one into the high word (TM_ATOMIC_ADD64 in the shaders; passStatTotal on the CPU).
struct PassStats {
    uint evaluatedLo, evaluatedHi; // segment evaluations, all pixels
    uint pixelsLo, pixelsHi;       // pixels that looked anything up
    uint slicesLo, slicesHi;       // footprint slices looked up
    uint listedLo, listedHi;       // list entries read, all pixels (each costs a segment load)
    uint maxPerPixel;              // the most evaluations in one pixel
    uint maxListedPerPixel;
    uint pad0, pad1;
};
#ifdef __cplusplus
inline uint64_t passStatTotal(uint lo, uint hi) { return uint64_t(hi) << 32 | lo; }
#else
#define TM_ATOMIC_ADD64(lo, hi, value)                                                             \
    {                                                                                              \
        uint tmAdded = (value);                                                                    \
        if (atomicAdd(lo, tmAdded) > 0xFFFFFFFFu - tmAdded) atomicAdd(hi, 1u);                     \
    }
#endif

struct Marking {
    vec4 color;    // linear RGB, alpha = opacity
    float dashOn;  // metres painted, 0 = solid
    float dashOff; // metres left out
    float spacing; // distance between parallel copies' centre lines
    uint lines;    // number of parallel copies (1 = a single line)
    // A bordered line's core lies wholly on its rim (the border, another marking under it):
    // the rim's colour, packed unorm RGBA8, alpha 0 when the marking has none. Far away,
    // where coverages add, the core then adds only the colour it changes on the rim, not
    // coverage, so the pair counts its outer stroke once (issue 17).
    uint rimColor;
    uint pad0, pad1, pad2;
};

struct FrameUniforms {
    mat4 clipFromLocal; // scene-local to clip space (reversed infinite Z), for rasterised geometry
    vec4 eye;          // xyz scene-local (w unused)
    // The view's pixel rays, from its view and projection matrices (any perspective:
    // off-axis, reversed or infinite depth): the unnormalised ray through framebuffer
    // position f (gl_FragCoord.xy) is rayBase + f.x rayDx + f.y rayDy.
    vec4 rayBase;
    vec4 rayDx;
    vec4 rayDy;
    vec4 skyColor;     // linear RGB
    vec4 groundColor;  // linear RGB
    vec2 sceneLo;      // scene-local bounds of every stroke, widened by its reach
    vec2 sceneHi;
    uvec2 imageSize;
    uint levelCount;   // grid pyramid levels
    uint coarsestList; // offset in the cell lists of the coarsest level's whole set
    uint segmentCount;
    uint outputKind;   // kOutput*
    uint variant;      // kVariant*
    uint collectStats; // 1: count segment evaluations into PassStats
    uint sceneList;    // offset in the cell lists of every scene segment (brute force)
    uint paintSky;     // 1: rays that miss the ground paint skyColor at depthFar; 0: leave them
    float depthFar;    // the view's depth at infinity: 0 with reversed Z, 1 with standard
    uint longestCellList; // the longest list a cell lookup can return: a count read past it is not believed
    // The marking pass is drawn as screen tiles (render/screen_tiles.h). With tilesListed,
    // tile k (packed x | y << 16, from the view's corner) is tileLists[tileListOffset + k]
    // for the first reachedTiles, those some marking may reach; after them come the
    // rectangles of the rest, two words each (the ground's, then the sky's: their counts
    // stay on the CPU, which draws them); without, the whole pass runs over the view as
    // one triangle.
    vec2 viewOrigin;       // framebuffer position of the view's corner (its viewport's offset)
    uint tileListOffset;
    uint reachedTiles;
    uint tilesListed;
    uint showSkippedTiles; // 1: tiles without lookups are tinted (kOutputColor) or full (kOutputCoverage)
    // The filled regions' pyramid: levels[firstFillLevel + k] for k < fillLevelCount, none
    // when 0; a fill list's count read past longestFillList is not believed.
    uint firstFillLevel;
    uint fillLevelCount;
    uint longestFillList;
    // Draped on a multisampled target with ground stencil bits: 1, the host's depth is one
    // sample of each pixel (a resolve's sample 0), where it shows no ground other samples
    // may, and the stencil keeps the markings off those that see none.
    uint surfaceOneSample;
    // Draped: where in each pixel the host's ground depth was taken, from its corner (the
    // centre, 0.5; a depth resolved from samples with SAMPLE_ZERO: sample 0's position).
    vec2 surfaceSample;
    // Draped (markings.frag built with TM_DRAPE): where the host's depth z at framebuffer position f lies along
    // the ray d through f: eye + s d with s = depthRow2.w / (z dot(depthRow3.xyz, d) -
    // dot(depthRow2.xyz, d)), from the projection's depth and w rows (exact for any
    // perspective; with reversed Z as precise far away as near).
    vec4 depthRow2;
    vec4 depthRow3;
};

// The bitmap's geometry (std140). Fine texel (i, j) covers scene-local
// origin + [i, i+1) x [j, j+1) * texel; tile (c, r) holds fine texels [c, c+1) x [r, r+1)
// * tileTexels in layer texels gutter + [0, tileTexels), the gutter around them copied
// from its neighbours so filtering near a seam reads what lies across it.
struct BitmapInfo {
    vec2 origin;       // scene-local corner of fine texel (0, 0)
    float texel;       // metres per fine texel
    float coarseTexel; // metres per coarse texel (texel * 2^k)
    uint columns;      // tiles per axis
    uint rows;
    uint tileTexels;   // interior texels per tile side
    uint layerTexels;  // texels per layer side: tileTexels + 2 * gutter
    uint gutter;
    float fineLimit;   // longest footprint axis (fine texels) the fine tiles serve
    uvec2 coarseSize;  // coarse texels per axis
};

// Ground pass push constants (std430 push-constant block).
struct GroundPush {
    vec4 baseColor; // linear
    uint raised;    // 1: writes the "raised" mask (alpha) that hides markings
    uint textured;
    uint clipBelowGround; // 1: raised geometry under the ground plane z = 0 is not drawn
    uint pad0;
};

// Overlay (help text) push constants, shared by its vertex and fragment shaders.
struct OverlayPush {
    vec4 color;    // linear RGBA
    vec2 viewport; // pixels
    vec2 offset;   // pixels: the shadow is the text drawn again, shifted
};

#ifdef __cplusplus
// Vertex buffer layout of ground geometry (a vertex input, not a GLSL block).
struct GroundVertex {
    glm::vec3 position; // scene-local metres
    glm::vec2 uv;
};
static_assert(sizeof(GroundVertex) == 20, "GroundVertex is tightly packed");
static_assert(sizeof(GroundPush) == 32, "GroundPush must match std430");
static_assert(sizeof(Segment) == 56, "Segment must match std430");
static_assert(sizeof(GridLevel) == 48, "GridLevel must match std430");
static_assert(sizeof(PassStats) == 48, "PassStats must match std430");
static_assert(sizeof(Marking) == 48, "Marking must match std430");
static_assert(sizeof(FrameUniforms) == 304, "FrameUniforms must match std140");
static_assert(sizeof(FillPiece) == 32 && sizeof(FillRegion) == 32, "fill structs must match std430");
static_assert(sizeof(FrameUniforms) % 16 == 0, "FrameUniforms must be a multiple of 16 bytes");
static_assert(sizeof(BitmapInfo) == 48, "BitmapInfo must match std140");
static_assert(offsetof(BitmapInfo, columns) == 16 && offsetof(BitmapInfo, coarseSize) == 40, "BitmapInfo offsets");
static_assert(sizeof(OverlayPush) == 32, "OverlayPush must match std430");
// Offsets where a vec2 or a scalar follows a vec4 or a vec2: the places std140/std430
// would pad if the order were wrong.
static_assert(offsetof(Segment, halfLength) == 16 && offsetof(Segment, joinTurns) == 48, "Segment offsets");
static_assert(offsetof(GridLevel, cellSize) == 8 && offsetof(GridLevel, columns) == 16, "GridLevel offsets");
static_assert(offsetof(Marking, dashOn) == 16 && offsetof(Marking, lines) == 28, "Marking offsets");
static_assert(offsetof(FrameUniforms, eye) == 64 && offsetof(FrameUniforms, rayBase) == 80 && offsetof(FrameUniforms, sceneLo) == 160 &&
                  offsetof(FrameUniforms, imageSize) == 176 && offsetof(FrameUniforms, variant) == 200 &&
                  offsetof(FrameUniforms, viewOrigin) == 224 && offsetof(FrameUniforms, firstFillLevel) == 248 &&
                  offsetof(FrameUniforms, depthRow2) == 272,
              "FrameUniforms offsets");
static_assert(offsetof(GroundPush, raised) == 16, "GroundPush offsets");
static_assert(offsetof(OverlayPush, viewport) == 16 && offsetof(OverlayPush, offset) == 24, "OverlayPush offsets");
} // namespace tarmac::gpu
#endif

#endif
