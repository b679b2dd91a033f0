#include "window/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "camera/flight.h"
#include "api/bridge.h"
#include "gpu/owner.h"
#include "gpu/session.h"
#include "gpu/vk_check.h"
#include "render/frame_loop.h"
#include "window/overlay.h"
#include "window/swapchain_presenter.h"

namespace tarmac {

namespace {

std::string glfwLastError;
void onGlfwError(int, const char* text) { glfwLastError = text; }

const char* kHelp = "tarmac view\n"
                    "W/S  forward/back    A/D  strafe    Q/E  down/up\n"
                    "drag the mouse to look    scroll or +/-  speed    Shift  fast\n"
                    "1  touchdown view    2  approach view    3  top view\n"
                    "P  play the approach path    R  reset\n"
                    "F12  screenshot    H  this help    Esc  quit";

// What the GLFW callbacks reach through the window's user pointer: the flight model,
// the presenter (help overlay, screenshots, resizes) and the mouse drag.
struct WindowInput {
    Flight& flight;
    SwapchainPresenter* presenter = nullptr;
    double lastX = 0, lastY = 0;
    bool dragging = false;
    bool screenshotRequested = false;
};

WindowInput& input(GLFWwindow* w) { return *static_cast<WindowInput*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    WindowInput& in = input(w);
    auto command = [&](FlightCommand c) { applyFlightCommand(in.flight, c); };
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    case GLFW_KEY_1: command(FlightCommand::TouchdownView); break;
    case GLFW_KEY_2: command(FlightCommand::ApproachView); break;
    case GLFW_KEY_3: command(FlightCommand::TopView); break;
    case GLFW_KEY_R: command(FlightCommand::Reset); break;
    case GLFW_KEY_P: command(FlightCommand::TogglePlayback); break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: command(FlightCommand::Faster); break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: command(FlightCommand::Slower); break;
    case GLFW_KEY_H:
        if (in.presenter) in.presenter->showOverlay = !in.presenter->showOverlay;
        break;
    case GLFW_KEY_F12: in.screenshotRequested = true; break;
    default: break;
    }
}

void onScroll(GLFWwindow* w, double, double dy) { scrollSpeed(input(w).flight, dy); }

void onFramebufferSize(GLFWwindow* w, int, int) {
    if (SwapchainPresenter* p = input(w).presenter) p->markResized();
}

void onMouseButton(GLFWwindow* w, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    WindowInput& in = input(w);
    in.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(w, &in.lastX, &in.lastY);
}

void onCursor(GLFWwindow* w, double x, double y) {
    WindowInput& in = input(w);
    if (in.dragging) dragLook(in.flight, x - in.lastX, y - in.lastY);
    in.lastX = x, in.lastY = y;
}

FlightKeys heldKeys(GLFWwindow* w) {
    auto held = [&](int key) { return glfwGetKey(w, key) == GLFW_PRESS; };
    FlightKeys k;
    k.forward = held(GLFW_KEY_W), k.back = held(GLFW_KEY_S);
    k.right = held(GLFW_KEY_D), k.left = held(GLFW_KEY_A);
    k.up = held(GLFW_KEY_E), k.down = held(GLFW_KEY_Q);
    k.fast = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT);
    return k;
}

// The framebuffer's size; while minimised (zero-sized) it waits for the window to come
// back, or to close (then zero).
VkExtent2D framebufferExtent(GLFWwindow* window) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    while ((w == 0 || h == 0) && !glfwWindowShouldClose(window)) {
        glfwWaitEvents();
        glfwGetFramebufferSize(window, &w, &h);
    }
    return {uint32_t(w), uint32_t(h)};
}

std::string status(const Flight& f, double frameMs, double gpuMs) {
    Camera c = flightCamera(f);
    char buf[256];
    std::snprintf(buf, sizeof buf, "tarmac  |  %.1f ms (markings %.1f ms GPU)  |  %.1f m above ground  |  (%.0f, %.0f, %.1f)  |  %.0f m/s%s",
                  frameMs, gpuMs, c.eye.z, c.eye.x, c.eye.y, c.eye.z, f.speed, f.playing ? "  |  approach" : "");
    return buf;
}

// The frames until Esc, or the script's frames.
void run(GLFWwindow* window, const ViewOptions& options, const Device& dev, Context& ctx, TargetId target, FrameLoop& loop,
         SwapchainPresenter& presenter, WindowInput& in) {
    auto last = std::chrono::steady_clock::now();
    double titleAge = 1;
    int screenshots = 0;
    const bool scripted = options.frames > 0;
    for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
        glfwPollEvents();
        auto now = std::chrono::steady_clock::now();
        double dt = std::min(0.25, std::chrono::duration<double>(now - last).count());
        last = now;
        Camera cam;
        if (scripted) {
            if (frame >= options.frames) break;
            cam = scriptedCamera(options.path, options.fixed.value_or(Camera{}), frame, options.frames, options.ground);
            if (options.resizeTo && frame == options.frames / 2)
                glfwSetWindowSize(window, int(options.resizeTo->x), int(options.resizeTo->y));
            if (frame == options.frames - 1) presenter.screenshot = options.screenshot;
        } else {
            advanceFlight(in.flight, heldKeys(window), dt);
            cam = flightCamera(in.flight);
            if (in.screenshotRequested) {
                presenter.screenshot = "tarmac-screenshot-" + std::to_string(++screenshots) + ".png";
                in.screenshotRequested = false;
            }
        }
        if (presenter.needsRecreate()) {
            finishFrames(loop, presenter); // their screenshots still come from the old targets
            VkExtent2D size = framebufferExtent(window);
            if (size.width == 0) break; // closed while minimised
            presenter.recreate(size);
            resizeFrameLoop(loop, presenter, presenter.extent());
        }
        VkExtent2D extent = frameExtent(loop);
        ViewDesc view = cameraViewDesc(cam, extent, options.projection);
        if (!renderFrame(loop, presenter, recordViews(ctx, target, loop, {view}))) {
            --frame; // the swapchain was out of date: the same frame again once re-created
            continue;
        }
        titleAge += dt;
        if (titleAge > 0.25) {
            glfwSetWindowTitle(window, status(in.flight, dt * 1000, presenter.markingMs).c_str());
            titleAge = 0;
        }
        if (scripted && dev.validation->errors.load() > 0) break;
    }
    finishFrames(loop, presenter);
}

} // namespace

bool displayAvailable(std::string& why) {
    const char* x = std::getenv("DISPLAY");
    const char* wl = std::getenv("WAYLAND_DISPLAY");
    if ((!x || !*x) && (!wl || !*wl)) {
        why = "no display (DISPLAY is not set)";
        return false;
    }
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
        why = "cannot open the display: " + glfwLastError;
        return false;
    }
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        why = "the display has no Vulkan window support";
        return false;
    }
    glfwTerminate();
    return true;
}

int runViewer(const ReadyScene& ready, const ViewOptions& options) {
    const PreparedScene& scene = preparedOf(ready);
    // Every owner below cleans up on every way out, in reverse order: the frame loop and
    // presenter (after the GPU is idle), overlay, renderer, device, window, GLFW.
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) throw InputError("view: cannot open the display: " + glfwLastError + "; render headless with `tarmac render`");
    ScopeExit terminate([] { glfwTerminate(); });
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWmonitor* monitor = options.fullscreen ? glfwGetPrimaryMonitor() : nullptr;
    int w = int(options.size.x), h = int(options.size.y);
    if (monitor) {
        const GLFWvidmode* mode = glfwGetVideoMode(monitor);
        w = mode->width, h = mode->height;
    }
    GLFWwindow* window = glfwCreateWindow(w, h, "tarmac", monitor, nullptr);
    if (!window) throw InputError("view: cannot create a window: " + glfwLastError);
    ScopeExit closeWindow([&] { glfwDestroyWindow(window); });

    Flight flight = createFlight(scene.scene, options.fixed, options.ground);
    WindowInput in{flight};
    glfwSetWindowUserPointer(window, &in);
    glfwSetKeyCallback(window, onKey);
    glfwSetScrollCallback(window, onScroll);
    glfwSetFramebufferSizeCallback(window, onFramebufferSize);
    glfwSetMouseButtonCallback(window, onMouseButton);
    glfwSetCursorPosCallback(window, onCursor);

    uint32_t count = 0;
    const char** required = glfwGetRequiredInstanceExtensions(&count);
    DeviceOptions deviceOptions;
    deviceOptions.instanceExtensions.assign(required, required + count);
    deviceOptions.makeSurface = [&](VkInstance instance) {
        VkSurfaceKHR surface;
        VK_CHECK(glfwCreateWindowSurface(instance, window, nullptr, &surface));
        return surface;
    };
    Session session(deviceOptions);
    const Device& dev = session.dev;
    {
        std::unique_ptr<Context> ctx = createHostedContext(dev);
        ctx->setScene(ready);
        Owned<Overlay, destroyOverlay> overlay(dev);
        createOverlay(dev, *overlay);
        for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) setOverlayText(*overlay, slot, kHelp);
        int fw, fh;
        glfwGetFramebufferSize(window, &fw, &fh);
        SwapchainPresenter presenter(dev, *overlay, {uint32_t(std::max(fw, 1)), uint32_t(std::max(fh, 1))}, options.vsync);
        in.presenter = &presenter;
        ScopeExit detach([&] { in.presenter = nullptr; }); // no callback reaches a destroyed presenter
        // Over terrain the markings find their ground in its depth: reversed-Z float.
        ViewOptions viewing = options;
        if (ctx->sceneInfo().terrain) viewing.projection.reversedDepth = true;
        FrameLoopSettings settings =
            hostedLoopSettings(dev, *ctx, presenter.extent(), HostedOutput::Colour, viewing.projection.reversedDepth);
        TargetId target = ctx->addTarget(hostedTarget(settings, HostedOutput::Colour));
        Owned<FrameLoop, destroyFrameLoop> loop(dev);
        createFrameLoop(dev, settings, *loop);
        run(window, viewing, dev, *ctx, target, *loop, presenter, in);
    }
    return session.finish(0); // counts what the owners' destruction reported as well
}

} // namespace tarmac
