#include "accuracy/render.h"

#include <algorithm>
#include <filesystem>

#include "scene/image_io.h"
#include "test_support.h"

namespace tarmac::accuracy {

RenderResult renderCoverage(const std::vector<Shot>& shots, int width, int height, const std::string& dir,
                            const std::string& scene) {
    RenderResult result;
    std::filesystem::create_directories(dir);
    CameraPath path;
    path.name = "accuracy";
    for (size_t i = 0; i < shots.size(); ++i) path.keys.push_back({double(i), shots[i].camera});
    std::string pathFile = dir + "/cameras.path";
    writePathFile(pathFile, path);
    std::vector<std::string> args = {"render"};
    if (!scene.empty()) args.push_back(scene);
    for (const char* a : {"--path", pathFile.c_str(), "--frames"}) args.push_back(a);
    args.push_back(std::to_string(shots.size()));
    for (std::string a : {std::string("--out-dir"), dir, std::string("--coverage"), std::string("--size"),
                          std::to_string(width) + "x" + std::to_string(height)})
        args.push_back(a);
    test::RunResult r = test::runTarmac(args);
    if (r.exitCode != 0 || r.err.find("validation errors: 0") == std::string::npos) {
        result.error = "tarmac exited " + std::to_string(r.exitCode) + ":\n" + r.err;
        return result;
    }
    int digits = std::max(4, int(std::to_string(shots.size() - 1).size()));
    for (size_t i = 0; i < shots.size(); ++i) {
        std::string number = std::to_string(i);
        std::string name = "/frame_" + std::string(size_t(std::max(0, digits - int(number.size()))), '0') + number + ".png";
        PngImage png = readPng(dir + name);
        if (png.width != width || png.height != height || png.channels != 1 || png.bitDepth != 16) {
            result.error = dir + name + ": not a " + std::to_string(width) + "x" + std::to_string(height) + " coverage image";
            return result;
        }
        result.images.push_back(coverageOf(png));
    }
    result.ok = true;
    return result;
}

} // namespace tarmac::accuracy
