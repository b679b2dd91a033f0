#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "bench/measure.h"
#include "bench/progress.h"
#include "camera/camera_path.h"
#include "cli/command_setup.h"
#include "api/bridge.h"
#include "cli/commands.h"
#include "compare/image_compare.h"
#include "gpu/owner.h"
#include "gpu/session.h"
#include "host/hosting.h"
#include "render/frame_loop.h"
#include "render/readback.h"
#include "scene/image_io.h"

namespace tarmac {

namespace {

const char* kRenderHelp = R"(usage: tarmac render [SCENE] [options] --out FILE.png
       tarmac render [SCENE] --path NAME|FILE --frames N --out-dir DIR [options]

Renders SCENE (glTF .gltf/.glb, or an X-Plane apt.dat with --airport; the built-in
default airport when omitted) headless.

  --airport ICAO    the airport to open from an apt.dat SCENE
  --terrain FILE    a glTF file whose triangles are the ground: markings and regions
                    drape onto it (x east, y north, z up, metres, in the scene's frame);
                    `hill`: a built-in 40 m hill under the default airport
  --eye X,Y,Z       camera position, world metres (Z up); default: the scene's runway
                    touchdown view, else an oblique view of its markings
  --target X,Y,Z    point looked at
  --approach M      the approach path's camera M metres before the threshold (3 degree
                    glide slope; instead of --eye and --target)
  --fov DEG         vertical field of view in degrees (default 45)
  --frustum L,R,B,T an off-axis view instead of --fov: the angles in degrees of the left,
                    right, bottom and top edges from the view's axis, negative to the left
                    and below (-60,-20,-15,15 is a left channel of a wide display)
  --reverse-z       reversed depth (1 at the near plane, 0 at infinity) instead of
                    standard depth (0 at the near plane, 1 at infinity)
  --size WxH        image size in pixels (default 1280x720)
  --out FILE.png    output file (written whole or not at all)
  --coverage        write 16-bit greyscale linear coverage of the union of all visible
                    markings instead of colour (0 = none, 65535 = full)
  --premultiplied   write the marking pass's layer alone as 16-bit RGBA: the filled
                    regions with the markings over them, premultiplied linear colour and
                    alpha (their coverage), no ground colour or sky, for compositing
  --path NAME|FILE  render a camera path: approach, taxi, or a path file (lines of
                    TIME EX,EY,EZ TX,TY,TZ [FOV]); with --frames and --out-dir
  --frames N        frames to render along the path, evenly spaced in time
  --out-dir DIR     where the numbered PNGs go (created if missing)
  --time            print the passes' GPU times (timestamp queries)
  --repeat N        render N times and report the median GPU time (default 5 with --time)
  --method NAME     how markings are painted: tarmac (default); seed, the published
                    method as written; brute, tarmac's evaluation of every segment for
                    every pixel (scenes up to 20,000 segments); bitmap, a baked
                    mipmapped texture; empty, a constant
  --texel M         the bitmap's finest texel, metres (default 0.1)
  --brute-force     the same as --method brute
  --cell-size M     grid cell size in metres (default: chosen from the scene)
  --filter-margin M largest footprint half-extent the grid serves, metres (default 2)
  --no-cell-split   keep dense cells whole (they are split into up to 16 x 16 children
                    where that shortens their lists), to compare
  --no-overlap-shares  far away, add every marking's whole ink, also where a later
                    marking paints over it (crossings, lines meeting at a node), to compare
  --every-tile      run the whole marking pass over the whole view, also on the 16x16
                    screen tiles no marking can reach (which otherwise skip it), to
                    compare: the image is the same
  --show-tiles      tint the tiles that skip the lookups (full coverage with --coverage)

Limits: files up to 256 MiB, and 4194304 line points and triangle indices.
Exit codes: 0 success, 2 bad input or usage, 1 internal failure.
)";

// The frame as a PNG, stamped with what rendered it (tarmac compare warns on a mismatch).
PngImage toPng(HeadlessFrame&& f, const std::string& renderer) {
    PngImage img{int(f.width), int(f.height), int(f.channels), int(f.bitDepth), std::move(f.samples), {}};
    stampRenderer(img, version(), renderer);
    return img;
}

} // namespace

int runRender(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kRenderHelp), 0;
    OptionSpec spec{{"--eye", "--target", "--fov", "--size", "--out", "--repeat", "--cell-size", "--filter-margin",
                     "--path", "--frames", "--out-dir", "--airport", "--terrain", "--method", "--texel", "--frustum", "--approach"},
                    {"--coverage", "--premultiplied", "--time", "--brute-force", "--no-cell-split", "--no-overlap-shares", "--reverse-z",
                     "--every-tile", "--show-tiles"}};
    ParsedArgs p = parseArgs(args, spec);
    bool sequence = p.has("--path");
    auto out = p.value("--out");
    auto outDir = p.value("--out-dir");
    if (sequence && (!outDir || !p.has("--frames")))
        throw InputError("render: --path needs --frames N and --out-dir DIR (see --help)");
    if (!sequence && !out) throw InputError("render: --out FILE.png is required (see --help)");
    if (sequence && out) throw InputError("render: --out is for one image; a --path writes to --out-dir");
    if (sequence && (p.has("--eye") || p.has("--target") || p.has("--fov") || p.has("--approach")))
        throw InputError("render: --eye, --target, --approach and --fov do not combine with --path (the path sets the camera)");
    if (p.has("--approach") && (p.has("--eye") || p.has("--target")))
        throw InputError("render: --approach sets the camera: it does not combine with --eye or --target");
    if (p.has("--coverage") && p.has("--premultiplied"))
        throw InputError("render: --coverage and --premultiplied are two outputs: choose one");
    glm::uvec2 size = p.value("--size") ? parseSize("--size", *p.value("--size")) : glm::uvec2(1280, 720);
    int repeats = p.value("--repeat") ? parseCount("--repeat", *p.value("--repeat"), 1, 1000) : (p.has("--time") ? 5 : 1);
    int frames = p.value("--frames") ? parseCount("--frames", *p.value("--frames"), 1, 1000000) : 1;
    if (out) {
        if (extensionOf(*out) != ".png") throw InputError(*out + ": render writes PNG images only (name the file .png)");
        std::filesystem::path dir = std::filesystem::path(*out).parent_path();
        if (!dir.empty() && !std::filesystem::is_directory(dir)) throw InputError(*out + ": directory does not exist");
    }

    Projection projection = projectionOptions(p);
    if (sequence && projection.offAxis) throw InputError("render: --frustum does not combine with --path");
    ReadyScene ready = prepareScene(wrapScene(loadScene(p)), prepareOptions(p));
    const PreparedScene& scene = preparedOf(ready);
    CameraPath path;
    Camera cam = defaultCamera(scene.scene);
    if (auto v = p.value("--approach")) {
        double metres = parseNumber("--approach", *v);
        if (!(metres >= -3000 && metres <= 20000)) throw InputError("--approach: must be -3000 to 20000 m");
        cam = approachCameraAt(scene.scene, metres, cam.fovDeg);
    }
    if (sequence) path = pathByName(*p.value("--path"), scene.scene);
    // The cameras placed for the scene (its default, --approach, the built-in paths) are
    // placed over z = 0: over terrain they keep their heights above the ground.
    const GroundHeight terrain = groundHeights(scene.scene);
    placeOverGround(terrain, cam, &path, p.value("--path"));
    if (!sequence) cam = cameraOptions(p, cam);
    if (sequence) {
        std::error_code ec;
        std::filesystem::create_directories(*outDir, ec);
        if (!std::filesystem::is_directory(*outDir)) throw InputError(*outDir + ": cannot create the output directory");
    }

    MarkingMethod method = p.has("--brute-force") ? MarkingMethod::Brute : MarkingMethod::Tarmac;
    if (auto name = p.value("--method")) {
        auto m = parseMarkingMethod(*name);
        if (!m) throw InputError("render: unknown --method '" + *name + "' (seed, tarmac, brute, bitmap, empty)");
        if (p.has("--brute-force") && *m != MarkingMethod::Brute) throw InputError("render: --brute-force contradicts --method");
        method = *m;
    }
    SceneOptions sceneOptions;
    sceneOptions.method = method;
    if (auto t = p.value("--texel")) {
        if (method != MarkingMethod::Bitmap) throw InputError("render: --texel is the bitmap's: add --method bitmap");
        sceneOptions.bitmapTexel = parseNumber("--texel", *t);
        if (!(sceneOptions.bitmapTexel >= 0.01 && sceneOptions.bitmapTexel <= 100))
            throw InputError("--texel: must be 0.01 to 100 m");
    }

    // The command line hosts the library as any renderer would: its own device, the
    // library's context on it, and its frames recorded through the public API.
    Session session;
    std::unique_ptr<Context> ctx = createHostedContext(session.dev);
    ctx->setScene(ready, sceneOptions);
    SceneInfo info = ctx->sceneInfo();
    // Markings draped on terrain find their ground in its depth: reversed-Z float keeps it
    // precise at 10 km (standard depth would lose metres there).
    if (info.terrain) projection.reversedDepth = true;
    if (info.terrain && method != MarkingMethod::Tarmac && method != MarkingMethod::Brute)
        throw InputError(std::string("render: --method ") + methodName(method) +
                         " paints on the plane z = 0; over terrain only tarmac and brute drape");
    HostedOutput output = p.has("--coverage")        ? HostedOutput::Coverage
                          : p.has("--premultiplied") ? HostedOutput::Premultiplied
                                                     : HostedOutput::Colour;
    const bool paintSky = output == HostedOutput::Colour;
    VkExtent2D extent{size.x, size.y};
    auto viewOf = [&](const Camera& c) {
        ViewDesc v = cameraViewDesc(c, extent, projection, paintSky);
        v.skipEmptyTiles = !p.has("--every-tile");
        v.showSkippedTiles = p.has("--show-tiles");
        return v;
    };
    // Two frames in flight: while the GPU renders one, the CPU writes the last one's PNG.
    FrameLoopSettings settings = hostedLoopSettings(session.dev, *ctx, extent, output, projection.reversedDepth);
    TargetId target = ctx->addTarget(hostedTarget(settings, output));
    Owned<FrameLoop, destroyFrameLoop> loop(session.dev);
    createFrameLoop(session.dev, settings, *loop);
    auto clean = [&] { return session.dev.validation->errors.load() == 0; };
    int code = 0;
    if (!sequence) {
        HeadlessFrame last;
        std::vector<double> ms, ground;
        // Timed, a warm-up frame goes first (the cold one pays the uploads and first touches).
        const bool timed = p.has("--time");
        ReadbackPresenter keepLast([&](uint64_t frame, HeadlessFrame&& f, const PassTimes& t) {
            if (!timed || frame > 0) ms.push_back(t.markingMs), ground.push_back(t.groundMs);
            last = std::move(f);
        });
        ViewDesc view = viewOf(cam);
        for (int i = 0; i < repeats + (timed ? 1 : 0); ++i) renderFrame(*loop, keepLast, recordViews(*ctx, target, *loop, {view}));
        finishFrames(*loop, keepLast);
        if (timed) {
            std::printf("marking pass: median %.3f ms, min %.3f ms over %zu frames after a warm-up at %ux%u (%s, %zu "
                        "segments)\n",
                        median(ms), *std::min_element(ms.begin(), ms.end()), ms.size(), size.x, size.y,
                        methodName(method), info.segments);
            std::printf("ground pass: median %.3f ms (%zu triangles)\n", median(ground), info.groundTriangles);
            if (!info.setting.empty())
                std::printf("%s: %s, preprocessing %.0f ms, GPU bytes %zu\n", methodName(method), info.setting.c_str(),
                            info.preprocessMs, info.gpuBytes);
            // Counted in a frame of its own: the counters' atomics would slow the timed ones.
            ViewDesc counted = view;
            counted.collectStats = true;
            ReadbackPresenter discard([](uint64_t, HeadlessFrame&&, const PassTimes&) {});
            renderFrame(*loop, discard, recordViews(*ctx, target, *loop, {counted}));
            finishFrames(*loop, discard);
            PassStats st = ctx->passStats(lastSlot(*loop));
            std::printf("segments evaluated per pixel: mean %.2f, max %u (over %llu pixels that look up markings; "
                        "%.2f footprint slices each)\n",
                        st.pixels ? double(st.evaluated) / double(st.pixels) : 0.0, st.maxEvaluatedPerPixel,
                        (unsigned long long)st.pixels,
                        st.pixels ? double(st.slices) / double(st.pixels) : 0.0);
            std::printf("segments listed per pixel: mean %.2f, max %u (each listed one is loaded; most are rejected "
                        "before evaluation)\n",
                        st.pixels ? double(st.listed) / double(st.pixels) : 0.0, st.maxListedPerPixel);
            if (st.tiles > 0)
                std::printf("screen tiles a marking may reach: %llu of %llu (%.1f%%; the rest skip the lookups%s), "
                            "%llu of them with the regions whole; filled flat: %llu, listed in %.3f ms of CPU\n",
                            (unsigned long long)st.tilesReached, (unsigned long long)st.tiles,
                            100.0 * double(st.tilesReached) / double(st.tiles),
                            view.skipEmptyTiles ? "" : ", but not with --every-tile", (unsigned long long)st.tilesFillsWhole,
                            (unsigned long long)st.tilesFilled, st.tileListMs);
        }
        code = session.finish(0);
        if (code == 0) writePng(*out, toPng(std::move(last), ctx->deviceName())); // nothing from a faulted run
    } else {
        auto start = std::chrono::steady_clock::now();
        int digits = std::min(9, std::max(4, int(std::to_string(frames - 1).size())));
        ReadbackPresenter writeFiles([&](uint64_t i, HeadlessFrame&& f, const PassTimes&) {
            if (!clean()) return; // nothing from a faulted run
            char name[64];
            std::snprintf(name, sizeof name, "frame_%0*d.png", digits, int(i));
            writePng((std::filesystem::path(*outDir) / name).string(), toPng(std::move(f), ctx->deviceName()));
            printProgress(int(i) + 1, frames, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                          "frames", true);
        });
        for (int i = 0; i < frames && clean(); ++i) {
            double t = frames > 1 ? path.duration() * i / (frames - 1) : 0.0;
            Camera c = evaluatePath(path, path.keys.front().time + t, pathEyeFloor(terrain));
            renderFrame(*loop, writeFiles, recordViews(*ctx, target, *loop, {viewOf(c)}));
        }
        finishFrames(*loop, writeFiles);
        code = session.finish(0);
        if (code == 0) std::printf("%d frames of the %s path written to %s\n", frames, path.name.c_str(), outDir->c_str());
    }
    return code;
}

} // namespace tarmac
