// The Vulkan session of one command: owns the device, prints the device, driver and
// validation state, and turns validation errors into an internal failure.
#pragma once
#include "gpu/device.h"

namespace tarmac {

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
