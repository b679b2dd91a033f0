// SPIR-V compiled at build time (embedded in the binary) and the pipelines built from it.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu/device.h"

namespace tarmac {

enum class GroundKind { Flat, Raised };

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
    bool operator==(const TargetFormat&) const = default;
};

// tarmac's pass is drawn as screen tiles (shaders/tiles.vert), by two pipelines: the whole
// pass over the tiles some marking may reach, and a variant without lookups over the rest.
// ReachedPoints: only where pointTiles(); Unreached: the variant over rectangles of tiles;
// Sky: sky.frag over rectangles of tiles where every ray misses the ground.
enum class TileClass { Reached, ReachedPoints, Unreached, Sky, Filled, ReachedFillsWhole, ReachedFillsWholePoints };

// The marking pass into one colour attachment, depth-tested (not written) against the
// target's depth, with the compare op set per view: tarmac's over the tiles of `tiles`,
// the other shaders as a full-screen triangle (`tiles` ignored).
VkPipeline createMarkingPipeline(const Device& dev, VkPipelineLayout layout, const TargetFormat& target,
                                 MarkingShader shader = MarkingShader::Tarmac, TileClass tiles = TileClass::Reached);
// Ground triangles: flat ones paint in order without depth; raised ones test and write
// depth (compare op set per view).
VkPipeline createGroundPipeline(const Device& dev, VkPipelineLayout layout, GroundKind kind, const TargetFormat& target);

// Text quads in pixels, alpha-blended over a colour attachment.
VkPipeline createOverlayPipeline(const Device& dev, VkPipelineLayout layout, VkFormat format);

} // namespace tarmac
