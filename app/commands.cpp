#include "commands.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "builtin_scene.h"
#include "cli.h"
#include "gltf_loader.h"
#include "gpu_scene.h"
#include "headless.h"
#include "image_io.h"

namespace tarmac {

namespace {

const char* kRenderHelp = R"(usage: tarmac render [SCENE] [options] --out FILE.png

Renders SCENE (glTF .gltf/.glb; the built-in scene when omitted) headless and writes a PNG.

  --eye X,Y,Z       camera position, world metres (Z up); default: an oblique view of the scene
  --target X,Y,Z    point looked at; default: the scene's centre
  --fov DEG         vertical field of view in degrees (default 45)
  --size WxH        image size in pixels (default 1280x720)
  --out FILE.png    output file (written whole or not at all)
  --coverage        write 16-bit greyscale linear coverage of the union of all markings
                    instead of colour (0 = none, 65535 = full)
  --time            print the marking pass's GPU time (timestamp queries)
  --repeat N        render N times and report the median GPU time (default 5 with --time)
  --brute-force     evaluate every segment for every pixel instead of the grid's lists
  --cell-size M     grid cell size in metres (default: chosen from the scene)
  --filter-margin M largest footprint half-extent the grid serves, metres (default 2)

Limits: files up to 256 MiB and 4194304 line points.
Exit codes: 0 success, 2 bad input or usage, 1 internal failure.
)";

const char* kInfoHelp = R"(usage: tarmac info [SCENE] [--cell-size M] [--filter-margin M]

Prints the scene's segment count, domain grid (cell size, cells, segments per cell), the
bytes of every GPU buffer and the preprocessing time. SCENE defaults to the built-in scene.
)";

bool wantsHelp(const std::vector<std::string>& args) {
    return std::find(args.begin(), args.end(), "--help") != args.end() ||
           std::find(args.begin(), args.end(), "-h") != args.end();
}

Scene loadScene(const ParsedArgs& p) {
    if (p.positional.size() > 1) throw InputError("expected at most one SCENE, got " + std::to_string(p.positional.size()));
    return p.positional.empty() ? builtinScene() : loadGltf(p.positional[0]);
}

GridOptions gridOptions(const ParsedArgs& p) {
    GridOptions g;
    if (auto v = p.value("--cell-size")) {
        g.cellSize = parseNumber("--cell-size", *v);
        if (g.cellSize < 0.01) throw InputError("--cell-size: must be at least 0.01 m");
    }
    if (auto v = p.value("--filter-margin")) {
        g.filterMargin = parseNumber("--filter-margin", *v);
        if (g.filterMargin < 0 || g.filterMargin > 1000) throw InputError("--filter-margin: must be 0 to 1000 m");
    }
    return g;
}

// Oblique view from the south-west of the scene's markings.
Camera defaultCamera(const PreparedScene& s) {
    Camera cam;
    if (s.segments.empty()) return cam;
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const CurveSegment& seg : s.segments) lo = glm::min(lo, glm::min(seg.p1, seg.p2)), hi = glm::max(hi, glm::max(seg.p1, seg.p2));
    glm::dvec2 centre = 0.5 * (lo + hi);
    double extent = std::max(10.0, glm::length(hi - lo));
    cam.target = glm::dvec3(centre, 0);
    cam.eye = glm::dvec3(centre + glm::dvec2(-0.45, -0.6) * extent, 0.35 * extent);
    return cam;
}

struct Session {
    Device dev;
    Session() {
        createDevice(dev, {});
        std::fprintf(stderr, "device: %s\n", deviceIdentity(dev).c_str());
        std::fprintf(stderr, "validation layer: %s\n", dev.validationActive ? "active" : "not loaded");
    }
    ~Session() { destroyDevice(dev); }
    // Validation errors make the run an internal failure, whatever else went right.
    int finish(int code) const {
        int errors = dev.validation->errors.load();
        if (dev.validationActive) std::fprintf(stderr, "validation errors: %d\n", errors);
        if (errors > 0) {
            std::fprintf(stderr, "tarmac: %d validation error(s)\n", errors);
            return 1;
        }
        return code;
    }
};

} // namespace

void printUsage() {
    std::printf(R"(tarmac: per-pixel ray-cast runway and taxiway markings (Vulkan)

usage: tarmac <command> [options]

commands:
  render   render a scene headless to PNG (colour or coverage)
  info     print the scene's segments, grid and GPU buffer sizes

Run `tarmac <command> --help` for a command's options.
)");
}

int runRender(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kRenderHelp), 0;
    OptionSpec spec{{"--eye", "--target", "--fov", "--size", "--out", "--repeat", "--cell-size", "--filter-margin"},
                    {"--coverage", "--time", "--brute-force"}};
    ParsedArgs p = parseArgs(args, spec);
    auto out = p.value("--out");
    if (!out) throw InputError("render: --out FILE.png is required (see --help)");
    glm::uvec2 size = p.value("--size") ? parseSize("--size", *p.value("--size")) : glm::uvec2(1280, 720);
    int repeats = p.value("--repeat") ? parseCount("--repeat", *p.value("--repeat"), 1, 1000) : (p.has("--time") ? 5 : 1);
    std::filesystem::path dir = std::filesystem::path(*out).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir)) throw InputError(*out + ": directory does not exist");

    PreparedScene scene = prepareScene(loadScene(p), gridOptions(p));
    Camera cam = defaultCamera(scene);
    if (auto v = p.value("--eye")) cam.eye = parseVec3("--eye", *v);
    if (auto v = p.value("--target")) cam.target = parseVec3("--target", *v);
    if (auto v = p.value("--fov")) cam.fovDeg = parseNumber("--fov", *v);
    validateCamera(cam);

    Session session;
    Renderer renderer;
    createRenderer(session.dev, scene, renderer);
    uint32_t kind = p.has("--coverage") ? gpu::kOutputCoverage : gpu::kOutputColor;
    uint32_t variant = p.has("--brute-force") ? gpu::kVariantBruteForce : gpu::kVariantGrid;
    HeadlessFrame frame = renderHeadless(session.dev, renderer, frameUniforms(renderer, cam, {size.x, size.y}, kind, variant), repeats);
    destroyRenderer(session.dev, renderer);

    if (p.has("--time")) {
        std::vector<double> ms = frame.passMs, ground = frame.groundMs;
        std::sort(ms.begin(), ms.end());
        std::sort(ground.begin(), ground.end());
        std::printf("marking pass: median %.3f ms, min %.3f ms over %zu frames at %ux%u (%s, %zu segments)\n",
                    ms[ms.size() / 2], ms.front(), ms.size(), size.x, size.y,
                    variant == gpu::kVariantGrid ? "grid" : "brute force", scene.segments.size());
        std::printf("ground pass: median %.3f ms (%zu triangles)\n", ground[ground.size() / 2], scene.groundTriangles);
    }
    int code = session.finish(0);
    if (code != 0) return code; // no output from a run the validation layer faulted
    PngImage img{int(frame.width), int(frame.height), int(frame.channels), kind == gpu::kOutputCoverage ? 16 : 8,
                 std::move(frame.samples)};
    writePng(*out, img);
    return 0;
}

int runInfo(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kInfoHelp), 0;
    ParsedArgs p = parseArgs(args, {{"--cell-size", "--filter-margin"}, {}});
    PreparedScene s = prepareScene(loadScene(p), gridOptions(p));
    const Grid& g = s.grid;
    size_t segBytes = s.gpuSegments.size() * sizeof(gpu::Segment);
    size_t markBytes = s.gpuMarkings.size() * sizeof(gpu::Marking);
    size_t tableBytes = g.table.size() * sizeof(glm::uvec2);
    size_t listBytes = g.lists.size() * sizeof(uint32_t);
    std::printf("scene: %s\n", s.scene.source.c_str());
    std::printf("markings: %zu\nsegments: %zu\n", s.scene.markings.size(), s.segments.size());
    glm::dvec2 lo, hi;
    sceneBounds(s.scene, lo, hi);
    std::printf("extent: (%.1f, %.1f) to (%.1f, %.1f), %.0f x %.0f m\n", lo.x, lo.y, hi.x, hi.y, hi.x - lo.x, hi.y - lo.y);
    std::printf("ground: %zu meshes, %zu triangles (%zu flat, %zu raised draws), %zu textures\n", s.scene.ground.size(),
                s.groundTriangles, s.flatDraws.size(), s.raisedDraws.size(), s.scene.textures.size());
    size_t textureBytes = 0;
    for (const Texture& t : s.scene.textures) textureBytes += t.rgba.size() * 4 / 3; // with mips
    std::printf("grid: %u x %u cells of %g m, origin (%.3f, %.3f); filter margin %g m\n", g.columns, g.rows,
                g.cellSize, g.origin.x, g.origin.y, g.filterMargin);
    std::printf("occupied cells: %u; cell table: %zu slots, longest probe %u\n", g.occupiedCells, g.table.size(),
                g.maxProbe);
    std::printf("segments per occupied cell: mean %.2f, max %u\n", g.meanSegmentsPerCell, g.maxSegmentsPerCell);
    size_t vertexBytes = s.groundVertices.size() * sizeof(gpu::GroundVertex);
    size_t indexBytes = s.groundIndices.size() * sizeof(uint32_t);
    std::printf("GPU buffers: segments %zu B, markings %zu B, cell table (list1) %zu B, cell lists (list2) %zu B, "
                "frame uniforms %zu B, ground vertices %zu B, ground indices %zu B, textures %zu B; total %zu B\n",
                segBytes, markBytes, tableBytes, listBytes, sizeof(gpu::FrameUniforms), vertexBytes, indexBytes,
                textureBytes,
                segBytes + markBytes + tableBytes + listBytes + sizeof(gpu::FrameUniforms) + vertexBytes + indexBytes +
                    textureBytes);
    std::printf("preprocessing: %.2f ms\n", s.prepareMs);
    return 0;
}

} // namespace tarmac
