#include "cli/command_setup.h"

#include <algorithm>

#include "airport/builtin_scene.h"
#include "scene/gltf_loader.h"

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

Camera cameraOptions(const ParsedArgs& p, Camera cam) {
    if (auto v = p.value("--eye")) cam.eye = parseVec3("--eye", *v);
    if (auto v = p.value("--target")) cam.target = parseVec3("--target", *v);
    if (auto v = p.value("--fov")) cam.fovDeg = parseNumber("--fov", *v);
    validateCamera(cam);
    return cam;
}

} // namespace tarmac
