// SPIR-V compiled at build time (embedded in the binary) and the pipelines built from it.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu/device.h"

namespace tarmac {

// Flat: on z = 0, painted in order; Raised: depth-tested; Terrain: the ground surface
// markings drape onto, depth-tested, and marked as ground in the target's stencil bits.
enum class GroundKind { Flat, Raised, Terrain };

// The fragment shaders a marking pass can run: tarmac's own, the published method as
// written (seed.frag), the baked bitmap's lookup and a constant (the floor any marking
// pass pays). All read the frame's set 0; a shader may also read set 2 (the bitmap's
// textures).
enum class MarkingShader { Tarmac, Seed, Bitmap, Empty };

// The host's target as a pass sees it: its attachments' formats and samples, and what
// the marking pass writes into the colour attachment.
enum class PassOutput {
    BlendOver,     // premultiplied colour blended over what is there (ONE, ONE_MINUS_SRC_ALPHA)
    Premultiplied, // premultiplied colour and alpha written as they are, for the host to compose
    Coverage,      // coverage in the first channel, written; ground passes write no colour
};
struct TargetFormat {
    VkFormat color = VK_FORMAT_UNDEFINED;
    VkFormat depth = VK_FORMAT_UNDEFINED; // none: nothing the host drew hides the markings
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    PassOutput output = PassOutput::BlendOver;
    // Stencil bits that mark the host's ground (the depth format has stencil): markings
    // paint only where they are all set; ground geometry sets them, raised clears them.
    uint32_t groundStencil = 0;
    bool drape = false; // views may drape on the host's ground: the draped pass is built too
    bool operator==(const TargetFormat&) const = default;
};

// tarmac's pass is drawn as screen tiles (shaders/tiles.vert), by two pipelines: the whole
// pass over the tiles some marking may reach, and a variant without lookups over the rest.
// ReachedPoints: only where pointTiles(); Unreached: the variant over rectangles of tiles;
// Sky: sky.frag over rectangles of tiles where every ray misses the ground.
// Draped: the whole pass on the host's ground (markings.frag built with TM_DRAPE), over the
// view as one triangle.
enum class TileClass { Reached, ReachedPoints, Unreached, Sky, Filled, ReachedFillsWhole, ReachedFillsWholePoints, Draped };

// The marking pass into one colour attachment, depth-tested (not written) against the
// target's depth, with the compare op set per view: tarmac's over the tiles of `tiles`,
// the other shaders as a full-screen triangle (`tiles` ignored).
VkPipeline createMarkingPipeline(const Device& dev, VkPipelineLayout layout, const TargetFormat& target,
                                 MarkingShader shader = MarkingShader::Tarmac, TileClass tiles = TileClass::Reached);
// Ground triangles: flat ones paint in order without depth; raised and terrain ones test
// and write depth (compare op set per view).
// `clipBelow`: raised geometry under z = 0 is cut by a clip distance (where the device
// has them; else ground.frag discards it, per pixel, when its push constant asks).
VkPipeline createGroundPipeline(const Device& dev, VkPipelineLayout layout, GroundKind kind, const TargetFormat& target,
                                bool clipBelow = false);

// Text quads in pixels, alpha-blended over a colour attachment.
VkPipeline createOverlayPipeline(const Device& dev, VkPipelineLayout layout, VkFormat format);

} // namespace tarmac
