#include "window/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gpu/barriers.h"
#include "gpu/session.h"
#include "render/frame.h"
#include "render/readback.h"
#include "scene/image_io.h"
#include "window/overlay.h"
#include "window/swapchain.h"
#include "gpu/vk_check.h"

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

// A free-flying camera: position, heading and pitch in degrees.
struct Flight {
    glm::dvec3 eye{0, 0, 10};
    double yaw = 0, pitch = 0, fov = 45, speed = 20;

    Camera camera() const {
        double y = yaw * M_PI / 180, p = pitch * M_PI / 180;
        glm::dvec3 dir{std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p)};
        return Camera{eye, eye + 100.0 * dir, fov};
    }
    void set(const Camera& c) {
        glm::dvec3 d = glm::normalize(c.target - c.eye);
        eye = c.eye;
        yaw = std::atan2(d.y, d.x) * 180 / M_PI;
        pitch = std::asin(std::clamp(d.z, -1.0, 1.0)) * 180 / M_PI;
        fov = c.fovDeg;
    }
    // Never below the ground or in NaN; the look direction never quite vertical.
    void keepSane(const Camera& fallback) {
        if (!(std::isfinite(eye.x) && std::isfinite(eye.y) && std::isfinite(eye.z) && std::isfinite(yaw) &&
              std::isfinite(pitch)))
            set(fallback);
        eye.z = std::max(eye.z, kEyeHeightFloor);
        pitch = std::clamp(pitch, -89.9, 89.9);
        yaw = std::remainder(yaw, 360.0);
        speed = std::clamp(speed, 0.5, 5000.0);
    }
};

struct Viewer {
    const PreparedScene& scene;
    ViewOptions options;
    GLFWwindow* window = nullptr;
    Session* session = nullptr;
    Renderer renderer;
    Overlay overlay;
    Swapchain swapchain;
    FrameTarget targets[kFramesInFlight];
    Buffer readback;
    VkCommandBuffer commands[kFramesInFlight]{};
    VkFence fences[kFramesInFlight]{};
    VkSemaphore acquired[kFramesInFlight]{};
    bool slotUsed[kFramesInFlight]{};
    bool resized = false, showHelp = false, playing = false;
    double playTime = 0;
    Flight flight;
    Camera presets[3];
    CameraPath approach;
    double lastX = 0, lastY = 0;
    bool dragging = false;
    int screenshots = 0;
    bool screenshotRequested = false;
    double gpuMs = 0;

    explicit Viewer(const PreparedScene& s, const ViewOptions& o) : scene(s), options(o) {}
};

Viewer& self(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    Viewer& v = self(w);
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    case GLFW_KEY_1: v.flight.set(v.presets[0]), v.playing = false; break;
    case GLFW_KEY_2: v.flight.set(v.presets[1]), v.playing = false; break;
    case GLFW_KEY_3: v.flight.set(v.presets[2]), v.playing = false; break;
    case GLFW_KEY_R: v.flight.set(v.presets[0]), v.flight.speed = 20, v.playing = false; break;
    case GLFW_KEY_P: v.playing = !v.playing, v.playTime = 0; break;
    case GLFW_KEY_H: v.showHelp = !v.showHelp; break;
    case GLFW_KEY_F12: v.screenshotRequested = true; break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: v.flight.speed *= 1.5; break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: v.flight.speed /= 1.5; break;
    default: break;
    }
}

void onScroll(GLFWwindow* w, double, double dy) { self(w).flight.speed *= std::pow(1.25, dy); }
void onFramebufferSize(GLFWwindow* w, int, int) { self(w).resized = true; }

void onMouseButton(GLFWwindow* w, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    Viewer& v = self(w);
    v.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(w, &v.lastX, &v.lastY);
}

void onCursor(GLFWwindow* w, double x, double y) {
    Viewer& v = self(w);
    if (v.dragging) {
        v.flight.yaw -= 0.15 * (x - v.lastX);
        v.flight.pitch -= 0.15 * (y - v.lastY);
        v.playing = false;
    }
    v.lastX = x, v.lastY = y;
}

void fly(Viewer& v, double dt) {
    auto held = [&](int key) { return glfwGetKey(v.window, key) == GLFW_PRESS; };
    Camera c = v.flight.camera();
    glm::dvec3 forward = glm::normalize(c.target - c.eye);
    glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
    glm::dvec3 move(0);
    if (held(GLFW_KEY_W)) move += forward;
    if (held(GLFW_KEY_S)) move -= forward;
    if (held(GLFW_KEY_D)) move += right;
    if (held(GLFW_KEY_A)) move -= right;
    if (held(GLFW_KEY_E)) move.z += 1;
    if (held(GLFW_KEY_Q)) move.z -= 1;
    if (glm::length(move) > 0) {
        double fast = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT) ? 5 : 1;
        v.flight.eye += glm::normalize(move) * v.flight.speed * fast * dt;
        v.playing = false;
    }
}

void createTargets(Viewer& v) {
    const Device& dev = v.session->dev;
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        v.targets[i] = createFrameTarget(dev, v.renderer, v.swapchain.extent, kColorFormat);
        bindFrameTarget(dev, v.renderer, i, v.targets[i]);
    }
    v.readback = createHostBuffer(dev, VkDeviceSize(v.swapchain.extent.width) * v.swapchain.extent.height * 4,
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void destroyTargets(Viewer& v) {
    destroyBuffer(v.session->dev, v.readback);
    for (FrameTarget& t : v.targets) destroyFrameTarget(v.session->dev, t);
}

// Re-creates the swapchain and the targets for the framebuffer's size; while minimised
// (a zero-sized framebuffer) it waits for the window to come back.
void recreate(Viewer& v) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(v.window, &w, &h);
    while ((w == 0 || h == 0) && !glfwWindowShouldClose(v.window)) {
        glfwWaitEvents();
        glfwGetFramebufferSize(v.window, &w, &h);
    }
    if (w == 0 || h == 0) return;
    VK_CHECK(vkDeviceWaitIdle(v.session->dev.device));
    destroyTargets(v);
    createSwapchain(v.session->dev, {uint32_t(w), uint32_t(h)}, v.options.vsync, v.swapchain);
    createTargets(v);
    v.resized = false;
}

// One frame into `slot`. With `screenshotPath` the frame is also read back and written.
// Returns false when the swapchain had to be re-created instead.
bool drawFrame(Viewer& v, uint32_t slot, const Camera& cam, const std::string& screenshotPath) {
    const Device& dev = v.session->dev;
    VK_CHECK(vkWaitForFences(dev.device, 1, &v.fences[slot], VK_TRUE, UINT64_MAX));
    if (v.slotUsed[slot]) v.gpuMs = framePassTimes(dev, v.renderer, slot).markingMs;
    uint32_t index = 0;
    VkResult acquire = vkAcquireNextImageKHR(dev.device, v.swapchain.swapchain, UINT64_MAX, v.acquired[slot],
                                             VK_NULL_HANDLE, &index);
    if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
        recreate(v);
        return false;
    }
    if (acquire != VK_SUBOPTIMAL_KHR) VK_CHECK(acquire);
    VK_CHECK(vkResetFences(dev.device, 1, &v.fences[slot]));

    const FrameTarget& target = v.targets[slot];
    VkCommandBuffer cmd = v.commands[slot];
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    recordFrame(cmd, v.renderer, slot, frameUniforms(v.renderer, cam, target.extent, gpu::kOutputColor), target);
    if (v.showHelp) recordOverlay(cmd, v.overlay, slot, target);
    if (!screenshotPath.empty()) recordReadback(cmd, target, v.readback);
    VkImage image = v.swapchain.images[index];
    // The acquire semaphore is waited on at the transfer stage, before this transition.
    transition(cmd, {{image, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL}});
    VkImageBlit blit{};
    blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[1] = {int32_t(target.extent.width), int32_t(target.extent.height), 1};
    blit.dstOffsets[1] = {int32_t(v.swapchain.extent.width), int32_t(v.swapchain.extent.height), 1};
    vkCmdBlitImage(cmd, target.output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
    // The transition to PRESENT_SRC must happen before the present semaphore is signalled:
    // its destination stage is the signal's stage, so the two chain.
    transition(cmd, {{image, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE,
                      VK_IMAGE_LAYOUT_PRESENT_SRC_KHR}});
    VK_CHECK(vkEndCommandBuffer(cmd));

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = v.acquired[slot];
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = v.swapchain.presentReady[index];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.waitSemaphoreInfoCount = 1;
    si.pWaitSemaphoreInfos = &wait;
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    si.signalSemaphoreInfoCount = 1;
    si.pSignalSemaphoreInfos = &signal;
    VK_CHECK(vkQueueSubmit2(dev.queue, 1, &si, v.fences[slot]));
    v.slotUsed[slot] = true;

    VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    pi.waitSemaphoreCount = 1;
    pi.pWaitSemaphores = &v.swapchain.presentReady[index];
    pi.swapchainCount = 1;
    pi.pSwapchains = &v.swapchain.swapchain;
    pi.pImageIndices = &index;
    VkResult present = vkQueuePresentKHR(dev.queue, &pi);

    if (!screenshotPath.empty()) {
        VK_CHECK(vkWaitForFences(dev.device, 1, &v.fences[slot], VK_TRUE, UINT64_MAX));
        HeadlessFrame f = readbackFrame(v.readback, target.extent, false);
        writePng(screenshotPath, PngImage{int(f.width), int(f.height), 4, 8, std::move(f.samples)});
    }
    if (present == VK_ERROR_OUT_OF_DATE_KHR || present == VK_SUBOPTIMAL_KHR || acquire == VK_SUBOPTIMAL_KHR || v.resized)
        recreate(v);
    else
        VK_CHECK(present);
    return true;
}

void setup(Viewer& v) {
    const Device& dev = v.session->dev;
    createRenderer(dev, v.scene, v.renderer);
    createOverlay(dev, v.overlay);
    int w, h;
    glfwGetFramebufferSize(v.window, &w, &h);
    createSwapchain(dev, {uint32_t(std::max(w, 1)), uint32_t(std::max(h, 1))}, v.options.vsync, v.swapchain);
    createTargets(v);
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = dev.commandPool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = kFramesInFlight;
    VK_CHECK(vkAllocateCommandBuffers(dev.device, &ai, v.commands));
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        VK_CHECK(vkCreateFence(dev.device, &fi, nullptr, &v.fences[i]));
        VK_CHECK(vkCreateSemaphore(dev.device, &si, nullptr, &v.acquired[i]));
    }
}

void teardown(Viewer& v) {
    const Device& dev = v.session->dev;
    vkDeviceWaitIdle(dev.device);
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        vkDestroySemaphore(dev.device, v.acquired[i], nullptr);
        vkDestroyFence(dev.device, v.fences[i], nullptr);
    }
    vkFreeCommandBuffers(dev.device, dev.commandPool, kFramesInFlight, v.commands);
    destroyTargets(v);
    destroySwapchain(dev, v.swapchain);
    destroyOverlay(dev, v.overlay);
    destroyRenderer(dev, v.renderer);
}

std::string status(const Viewer& v, double frameMs) {
    Camera c = v.flight.camera();
    char buf[256];
    std::snprintf(buf, sizeof buf, "tarmac  |  %.1f ms (markings %.1f ms GPU)  |  %.1f m above ground  |  (%.0f, %.0f, %.1f)  |  %.0f m/s%s",
                  frameMs, v.gpuMs, c.eye.z, c.eye.x, c.eye.y, c.eye.z, v.flight.speed, v.playing ? "  |  approach" : "");
    return buf;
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

int runViewer(const PreparedScene& scene, const ViewOptions& options) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) throw InputError("view: cannot open the display: " + glfwLastError + "; render headless with `tarmac render`");
    Viewer v(scene, options);
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWmonitor* monitor = options.fullscreen ? glfwGetPrimaryMonitor() : nullptr;
    int w = int(options.size.x), h = int(options.size.y);
    if (monitor) {
        const GLFWvidmode* mode = glfwGetVideoMode(monitor);
        w = mode->width, h = mode->height;
    }
    v.window = glfwCreateWindow(w, h, "tarmac", monitor, nullptr);
    if (!v.window) {
        glfwTerminate();
        throw InputError("view: cannot create a window: " + glfwLastError);
    }
    glfwSetWindowUserPointer(v.window, &v);
    glfwSetKeyCallback(v.window, onKey);
    glfwSetScrollCallback(v.window, onScroll);
    glfwSetFramebufferSizeCallback(v.window, onFramebufferSize);
    glfwSetMouseButtonCallback(v.window, onMouseButton);
    glfwSetCursorPosCallback(v.window, onCursor);

    uint32_t count = 0;
    const char** required = glfwGetRequiredInstanceExtensions(&count);
    DeviceOptions deviceOptions;
    deviceOptions.instanceExtensions.assign(required, required + count);
    deviceOptions.makeSurface = [&](VkInstance instance) {
        VkSurfaceKHR surface;
        VK_CHECK(glfwCreateWindowSurface(instance, v.window, nullptr, &surface));
        return surface;
    };
    int code = 0;
    {
        Session session(deviceOptions);
        v.session = &session;
        setup(v);
        v.approach = approachPath(scene.scene);
        v.presets[0] = defaultCamera(scene.scene);
        v.presets[1] = v.approach.keys.size() > 3 ? v.approach.keys[3].camera : v.presets[0];
        glm::dvec2 lo, hi;
        sceneBounds(scene.scene, lo, hi);
        glm::dvec2 mid = 0.5 * (lo + hi);
        double height = std::max(50.0, 0.6 * std::max(hi.x - lo.x, hi.y - lo.y));
        v.presets[2] = Camera{glm::dvec3(mid, height), glm::dvec3(mid, 0), 45};
        v.flight.set(options.fixed ? *options.fixed : v.presets[0]);
        setOverlayText(v.overlay, 0, kHelp);
        setOverlayText(v.overlay, 1, kHelp);

        auto last = std::chrono::steady_clock::now();
        double titleAge = 1;
        uint32_t slot = 0;
        for (int frame = 0; !glfwWindowShouldClose(v.window); ++frame) {
            glfwPollEvents();
            auto now = std::chrono::steady_clock::now();
            double dt = std::min(0.25, std::chrono::duration<double>(now - last).count());
            last = now;
            bool scripted = options.frames > 0;
            Camera cam;
            std::string shot;
            if (scripted) {
                if (frame >= options.frames) break;
                double t = options.frames > 1 ? double(frame) / (options.frames - 1) : 1.0;
                cam = options.path ? evaluatePath(*options.path, options.path->keys.front().time + t * options.path->duration())
                                   : *options.fixed;
                if (options.resizeTo && frame == options.frames / 2)
                    glfwSetWindowSize(v.window, int(options.resizeTo->x), int(options.resizeTo->y));
                if (frame == options.frames - 1) shot = options.screenshot;
            } else {
                if (v.playing) {
                    v.playTime += dt;
                    v.flight.set(evaluatePath(v.approach, v.playTime));
                    if (v.playTime > v.approach.duration()) v.playing = false;
                } else {
                    fly(v, dt);
                }
                v.flight.keepSane(v.presets[0]);
                cam = v.flight.camera();
                if (v.screenshotRequested) {
                    shot = "tarmac-screenshot-" + std::to_string(++v.screenshots) + ".png";
                    v.screenshotRequested = false;
                }
            }
            if (!drawFrame(v, slot, cam, shot)) {
                --frame; // the swapchain was re-created: the same frame again
                continue;
            }
            if (!shot.empty()) std::printf("screenshot: %s\n", shot.c_str());
            slot = (slot + 1) % kFramesInFlight;
            titleAge += dt;
            if (titleAge > 0.25) {
                glfwSetWindowTitle(v.window, status(v, dt * 1000).c_str());
                titleAge = 0;
            }
            if (session.dev.validation->errors.load() > 0 && scripted) break;
        }
        teardown(v);
        code = session.finish(0);
    }
    glfwDestroyWindow(v.window);
    glfwTerminate();
    return code;
}

} // namespace tarmac
