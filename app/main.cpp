// tarmac: subcommand dispatch and the exit-code contract (0 ok, 2 bad input, 1 internal).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "scene/scene.h"

namespace {
void printUsage(FILE* to) {
    std::fprintf(to, R"(tarmac: per-pixel ray-cast runway and taxiway markings (Vulkan)

usage: tarmac <command> [options]

commands:
  demo     the main job: fly the default airport in a window, or without a display
           render its approach path headless
  view     fly through a scene in a window
  render   render a scene (or a camera path) headless to PNG, colour or coverage
  info     print the scene's segments, grid and GPU buffer sizes
  bench    speed against error: every marking method on the same views, against
           the CPU reference, with scaling runs; a table, CSV files and plots
  convert  write a scene (an X-Plane apt.dat airport) as glTF
  compare  screenshot regression: two PNGs, or two folders of them, against a gate

SCENE is a glTF file (.gltf, .glb) or an X-Plane apt.dat file (.dat) with --airport ICAO.

Run `tarmac <command> --help` for a command's options.
)");
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        printUsage(args.empty() ? stderr : stdout); // no command is a usage error
        return args.empty() ? 2 : 0;
    }
    std::string command = args[0];
    args.erase(args.begin());
    try {
        if (command == "render") return tarmac::runRender(args);
        if (command == "info") return tarmac::runInfo(args);
        if (command == "view") return tarmac::runView(args);
        if (command == "demo") return tarmac::runDemo(args);
        if (command == "convert") return tarmac::runConvert(args);
        if (command == "bench") return tarmac::runBench(args);
        if (command == "compare") return tarmac::runCompare(args);
        std::fprintf(stderr, "tarmac: unknown command '%s' (see tarmac --help)\n", command.c_str());
        return 2;
    } catch (const tarmac::InputError& e) {
        std::fprintf(stderr, "tarmac: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tarmac: internal error: %s\n", e.what());
        return 1;
    }
}
