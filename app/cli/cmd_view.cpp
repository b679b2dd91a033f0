#include <cstdio>

#include "api/bridge.h"
#include "cli/command_setup.h"
#include "cli/commands.h"
#include "cli/video.h"
#include "window/viewer.h"

namespace tarmac {

namespace {

const char* kViewHelp = R"(usage: tarmac view [SCENE] [options]

Flies through SCENE (glTF, or an X-Plane apt.dat with --airport ICAO; the built-in default
airport when omitted) in a window that shows the same offscreen frame as headless
rendering.

  --airport ICAO     the airport to open from an apt.dat SCENE
  --terrain FILE     a glTF file whose triangles are the ground: markings and regions
                     drape onto it (x east, y north, z up, metres, in the scene's frame);
                     `hill`: a built-in 40 m hill under the default airport
  --size WxH         window size (default 1280x720)
  --fullscreen       fill the primary monitor
  --no-vsync         present without waiting for vertical blank where possible
  --eye X,Y,Z --target X,Y,Z --fov DEG   start (or, scripted, stay) at this camera
  --frustum L,R,B,T  an off-axis view instead of --fov (see `tarmac render --help`)
  --reverse-z        reversed depth instead of standard depth

Controls: W/S forward/back, A/D strafe, Q/E down/up, drag the mouse to look, scroll or
+/- for speed, Shift fast; 1 touchdown view, 2 approach view, 3 top view; P plays the
approach path; R resets; F12 writes a screenshot PNG; H toggles help; Esc quits. The
title shows frame time, height above ground and the camera position.

Scripted (tests, demos):
  --path NAME|FILE   approach, taxi or a path file (see `tarmac render --help`)
  --frames N         run N frames along the path (or at --eye/--target), then exit 0
  --screenshot FILE  write the last frame
  --resize-to WxH    resize the window half way through the script

Without a display, view says so and exits 2: use `tarmac render` instead.
)";

const char* kDemoHelp = R"(usage: tarmac demo [--frames N] [--out-dir DIR]

The main job: opens the window on the default airport when a display is there; otherwise
renders the default airport's approach path headless (N frames, default 96) into DIR
(default tarmac-approach), encodes them as one video, DIR/approach.mp4 (24 frames per
second, with ffmpeg), and says where they went.
)";

} // namespace

int runView(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kViewHelp), 0;
    OptionSpec spec{{"--size", "--eye", "--target", "--fov", "--path", "--frames", "--screenshot", "--resize-to",
                     "--cell-size", "--filter-margin", "--airport", "--terrain", "--frustum"},
                    {"--fullscreen", "--no-vsync", "--no-cell-split", "--reverse-z"}};
    ParsedArgs p = parseArgs(args, spec);
    std::string why;
    if (!displayAvailable(why)) throw InputError("view: " + why + "; render headless with `tarmac render` instead");
    ViewOptions o;
    if (auto v = p.value("--size")) o.size = parseSize("--size", *v);
    o.fullscreen = p.has("--fullscreen");
    o.vsync = !p.has("--no-vsync");
    if (auto v = p.value("--frames")) o.frames = parseCount("--frames", *v, 1, 1000000);
    if (auto v = p.value("--screenshot")) o.screenshot = *v;
    if (auto v = p.value("--resize-to")) o.resizeTo = parseSize("--resize-to", *v);
    if ((p.has("--path") || p.has("--screenshot") || p.has("--resize-to")) && o.frames == 0)
        throw InputError("view: --path, --screenshot and --resize-to are for scripted runs: add --frames N");
    o.projection = projectionOptions(p);
    ReadyScene ready = prepareScene(wrapScene(loadScene(p)), prepareOptions(p));
    const Scene& scene = preparedOf(ready).scene;
    // Over terrain the presets, the built-in paths and the flight keep above the ground.
    o.ground = groundHeights(scene);
    Camera start = defaultCamera(scene);
    if (auto v = p.value("--path")) o.path = pathByName(*v, scene);
    placeOverGround(o.ground, start, o.path ? &*o.path : nullptr, p.value("--path"));
    if (p.has("--eye") || p.has("--target") || p.has("--fov") || (o.frames > 0 && !o.path))
        o.fixed = cameraOptions(p, start);
    return runViewer(ready, o);
}

int runDemo(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kDemoHelp), 0;
    ParsedArgs p = parseArgs(args, {{"--frames", "--out-dir"}, {}});
    if (!p.positional.empty()) throw InputError("demo: takes no SCENE (it shows the default airport)");
    std::string why;
    if (displayAvailable(why)) return runView({});
    std::string frames = p.value("--frames").value_or("96"), dir = p.value("--out-dir").value_or("tarmac-approach");
    std::fprintf(stderr, "tarmac demo: %s, so the approach path is rendered headless instead\n", why.c_str());
    int code = runRender({"--path", "approach", "--frames", frames, "--out-dir", dir});
    if (code != 0) return code;
    std::string video = dir + "/approach.mp4";
    encodeVideo(dir, video, 24);
    std::printf("the approach as one video: %s\n", video.c_str());
    return 0;
}

} // namespace tarmac
