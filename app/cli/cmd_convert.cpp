#include <cstdio>
#include <filesystem>

#include "cli/command_setup.h"
#include "cli/commands.h"
#include "scene/gltf_writer.h"

namespace tarmac {

namespace {
const char* kConvertHelp = R"(usage: tarmac convert SCENE [--airport ICAO] [--terrain FILE] --out FILE.glb|FILE.gltf

Writes SCENE (an X-Plane apt.dat with --airport ICAO, or glTF) as glTF 2.0 for other
tools: markings as line primitives (LINE_STRIP / LINE_LOOP, with NORMAL where the curve's
normals are known) with their style in extras (width, cap, dash, lines, spacing), ground
as triangles with a base colour (terrain, from --terrain FILE, with "terrain": true in
extras), runways in the scene's extras. A path ending in .glb gets
the binary container; the file is written whole or not at all.

Exit codes: 0 success, 2 bad input or usage, 1 internal failure.
)";
}

int runConvert(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kConvertHelp), 0;
    ParsedArgs p = parseArgs(args, {{"--out", "--airport", "--terrain"}, {}});
    if (p.positional.empty()) throw InputError("convert: SCENE is required (see --help)");
    auto out = p.value("--out");
    if (!out) throw InputError("convert: --out FILE.glb is required (see --help)");
    std::string ext = extensionOf(*out);
    if (ext != ".glb" && ext != ".gltf") throw InputError(*out + ": convert writes glTF: name the file .glb or .gltf");
    std::filesystem::path dir = std::filesystem::path(*out).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir)) throw InputError(*out + ": directory does not exist");
    Scene scene = loadScene(p);
    writeGltf(*out, scene);
    std::printf("%s: %zu markings, %zu ground meshes, %zu runways\n", out->c_str(), scene.markings.size(),
                scene.ground.size(), scene.runways.size());
    return 0;
}

} // namespace tarmac
