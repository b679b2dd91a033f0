// `tarmac view`: a GLFW window presenting the same offscreen frame that headless
// rendering produces (the same frame loop, through tarmac's API), blitted to the swapchain.
#pragma once
#include <optional>
#include <string>

#include "camera/camera.h"
#include "camera/camera_path.h"
#include "host/hosting.h"

namespace tarmac {

struct ViewOptions {
    glm::uvec2 size{1280, 720};
    bool fullscreen = false;
    bool vsync = true;
    // Scripted mode (frames > 0): run that many frames along `path` (or at `fixed`),
    // optionally resizing the window half way, then write the last frame and exit.
    int frames = 0;
    std::optional<CameraPath> path;
    std::optional<Camera> fixed;
    std::string screenshot;
    std::optional<glm::uvec2> resizeTo;
    Projection projection; // --frustum, --reverse-z
    GroundHeight ground;   // over terrain: its heights (the flight keeps above them)
};

// Whether a window can be opened at all (a display is set and GLFW can reach it); on
// failure `why` says what is missing.
bool displayAvailable(std::string& why);

// Runs the window until Esc (or the script ends). Returns the exit code.
int runViewer(const ReadyScene& scene, const ViewOptions& options);

} // namespace tarmac
