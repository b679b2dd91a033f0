// The markings' and regions' layers from the real renderer against the reference's, shot
// by shot: one scene written as glTF, rendered by `tarmac render --premultiplied`, and
// measured in colour and area (the fill and terrain tests' harness).
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "accuracy/frames.h"
#include "accuracy/metrics.h"
#include "reference/reference.h"

namespace tarmac::accuracy {

struct LayerFigures {
    ColourFigures all, edges; // every pixel either covers; those the reference covers partly
    double area = 0;          // sum of alpha over the reference's
    size_t edgePixels = 0;
};

LayerFigures layerFigures(const std::vector<glm::dvec4>& gpu, const std::vector<glm::dvec4>& ref);

struct LayerRun {
    std::string error; // the render's, when it failed (then nothing else is set)
    std::vector<LayerFigures> figures;
    std::vector<std::vector<glm::dvec4>> gpu;
    std::vector<ReferenceLayers> ref;
};

// Writes `scene` under the test output directory `name`, renders every shot, runs the
// reference with `opt`, and prints one line of figures per shot.
LayerRun measureLayers(const Scene& scene, const std::vector<Shot>& shots, const std::string& name, int width,
                       int height, const ReferenceOptions& opt = {});

// The alpha's flicker over `move` (the frames of a slow move): the render's (`sceneFile`
// as renderPremultiplied takes it: empty for the built-in airport) against two reference
// runs at kFlickerScale, seeds 1 and 2. `error` is the render's, when it failed.
struct LayerFlicker {
    std::string error;
    Flicker figures;
};
LayerFlicker measureLayerFlicker(const Scene& scene, const std::vector<Shot>& move, const std::string& dir,
                                 const std::string& sceneFile, int width, int height);

} // namespace tarmac::accuracy
