// A scene on the GPU: its buffers, ground geometry, descriptor sets (one per frame slot,
// each with room for several views' uniforms), and the pipelines for each target format
// it is drawn into. The passes record into whatever rendering the caller has begun.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "layout.h"
#include "marking/prepared_scene.h"
#include "render/ground.h"
#include "render/screen_tiles.h"

namespace tarmac {

constexpr uint32_t kMaxFramesInFlight = 4;
constexpr uint32_t kMaxViewsPerFrame = 16; // views (display channels) one frame slot records
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB; // linear shader output, sRGB stored
constexpr VkFormat kCoverageFormat = VK_FORMAT_R16_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Words of screen tile lists a frame slot holds for all its views: 16 views of
// 1920x1080 (8,160 tiles each, and a word for each reached tile, two for each rectangle
// of the rest) or 8 of 3840x2160. A view that does not fit runs the whole pass on every
// tile (the same image, slower).
constexpr uint32_t kTileListWords = uint32_t(1) << 18;

struct FrameSlot {
    Buffer uniforms; // kMaxViewsPerFrame FrameUniforms, uniformStride apart
    Buffer stats;    // gpu::PassStats of every view, host-visible: read after the slot's frame
    Buffer tiles;    // kTileListWords: the views' screen tiles (render/screen_tiles.h)
    VkDescriptorSet set = VK_NULL_HANDLE;
    uint32_t views = 0;     // views written since the slot began
    uint32_t tileWords = 0; // of `tiles`, used since then
    uint64_t tilesInViews = 0, tilesReached = 0, tilesFilled = 0, tilesFillsWhole = 0; // since then: what listTiles found
    double tileListMs = 0;                       // and the CPU time it took
    // Each view as written (uniforms also in `uniforms`), for drawing its tiles.
    gpu::FrameUniforms viewUniforms[kMaxViewsPerFrame];
    TileCounts viewTiles[kMaxViewsPerFrame];
    std::vector<uint32_t> tileScratch;           // where a view's list is made
    // Set 2 of the draped pass, one per view: the host's ground depth it reads.
    VkDescriptorSet surfaceSets[kMaxViewsPerFrame]{};
};

// A pass's layouts: set 0 (frame and scene), set 1 (a material's texture), set 2 (the
// draped pass's host depth, or the caller's extra set). The same for every scene of a
// shader, so a context makes them once and its scenes share pipelines made with them.
struct PassLayouts {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE, materialLayout = VK_NULL_HANDLE, surfaceLayout = VK_NULL_HANDLE;
    VkSampler surfaceSampler = VK_NULL_HANDLE; // unused by texelFetch, but a combined sampler needs one
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
};
// `extraLayout`: set 2 for a shader that reads more than the scene (the bitmap's
// textures); without one, tarmac's shader gets the draped pass's host depth there.
PassLayouts createPassLayouts(const Device& dev, MarkingShader shader, VkDescriptorSetLayout extraLayout = VK_NULL_HANDLE);
void destroyPassLayouts(const Device& dev, PassLayouts& l);

struct RendererOptions {
    MarkingShader shader = MarkingShader::Tarmac;
    // Set 2 of the marking pass, for a shader that reads more than the scene (the
    // bitmap's textures); owned by the caller, and must outlive the renderer.
    VkDescriptorSetLayout extraLayout = VK_NULL_HANDLE;
    VkDescriptorSet extraSet = VK_NULL_HANDLE;
    uint32_t framesInFlight = 2;
    // Layouts made for `shader` (without an extra layout) by the caller, who keeps them
    // past the renderer: its pipelines then serve every renderer made with them.
    const PassLayouts* layouts = nullptr;
};

struct Renderer {
    Buffer segments, markings, cellTable, cellLists, levels, fillPieces, fillRegions;
    GroundResources ground;
    MarkingShader shader = MarkingShader::Tarmac;
    PassLayouts layouts;
    bool ownsLayouts = true; // false: RendererOptions::layouts, the caller's
    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
    std::vector<FrameSlot> slots;
    VkDeviceSize uniformStride = 0;
    std::vector<GroundDraw> flatDraws, raisedDraws, terrainDraws;
    // Over the plane z = 0 raised geometry is cut there: by the raised pipeline's clip
    // distance, or, without them, by ground.frag's discard.
    bool clipBelowGround = false, discardBelowGround = false;
    glm::dvec2 localOrigin{0};
    gpu::FrameUniforms sceneUniforms{}; // the scene's part of the uniforms
    VkDescriptorSet extraSet = VK_NULL_HANDLE; // RendererOptions::extraSet
    // The scene it was made from, read to list each view's screen tiles: it must outlive
    // the renderer (its hosts keep it: the context's ready scene, the bench's methods).
    const PreparedScene* scene = nullptr;
};

// The pipelines of one renderer for one target format.
struct PassPipelines {
    TargetFormat target;
    VkPipeline flat = VK_NULL_HANDLE, raised = VK_NULL_HANDLE, terrain = VK_NULL_HANDLE, marking = VK_NULL_HANDLE;
    VkPipeline markingDraped = VK_NULL_HANDLE; // tarmac's pass on the host's ground, where the target drapes
    VkPipeline markingUnreached = VK_NULL_HANDLE; // tarmac's pass over tiles no marking reaches
    VkPipeline markingPoints = VK_NULL_HANDLE;    // and over whole reached tiles as points, where the device can
    VkPipeline markingSky = VK_NULL_HANDLE;       // and over tiles wholly in the sky
    VkPipeline markingFilled = VK_NULL_HANDLE;    // and its fills-only variant over the filled ones
    // The whole pass without the slices' fill areas, over the reached tiles where every
    // pixel finds the regions whole (as triangles, and as points where markingPoints is)
    VkPipeline markingFillsWhole = VK_NULL_HANDLE, markingFillsWholePoints = VK_NULL_HANDLE;
};

void createRenderer(const Device& dev, const PreparedScene& scene, Renderer& r, const RendererOptions& options = {});
// Bytes of the scene's GPU buffers (segments, markings, cell table and lists, levels).
size_t sceneBufferBytes(const Renderer& r);
void destroyRenderer(const Device& dev, Renderer& r);

// With target.drape, also the pass that drapes on a host's ground (tarmac's shader only).
PassPipelines createPassPipelines(const Device& dev, const Renderer& r, const TargetFormat& target);
void destroyPassPipelines(const Device& dev, PassPipelines& p);

// The slot's previous frame is done: its views start over and its statistics are zeroed.
void beginSlot(Renderer& r, uint32_t slot);
// Writes one view's uniforms into the slot; returns the dynamic offset its passes bind.
// tarmac's pass lists the view's screen tiles there too, if uniforms.tilesListed asks
// for it and the view does not collect statistics (whose counts are per pixel).
uint32_t writeView(Renderer& r, uint32_t slot, const gpu::FrameUniforms& uniforms);

// Inside a rendering whose attachments match p.target: the scene's ground triangles, and
// the marking pass over them. `viewport` is the view's rectangle in the attachments;
// `reversedDepth` says which way the view's depth runs (the compare op).
// `parts`: all of the scene's ground, its surface alone (flat and terrain: what markings
// drape on) or its raised geometry alone (drawn after it, that hides markings and clears
// the ground's stencil bits).
enum class GroundDraws { All, Surface, Raised };
void recordGroundPass(VkCommandBuffer cmd, const Renderer& r, const PassPipelines& p, uint32_t slot, uint32_t viewOffset,
                      const VkRect2D& viewport, bool reversedDepth, GroundDraws parts = GroundDraws::All);
// `surface`: the host's ground depth the view drapes on (p.markingDraped), readable by
// the fragment shader in `surfaceLayout`; null: the ground z = 0.
struct SurfaceImage {
    VkImageView depth = VK_NULL_HANDLE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
};
void recordMarkingPass(VkCommandBuffer cmd, const Device& dev, Renderer& r, const PassPipelines& p, uint32_t slot,
                       uint32_t viewOffset, const VkRect2D& viewport, bool reversedDepth, const SurfaceImage& surface = {});

// The marking pass's counts in the slot's last frame (views that set collectStats).
gpu::PassStats passStats(const Renderer& r, uint32_t slot);

} // namespace tarmac
