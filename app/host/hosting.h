// tarmac's command line as a host of its own library: the CLI's device handed to a
// tarmac::Context, its cameras as view and projection matrices, and its frame loop's
// frames recorded through the public API alone.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "gpu/device.h"
#include "render/frame_loop.h"
#include "tarmac/tarmac.h"

namespace tarmac {

const char* methodName(MarkingMethod m);
std::optional<MarkingMethod> parseMarkingMethod(const std::string& name);
constexpr MarkingMethod kAllMarkingMethods[] = {MarkingMethod::Seed, MarkingMethod::Tarmac, MarkingMethod::Brute,
                                                MarkingMethod::Bitmap, MarkingMethod::Empty};

// A context on the CLI's own device (gpu/device.h enables what the library needs).
std::unique_ptr<Context> createHostedContext(const Device& dev);

// How the CLI's cameras project: symmetric from --fov, or the --frustum edges (degrees).
struct Projection {
    bool reversedDepth = false;
    bool offAxis = false;
    double left = 0, right = 0, bottom = 0, top = 0; // --frustum L,R,B,T
};

// The camera's view over the whole extent.
ViewDesc cameraViewDesc(const Camera& cam, VkExtent2D extent, const Projection& projection, bool paintSky = true);

// What the CLI's frames hold: the picture (8-bit sRGB, markings over the ground and sky),
// the union's coverage (16-bit grey), or the markings alone as premultiplied linear
// colour and alpha (16-bit RGBA, alpha their coverage), for a host's compositing and for
// measuring colour against the reference.
enum class HostedOutput { Colour, Coverage, Premultiplied };

// The frame loop's settings for a context's scene: the output's format, the clear colour
// (the scene's ground colour, coverage 0, or transparent), multisampling where the scene
// has raised geometry, and the depth convention. Over terrain the markings drape on the
// ground the loop draws: depth with a stencil bit for the ground, read by the marking
// rendering, single-sampled, the sky's colour as the clear colour.
FrameLoopSettings hostedLoopSettings(const Device& dev, const Context& ctx, VkExtent2D extent, HostedOutput output,
                                     bool reversedDepth);
// The context's target matching those settings.
TargetDesc hostedTarget(const FrameLoopSettings& s, HostedOutput output);

// Records the views into the frame loop's frame: beginFrame, the scene's ground, the
// markings, endFrame. Where the loop drapes, the views drape on its slot's ground depth.
FrameRecorder recordViews(Context& ctx, TargetId target, const FrameLoop& loop, std::vector<ViewDesc> views);

} // namespace tarmac
