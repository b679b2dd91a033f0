#include "cli/command_setup.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "airport/apt_dat.h"
#include "airport/apt_scene.h"
#include "airport/builtin_scene.h"
#include "airport/terrain.h"
#include "scene/gltf_loader.h"

namespace tarmac {

bool wantsHelp(const std::vector<std::string>& args) {
    return std::find(args.begin(), args.end(), "--help") != args.end() ||
           std::find(args.begin(), args.end(), "-h") != args.end();
}

std::string extensionOf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower((unsigned char)c));
    return ext;
}

bool isAptDat(const std::string& path) { return extensionOf(path) == ".dat"; }

namespace {

// --terrain FILE (or `hill`, the built-in one): the file's triangles become the scene's ground surface (glTF, in the
// scene's x east, y north frame), its materials and textures appended to the scene's.
void addTerrain(Scene& scene, const std::string& path) {
    std::string ext = extensionOf(path);
    if (path != "hill" && ext != ".gltf" && ext != ".glb")
        throw InputError(path + ": --terrain reads a glTF file (.gltf or .glb), or `hill`");
    Scene t = path == "hill" ? hillTerrain() : loadGltf(path);
    if (!t.markings.empty() || !t.regions.empty())
        throw InputError(path + ": --terrain takes triangles only, and this file has " + std::to_string(t.markings.size()) +
                         " markings and " + std::to_string(t.regions.size()) + " filled regions");
    if (t.ground.empty()) throw InputError(path + ": --terrain found no triangles in it");
    const int materials = int(scene.materials.size()), textures = int(scene.textures.size());
    for (GroundMaterial m : t.materials) {
        if (m.texture >= 0) m.texture += textures;
        scene.materials.push_back(m);
    }
    scene.textures.insert(scene.textures.end(), t.textures.begin(), t.textures.end());
    for (GroundMesh& g : t.ground) {
        g.terrain = true;
        if (g.material >= 0) g.material += materials;
        scene.ground.push_back(std::move(g));
    }
}

// SCENE alone, without --terrain.
Scene loadSceneFile(const ParsedArgs& p, std::vector<std::string>* details);

} // namespace

Scene loadScene(const ParsedArgs& p, std::vector<std::string>* details) {
    Scene scene = loadSceneFile(p, details);
    if (auto terrain = p.value("--terrain")) addTerrain(scene, *terrain);
    return scene;
}

namespace {

Scene loadSceneFile(const ParsedArgs& p, std::vector<std::string>* details) {
    if (p.positional.size() > 1) throw InputError("expected at most one SCENE, got " + std::to_string(p.positional.size()));
    auto airport = p.value("--airport");
    if (!p.positional.empty()) {
        std::string ext = extensionOf(p.positional[0]);
        if (ext != ".gltf" && ext != ".glb" && ext != ".dat")
            throw InputError(p.positional[0] + ": only .gltf, .glb and .dat (X-Plane apt.dat) scenes are read");
    }
    if (p.positional.empty() || !isAptDat(p.positional[0])) {
        if (airport) throw InputError("--airport is for apt.dat files (FILE.dat)");
        return p.positional.empty() ? builtinScene() : loadGltf(p.positional[0]);
    }
    const std::string& path = p.positional[0];
    if (!airport) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError(path + ": cannot open the file");
        std::vector<std::string> codes = aptDatAirports(in, path);
        std::string some;
        for (size_t i = 0; i < codes.size() && i < 8; ++i) some += (i ? ", " : "") + codes[i];
        if (codes.size() > 8) some += ", ...";
        throw InputError(path + ": an apt.dat file holds many airports: name one with --airport ICAO (" +
                         std::to_string(codes.size()) + " here" + (some.empty() ? "" : ": " + some) + ")");
    }
    AptImport imp = importAptDat(path, *airport);
    char datum[160];
    std::snprintf(datum, sizeof datum, "datum: %.8f, %.8f (%s); x east, y north, metres", imp.frame.datum().x,
                  imp.frame.datum().y, imp.datumSource.c_str());
    std::string summary = importSummary(imp);
    if (details) *details = {datum, "import: " + summary};
    else std::fprintf(stderr, "tarmac: %s\n", summary.c_str()); // the one report of what was skipped
    return std::move(imp.scene);
}

} // namespace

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
    g.splitDenseCells = !p.has("--no-cell-split");
    g.overlapShares = !p.has("--no-overlap-shares");
    return g;
}

PrepareOptions prepareOptions(const ParsedArgs& p) {
    GridOptions g = gridOptions(p);
    PrepareOptions o;
    o.cellSize = g.cellSize;
    o.filterMargin = g.filterMargin;
    o.splitDenseCells = g.splitDenseCells;
    o.overlapShares = g.overlapShares;
    return o;
}

Projection projectionOptions(const ParsedArgs& p) {
    Projection proj;
    proj.reversedDepth = p.has("--reverse-z");
    if (auto v = p.value("--frustum")) {
        if (p.has("--fov")) throw InputError("--frustum replaces --fov: give one of them");
        std::vector<double> a;
        size_t start = 0;
        while (start <= v->size()) {
            size_t comma = v->find(',', start);
            std::string part = v->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            a.push_back(parseNumber("--frustum", part));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        if (a.size() != 4) throw InputError("--frustum: expected L,R,B,T (four angles in degrees), got '" + *v + "'");
        proj.offAxis = true;
        proj.left = a[0], proj.right = a[1], proj.bottom = a[2], proj.top = a[3];
        frustum(proj.left, proj.right, proj.bottom, proj.top); // refuses unusable angles now
    }
    return proj;
}

GroundHeight groundHeights(const Scene& scene) {
    if (!hasTerrain(scene)) return {};
    auto heights = std::make_shared<const TerrainHeights>(scene);
    return [heights](glm::dvec2 p) { return heights->at(p).value_or(0); };
}

void placeOverGround(const GroundHeight& ground, Camera& camera, CameraPath* path, const std::optional<std::string>& pathName) {
    if (!ground) return;
    liftCamera(camera, ground);
    if (path && pathName && (*pathName == "approach" || *pathName == "taxi"))
        for (Keyframe& k : path->keys) liftCamera(k.camera, ground);
}

Camera cameraOptions(const ParsedArgs& p, Camera cam) {
    if (auto v = p.value("--eye")) cam.eye = parseVec3("--eye", *v);
    if (auto v = p.value("--target")) cam.target = parseVec3("--target", *v);
    if (auto v = p.value("--fov")) cam.fovDeg = parseNumber("--fov", *v);
    validateCamera(cam);
    return cam;
}

} // namespace tarmac
