// Writes one of issue 10's synthetic scenes (airport/synthetic_scene.h) as glTF, for
// looking at big scenes with the program itself (`tarmac info`, `render`, `bench`):
//
//   tarmac_write_synthetic SEGMENTS SIDE OUT.gltf|OUT.glb
#include <cstdio>
#include <string>

#include "airport/synthetic_scene.h"
#include "scene/gltf_writer.h"

int main(int argc, char** argv) {
    if (argc != 4) return std::fprintf(stderr, "usage: %s SEGMENTS SIDE OUT.gltf|OUT.glb\n", argv[0]), 2;
    try {
        tarmac::Scene scene = tarmac::syntheticScene(std::stoul(argv[1]), std::stod(argv[2]));
        tarmac::writeGltf(argv[3], scene);
    } catch (const std::exception& e) {
        return std::fprintf(stderr, "%s\n", e.what()), 1;
    }
    return 0;
}
