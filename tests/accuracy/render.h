// Coverage images from the real renderer: every camera becomes a keyframe of one path
// file (keyframes at whole seconds, rendered at exactly those times, where the path's
// interpolation returns them unchanged), rendered by one `tarmac render --coverage` run
// pinned to lavapipe and validation like every render test.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "accuracy/frames.h"

namespace tarmac::accuracy {

using Coverage = std::vector<double>; // row-major, row 0 at the top, in [0, 1]

struct RenderResult {
    bool ok = false;
    std::string error; // the run's stderr when it failed
    std::vector<Coverage> images;
};

// `scene`: a glTF file, or empty for the built-in default airport. Images land in `dir`.
RenderResult renderCoverage(const std::vector<Shot>& shots, int width, int height, const std::string& dir,
                            const std::string& scene = "");

// The markings alone, as `tarmac render --premultiplied` writes them: premultiplied linear
// colour and alpha per pixel, in [0, 1].
struct LayerRenderResult {
    bool ok = false;
    std::string error;
    std::vector<std::vector<glm::dvec4>> images;
};
LayerRenderResult renderPremultiplied(const std::vector<Shot>& shots, int width, int height, const std::string& dir,
                                      const std::string& scene = "");

} // namespace tarmac::accuracy
