// tarmac: runway and taxiway markings painted per pixel, as a component of a host's
// Vulkan renderer. The host owns the instance, device, queue, command buffers, frames in
// flight, targets, cameras and depth; tarmac records its passes into the host's command
// buffer, inside the host's dynamic rendering, over what the host drew.
//
//   auto ctx = tarmac::Context::create(host);               // the host's device
//   ctx->setScene(tarmac::prepareScene(tarmac::SceneData::load("airport.glb")));
//   auto target = ctx->addTarget({VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_D32_SFLOAT});
//   // per frame, slot = the host's frame-in-flight index, whose last use has finished:
//   ctx->beginFrame(cmd, slot);                              // outside any rendering
//   vkCmdBeginRendering(cmd, ...);  /* the host draws its ground, aircraft, ... */
//   ctx->recordMarkings(cmd, target, view);                  // blended over, depth-tested
//   vkCmdEndRendering(cmd);
//   ctx->endFrame(cmd);                                      // outside any rendering
//
// Errors are exceptions: tarmac::InputError for bad input (a file, a matrix, a format,
// naming it and what is wrong), tarmac::UnsupportedError for a device that lacks what
// tarmac needs (naming it), std::runtime_error for Vulkan failures.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <future>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tarmac/errors.h"
#include "tarmac/export.h"
#include "tarmac/version.h"

namespace tarmac {

// The host's Vulkan objects. tarmac creates its own objects on `device` with `allocator`
// and `pipelineCache`, and records into the host's command buffers; it never submits to
// or waits on `queue` during a frame.
struct HostDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0; // a graphics family: the host records tarmac's passes on it
    VkQueue queue = VK_NULL_HANDLE;
    // The apiVersion the instance was created with (VkApplicationInfo), at least 1.3.
    uint32_t apiVersion = 0;
    // The features the device was created with (VkDeviceCreateInfo's pNext chain, from a
    // VkPhysicalDeviceFeatures2): Vulkan 1.3's dynamicRendering and synchronization2 are
    // needed; fragmentStoresAndAtomics for pass statistics; samplerAnisotropy is used
    // where enabled, and shaderClipDistance (recordGround then cuts raised geometry at
    // the ground per sample, else per pixel). Vulkan cannot report a device's enabled features, hence this.
    const VkPhysicalDeviceFeatures2* enabledFeatures = nullptr;
    const VkAllocationCallbacks* allocator = nullptr;
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;
    // Where tarmac gets its Vulkan functions: the host's loader (volk, a layer of its own,
    // a loader it ships), or null for the Vulkan loader tarmac links. Every call tarmac
    // makes on the instance and device goes through what this returns.
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    // The host's frames in flight (1 to 4): the `slot` of beginFrame runs 0..n-1, and
    // beginFrame(slot) promises that the frame last begun with that slot has finished.
    uint32_t framesInFlight = 2;
};

// ---- Scenes ---------------------------------------------------------------------------

enum class LineCap { Round, Butt };

// A marking's style, in metres and linear RGB.
struct LineStyle {
    double width = 0.15;
    std::array<float, 4> color{1, 1, 1, 1}; // linear RGB, alpha = opacity
    LineCap cap = LineCap::Round;
    double dashOn = 0, dashOff = 0; // painted and left out along the line; 0 = solid
    int lines = 1;                  // parallel copies (1 to 8), `spacing` apart centre to centre
    double spacing = 0;
    bool smooth = true; // joins smoothed into a C1 curve (spherical interpolation); false: sharp corners
};

// One polyline marking on the ground plane, world metres (x east, y north, z up).
struct Polyline {
    std::vector<std::array<double, 2>> points;
    bool closed = false;
    LineStyle style;
    std::string name; // for messages
};

// Where a scene's origin lies on the WGS84 ellipsoid (apt.dat airports): x east and y
// north in metres from it, in the plane tangent to the ellipsoid there (a point's east and
// north in that local tangent plane; its height under the plane, d^2 / 2R, is dropped).
// A host that places the scene in ECEF puts the origin at the datum, x, y along its east
// and north, and z along its ellipsoid normal.
struct GeodeticDatum {
    bool known = false;
    double latitudeDeg = 0, longitudeDeg = 0;
    std::string source; // what the datum was taken from ("the first runway's first threshold")
};

// A scene as loaded or built: markings and ground geometry, on the CPU. Cheap to copy.
class TARMAC_API SceneData {
public:
    // A glTF (.gltf, .glb) file, or an X-Plane apt.dat (.dat) file with the airport's ICAO.
    static SceneData load(const std::string& path, const std::string& airport = "");
    // tarmac's built-in default airport.
    static SceneData defaultAirport();
    // The host's own markings (validated: at least two finite points each, sane styles).
    static SceneData fromPolylines(const std::vector<Polyline>& lines, const std::string& name = "<host>");

    size_t markingCount() const;
    GeodeticDatum datum() const;
    std::string importSummary() const; // apt.dat: what was read and skipped; else empty
    std::array<float, 3> skyColor() const, groundColor() const; // linear, as the scene asks

    struct Impl;
    std::shared_ptr<const Impl> impl;
};

struct PrepareOptions {
    double cellSize = 0;       // metres; 0 chooses from the scene
    double filterMargin = 2.0; // the largest footprint half-extent the finest grid serves
    bool splitDenseCells = true;
    // Far away, where coverages add, each segment adds only what later markings leave
    // showing (crossings, lines meeting at a node); off only to compare.
    bool overlapShares = true;
};

// A scene prepared for the GPU (segments, grid pyramid), on the CPU. Cheap to copy.
class TARMAC_API ReadyScene {
public:
    size_t segmentCount() const;
    double prepareMs() const;
    struct Impl;
    std::shared_ptr<const Impl> impl;
};

TARMAC_API ReadyScene prepareScene(const SceneData& scene, const PrepareOptions& options = {});
// The same on a worker thread of its own: the host keeps rendering meanwhile.
TARMAC_API std::future<ReadyScene> prepareSceneAsync(SceneData scene, PrepareOptions options = {});

// How markings are painted. Tarmac is the product; the others are what `tarmac bench`
// compares it with on the same frames (the published method as written, tarmac's
// evaluation without the grid, a baked bitmap texture, a constant pass).
enum class MarkingMethod { Tarmac, Seed, Brute, Bitmap, Empty };

// Brute force evaluates every segment at every pixel (up to 8 footprint slices each): a
// reference for small scenes. Larger scenes are refused (InputError) rather than run a
// frame that outlasts any fence wait.
constexpr size_t kMaxBruteForceSegments = 20000;

struct SceneOptions {
    MarkingMethod method = MarkingMethod::Tarmac;
    double bitmapTexel = 0.1; // metres, MarkingMethod::Bitmap's finest texel
};

struct SceneInfo {
    size_t segments = 0;
    size_t gpuBytes = 0;       // scene buffers and the method's own (the bitmap's textures)
    double preprocessMs = 0;   // the method's own, beyond prepareScene
    std::string setting;       // what the method was set up with ("10 cm texels, ...")
    size_t groundTriangles = 0;
    bool raisedGeometry = false; // the scene's ground has triangles above z = 0 (buildings)
    bool terrain = false;        // its ground is a surface (glTF "terrain"): recordGround draws it, markings drape on it
};

// ---- Views and targets ----------------------------------------------------------------

// Column-major 4x4 matrices, as glm and GLSL store them.
using Matrix = std::array<double, 16>;

// One view (a display channel): the host's view matrix (world to eye: right-handed, the
// eye looking down -Z) and any perspective projection to Vulkan clip space (y down, depth
// 0..1): symmetric or off-axis, standard or reversed depth, finite or infinite far plane.
// World coordinates may be large (1e6 m): tarmac works relative to the eye in double.
struct ViewDesc {
    Matrix view{};
    Matrix projection{};
    VkRect2D viewport{};   // the view's rectangle in the target's attachments
    bool paintSky = false; // rays that miss the ground paint the scene's sky (at the far depth)
    // Counts the pass's work into passStats; every screen tile then runs the whole pass,
    // so the counts are those of the per-pixel method.
    bool collectStats = false;
    // Screen tiles that no marking can reach run the pass without its lookups: the same
    // image, much cheaper where markings are sparse. Off only to compare.
    bool skipEmptyTiles = true;
    bool showSkippedTiles = false; // tints those tiles (full coverage in Coverage output), to see them
    // The host's ground, for markings and regions draped on it (terrain, sloped runways),
    // on a target with `drape`: a view of the depth aspect of the single-sampled depth
    // image the host drew its ground into, in `groundDepthLayout` while recordMarkings'
    // pass runs (it may be the rendering's own depth attachment, then read-only:
    // DEPTH_STENCIL_READ_ONLY_OPTIMAL or DEPTH_READ_ONLY_OPTIMAL, depth writes off). Each
    // pixel's ground is the point that depth shows, its footprint the pixel's square on the
    // surface there (fitted through the depths around it on the same surface, bends
    // included), mapped to x, y: markings are defined in x, y and hang vertically onto the
    // surface. What that depth holds must be ground only, or the target's
    // groundStencilBits must mark the ground: markings drape on whatever depth shows.
    // Reversed-Z float depth keeps the ground point precise far away (METHOD.md). Every
    // screen tile runs the whole pass. Null: the ground is the plane z = 0, as before.
    VkImageView groundDepth = VK_NULL_HANDLE;
    VkImageLayout groundDepthLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    // Where in each pixel groundDepth's depth was taken, from the pixel's top-left corner:
    // its centre for a single-sampled ground, or for a multisampled one resolved with
    // VK_RESOLVE_MODE_SAMPLE_ZERO_BIT into a single-sampled image, sample 0's position
    // (sampleZeroPosition). Resolve the ground alone, before raised geometry is drawn, and
    // render the markings into the multisampled target, with groundStencilBits that the
    // raised geometry clears: the stencil then keeps them off each sample of an
    // aircraft's edge pixels.
    std::array<float, 2> groundDepthPosition{0.5f, 0.5f};
};

// Sample 0's position in a pixel (from its top-left corner) with Vulkan's standard sample
// locations (VkPhysicalDeviceLimits::standardSampleLocations): ViewDesc::groundDepthPosition
// for a depth resolved with VK_RESOLVE_MODE_SAMPLE_ZERO_BIT. Throws InputError for a
// count that is not 1, 2, 4 or 8.
TARMAC_API std::array<float, 2> sampleZeroPosition(VkSampleCountFlagBits samples);

// What recordGround draws of the scene's own ground: all of it, or its surface (pavement,
// grass and terrain: what markings drape on) and its raised geometry (buildings, aircraft)
// in calls of their own, so that a host can resolve a ground-only depth between them.
enum class GroundParts { All, Surface, Raised };

enum class OutputMode {
    BlendOver,     // premultiplied colour blended over the host's colour (ONE, ONE_MINUS_SRC_ALPHA)
    Premultiplied, // premultiplied linear colour and alpha written, for the host to shade
    Coverage,      // the markings' coverage (0..1) written to the first channel
};

// The attachments of the host's rendering that tarmac records into. With a depth format,
// the host's depth hides the markings wherever it drew something in front of the ground
// (an aircraft, a building); the depth is tested, never written.
struct TargetDesc {
    VkFormat colorFormat = VK_FORMAT_UNDEFINED; // UNORM, SRGB or R16G16B16A16_SFLOAT colour
    // or none; a format with stencil is declared as the rendering's stencil attachment too
    // (the host's vkCmdBeginRendering binds it as pStencilAttachment as well)
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; // 1 to 8, as the attachments
    OutputMode output = OutputMode::BlendOver;
    // Its views may drape on the host's ground (ViewDesc::groundDepth; tarmac's method
    // and brute force): the draped pass is built too.
    bool drape = false;
    // Stencil bits of depthFormat (a format with stencil) that mark the host's ground:
    // tarmac paints (markings, regions, the sky) only where they are all set, and its own
    // ground pass (recordGround) sets them where ground shows and clears them where
    // raised geometry does. On draped views of a multisampled target they alone decide,
    // without the depth test (a pixel's samples lie nearer and farther than its centre):
    // raised geometry must clear them. 0: no stencil test.
    uint32_t groundStencilBits = 0;
};
using TargetId = uint32_t;

struct PassStats {
    uint64_t evaluated = 0; // segment evaluations
    uint64_t pixels = 0;    // pixels that looked markings up
    uint64_t slices = 0;    // footprint slices looked up
    uint64_t listed = 0;    // list entries read
    uint32_t maxEvaluatedPerPixel = 0, maxListedPerPixel = 0;
    // Screen tiles (16 x 16 pixels) of the slot's views, and those of them some marking
    // may reach: where a view skips empty tiles (and collects no statistics), only these
    // run the whole pass. Counted for every view, on the CPU.
    uint64_t tiles = 0, tilesReached = 0;
    uint64_t tilesFilled = 0;     // of the others, those the filled regions paint alone (the fills-only variant)
    uint64_t tilesFillsWhole = 0; // of the reached, those where every pixel finds the regions whole
    double tileListMs = 0; // the CPU time that listing them took, in recordMarkings
};

// ---- The context ----------------------------------------------------------------------

class TARMAC_API Context {
public:
    // Throws UnsupportedError naming what the device lacks.
    static std::unique_ptr<Context> create(const HostDevice& host);
    // Waits for the device to finish (at the host's teardown, never in a frame), then
    // destroys everything tarmac made. The host's objects stay.
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Declares a target's formats; its pipelines are built now, for the current scene and
    // every later one. Throws InputError for a format or sample count the device cannot
    // render to as asked.
    TargetId addTarget(const TargetDesc& target);

    // The scene to draw from the next beginFrame on (set within a frame, that frame draws
    // nothing). Its GPU objects are made here; their uploads are recorded by that
    // beginFrame into the host's command buffer. The scene before is destroyed once the
    // frames that used it are done.
    void setScene(const ReadyScene& scene, const SceneOptions& options = {});
    // The same, prepared and made on a worker thread; until it is ready, frames draw the
    // scene before (or nothing). Rethrows the worker's error at the beginFrame that finds it
    // (that frame is then not begun). A second call while one is pending waits for the first.
    void setSceneAsync(SceneData scene, PrepareOptions prepare = {}, SceneOptions options = {});
    bool scenePending() const;
    bool hasScene() const;
    SceneInfo sceneInfo() const;
    std::array<float, 3> skyColor() const, groundColor() const; // the current scene's

    // Per frame, outside any rendering: runs pending uploads, retires what the frames
    // before no longer use. `slot` is the host's frame-in-flight index (see HostDevice).
    void beginFrame(VkCommandBuffer cmd, uint32_t slot);
    // Inside the host's rendering into `target`: the scene's own ground (pavement,
    // grass, raised geometry), when the host wants it drawn, and the markings. Into a
    // Premultiplied or Coverage target the ground writes depth only: it hides markings
    // behind raised geometry, and the output holds the markings alone.
    void recordGround(VkCommandBuffer cmd, TargetId target, const ViewDesc& view, GroundParts parts = GroundParts::All);
    void recordMarkings(VkCommandBuffer cmd, TargetId target, const ViewDesc& view);
    // After the frame's last rendering: makes the statistics readable by the host.
    void endFrame(VkCommandBuffer cmd);
    // The statistics of the views of the slot's last frame that asked for them; valid once
    // that frame has finished.
    PassStats passStats(uint32_t slot) const;

    std::string deviceName() const; // "llvmpipe (LLVM 15.0.6, 256 bits) / Mesa 22.3.6 (LLVM 15.0.6)"

    struct Impl;

private:
    explicit Context(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// The library's version (TARMAC_VERSION_STRING when it was built): a host can compare it
// with the header it was compiled against.
TARMAC_API const char* version();

// ---- Helpers for hosts ----------------------------------------------------------------

// The view matrix of an eye at `eye` looking at `target`, +Z up (straight down: +Y up).
TARMAC_API Matrix lookAt(const std::array<double, 3>& eye, const std::array<double, 3>& target);
// A perspective projection from the angles (degrees) of its left, right, bottom and top
// edges from the view axis (left and bottom negative: -60, -20, -15, 15 is a left
// channel), near plane in metres, infinite far plane, reversed or standard depth.
TARMAC_API Matrix frustum(double leftDeg, double rightDeg, double bottomDeg, double topDeg, double near = 0.05,
               bool reversedDepth = false);
// A symmetric one: vertical field of view and aspect (width / height).
TARMAC_API Matrix perspective(double fovYDeg, double aspect, double near = 0.05, bool reversedDepth = false);

} // namespace tarmac
