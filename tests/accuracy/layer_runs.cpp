#include "accuracy/layer_runs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "accuracy/reference_runs.h"
#include "accuracy/render.h"
#include "marking/curve.h"
#include "scene/gltf_writer.h"
#include "scene/image_io.h"
#include "test_support.h"

namespace tarmac::accuracy {

LayerFigures layerFigures(const std::vector<glm::dvec4>& gpu, const std::vector<glm::dvec4>& ref) {
    LayerFigures f;
    f.all = colourError(gpu, ref);
    std::vector<glm::dvec4> g, r;
    double a = 0, b = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
        a += gpu[i].w, b += ref[i].w;
        if (ref[i].w > 0.002 && ref[i].w < 0.998) g.push_back(gpu[i]), r.push_back(ref[i]);
    }
    f.edges = colourError(g, r);
    f.edgePixels = g.size();
    f.area = b > 0 ? a / b : 0;
    return f;
}

LayerRun measureLayers(const Scene& scene, const std::vector<Shot>& shots, const std::string& name, int width,
                       int height, const ReferenceOptions& opt) {
    LayerRun run;
    std::string dir = test::outputDir(name);
    writeGltf(dir + "/scene.glb", scene);
    LayerRenderResult layers = renderPremultiplied(shots, width, height, dir + "/colour", dir + "/scene.glb");
    if (!layers.ok) {
        run.error = layers.error;
        return run;
    }
    run.gpu = layers.images;
    run.ref = referenceLayerImages(shots, scene, buildSegments(scene), width, height, opt);
    // The reference's alpha beside the render's, to look at: 16-bit grey.
    std::filesystem::create_directories(dir + "/reference");
    for (size_t i = 0; i < shots.size(); ++i) {
        PngImage png{width, height, 1, 16, {}, {}};
        for (const glm::dvec4& p : run.ref[i].premultiplied) png.samples.push_back(uint16_t(std::lround(65535 * std::clamp(p.w, 0.0, 1.0))));
        char file[32];
        std::snprintf(file, sizeof file, "/frame_%04zu.png", i);
        writePng(dir + "/reference" + file, png);
    }
    for (size_t i = 0; i < shots.size(); ++i) {
        run.figures.push_back(layerFigures(run.gpu[i], run.ref[i].premultiplied));
        const LayerFigures& f = run.figures.back();
        std::printf("%-16s colour mean %.4f p99 %.4f max %.3f (%zu px) | edges mean %.4f p99 %.4f (%zu px) | area %.4f\n",
                    shots[i].name.c_str(), f.all.meanError, f.all.p99Error, f.all.maxError, f.all.pixels,
                    f.edges.meanError, f.edges.p99Error, f.edgePixels, f.area);
    }
    return run;
}

LayerFlicker measureLayerFlicker(const Scene& scene, const std::vector<Shot>& move, const std::string& dir,
                                 const std::string& sceneFile, int width, int height) {
    LayerFlicker out;
    LayerRenderResult gpu = renderPremultiplied(move, width, height, dir, sceneFile);
    if (!gpu.ok) {
        out.error = gpu.error;
        return out;
    }
    ReferenceOptions a, b;
    a.scale = b.scale = kFlickerScale;
    b.seed = 2;
    std::vector<CurveSegment> segs = buildSegments(scene);
    std::vector<ReferenceLayers> ra = referenceLayerImages(move, scene, segs, width, height, a);
    std::vector<ReferenceLayers> rb = referenceLayerImages(move, scene, segs, width, height, b);
    auto alpha = [](const std::vector<glm::dvec4>& img) {
        std::vector<double> values;
        for (const glm::dvec4& p : img) values.push_back(p.w);
        return values;
    };
    Frames t, fa, fb;
    for (size_t k = 0; k < move.size(); ++k) {
        t.push_back(alpha(gpu.images[k]));
        fa.push_back(alpha(ra[k].premultiplied));
        fb.push_back(alpha(rb[k].premultiplied));
    }
    out.figures = flicker(t, fa, fb);
    return out;
}

} // namespace tarmac::accuracy
