// What the subcommands share: the Vulkan session with its validation verdict, scene and
// grid options, and the camera options.
#pragma once
#include <string>
#include <vector>

#include "camera.h"
#include "cli.h"
#include "device.h"
#include "gpu_scene.h"

namespace tarmac {

bool wantsHelp(const std::vector<std::string>& args);

// SCENE (at most one positional argument), or the built-in default airport.
Scene loadScene(const ParsedArgs& p);
GridOptions gridOptions(const ParsedArgs& p);

// An oblique view of the scene's markings from the south-west.
Camera defaultCamera(const PreparedScene& s);
// --eye, --target, --fov over `base`; throws InputError when unusable.
Camera cameraOptions(const ParsedArgs& p, Camera base);

// Owns the device; prints the device, driver and validation state on stderr.
struct Session {
    Device dev;
    explicit Session(const DeviceOptions& options = {});
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;
    // Validation errors make the run an internal failure (exit 1), whatever else went right.
    int finish(int code) const;
};

} // namespace tarmac
