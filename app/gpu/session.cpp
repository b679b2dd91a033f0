#include "gpu/session.h"

#include <cstdio>

namespace tarmac {

Session::Session(const DeviceOptions& options) {
    try {
        createDevice(dev, options);
    } catch (...) {
        destroyDevice(dev); // a constructor that throws runs no destructor: the instance and messenger go here
        throw;
    }
    std::fprintf(stderr, "device: %s\n", deviceIdentity(dev).c_str());
    std::fprintf(stderr, "validation layer: %s\n", dev.validationActive ? "active" : "not loaded");
}

Session::~Session() { destroyDevice(dev); }

int Session::finish(int code) const {
    int errors = dev.validation->errors.load();
    if (dev.validationActive) std::fprintf(stderr, "validation errors: %d\n", errors);
    if (errors > 0) {
        std::fprintf(stderr, "tarmac: %d validation error(s)\n", errors);
        return 1;
    }
    return code;
}

} // namespace tarmac
