#include "accuracy/render.h"

#include <algorithm>
#include <filesystem>

#include "scene/image_io.h"
#include "test_support.h"

namespace tarmac::accuracy {

namespace {

// One `tarmac render` of every shot with `output` (--coverage or --premultiplied); the
// frames as PNGs of `channels` 16-bit channels, or an error.
std::vector<PngImage> renderShots(const std::vector<Shot>& shots, int width, int height, const std::string& dir,
                                  const std::string& scene, const std::string& output, int channels, std::string& error) {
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
    for (std::string a : {std::string("--out-dir"), dir, output, std::string("--size"),
                          std::to_string(width) + "x" + std::to_string(height)})
        args.push_back(a);
    test::RunResult r = test::runTarmac(args);
    if (r.exitCode != 0 || r.err.find("validation errors: 0") == std::string::npos) {
        error = "tarmac exited " + std::to_string(r.exitCode) + ":\n" + r.err;
        return {};
    }
    std::vector<PngImage> images;
    int digits = std::max(4, int(std::to_string(shots.size() - 1).size()));
    for (size_t i = 0; i < shots.size(); ++i) {
        std::string number = std::to_string(i);
        std::string name = "/frame_" + std::string(size_t(std::max(0, digits - int(number.size()))), '0') + number + ".png";
        PngImage png = readPng(dir + name);
        if (png.width != width || png.height != height || png.channels != channels || png.bitDepth != 16) {
            error = dir + name + ": not a " + std::to_string(width) + "x" + std::to_string(height) + " " + output + " image";
            return {};
        }
        images.push_back(std::move(png));
    }
    return images;
}

} // namespace

RenderResult renderCoverage(const std::vector<Shot>& shots, int width, int height, const std::string& dir,
                            const std::string& scene) {
    RenderResult result;
    for (const PngImage& png : renderShots(shots, width, height, dir, scene, "--coverage", 1, result.error))
        result.images.push_back(coverageOf(png));
    result.ok = result.error.empty();
    return result;
}

LayerRenderResult renderPremultiplied(const std::vector<Shot>& shots, int width, int height, const std::string& dir,
                                      const std::string& scene) {
    LayerRenderResult result;
    for (const PngImage& png : renderShots(shots, width, height, dir, scene, "--premultiplied", 4, result.error)) {
        std::vector<glm::dvec4> image(size_t(width) * height);
        for (size_t i = 0; i < image.size(); ++i)
            for (int c = 0; c < 4; ++c) image[i][c] = png.samples[4 * i + c] / 65535.0;
        result.images.push_back(std::move(image));
    }
    result.ok = result.error.empty();
    return result;
}

} // namespace tarmac::accuracy
