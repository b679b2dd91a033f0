#include "command_common.h"

#include <algorithm>
#include <cstdio>

#include "builtin_scene.h"
#include "gltf_loader.h"

namespace tarmac {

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

Camera defaultCamera(const PreparedScene& s) {
    Camera cam;
    if (!s.scene.runways.empty()) {
        // A scene that says where its runway is: the touchdown view of its first end.
        const Runway& r = s.scene.runways[0];
        glm::dvec2 d = glm::normalize(r.threshold2 - r.threshold1);
        cam.eye = glm::dvec3(r.threshold1 + d * 200.0 - glm::dvec2(-d.y, d.x) * 4.0, 3);
        cam.target = glm::dvec3(r.threshold1 + d * 500.0, 0.5);
        return cam;
    }
    if (s.segments.empty()) return cam;
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const CurveSegment& seg : s.segments) lo = glm::min(lo, glm::min(seg.p1, seg.p2)), hi = glm::max(hi, glm::max(seg.p1, seg.p2));
    glm::dvec2 centre = 0.5 * (lo + hi);
    double extent = std::max(10.0, glm::length(hi - lo));
    cam.target = glm::dvec3(centre, 0);
    cam.eye = glm::dvec3(centre + glm::dvec2(-0.45, -0.6) * extent, 0.35 * extent);
    return cam;
}

Camera cameraOptions(const ParsedArgs& p, Camera cam) {
    if (auto v = p.value("--eye")) cam.eye = parseVec3("--eye", *v);
    if (auto v = p.value("--target")) cam.target = parseVec3("--target", *v);
    if (auto v = p.value("--fov")) cam.fovDeg = parseNumber("--fov", *v);
    validateCamera(cam);
    return cam;
}

Session::Session(const DeviceOptions& options) {
    createDevice(dev, options);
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
