#include "render/method.h"

#include <chrono>
#include <cstdio>

#include "marking/seed_grid.h"

namespace tarmac {

MarkingShader markingShader(Method method) {
    switch (method) {
    case Method::Tarmac:
    case Method::Brute: return MarkingShader::Tarmac;
    case Method::Empty: return MarkingShader::Empty;
    case Method::Seed: return MarkingShader::Seed;
    case Method::Bitmap: return MarkingShader::Bitmap;
    }
    return MarkingShader::Tarmac;
}

void createMethodRenderer(const Device& dev, const PreparedScene& scene, Method method, const MethodOptions& options,
                          MethodRenderer& m, uint32_t framesInFlight) {
    m.method = method;
    m.scene = &scene;
    RendererOptions ro;
    ro.framesInFlight = framesInFlight;
    ro.shader = markingShader(method);
    if (method != Method::Bitmap) ro.layouts = options.layouts;
    auto start = std::chrono::steady_clock::now();
    switch (method) {
    case Method::Tarmac: break;
    case Method::Brute: m.variant = gpu::kVariantBruteForce; break;
    case Method::Empty: break;
    case Method::Seed: {
        m.ownScene = std::make_unique<PreparedScene>(prepareSeedScene(scene));
        m.scene = m.ownScene.get();
        char buf[64];
        std::snprintf(buf, sizeof buf, "chord-only cells of %g m", m.scene->grid.levels[0].cellSize);
        m.setting = buf;
        break;
    }
    case Method::Bitmap: {
        createBitmap(dev, scene, options.texelSize, m.bitmap);
        ro.extraLayout = m.bitmap.layout;
        ro.extraSet = m.bitmap.set;
        m.gpuBytes += m.bitmap.bytes;
        const BitmapPlan& p = m.bitmap.plan;
        char setting[160];
        std::snprintf(setting, sizeof setting, "%g cm texels, %u tiles, %.1f MiB (%u-texel layers of %zu candidates, "
                      "coarse %ux%u at %g cm)", options.texelSize * 100, m.bitmap.layers,
                      double(m.bitmap.bytes) / (1 << 20), p.layerTexels, p.candidates.size(), p.coarseSize.x,
                      p.coarseSize.y, options.texelSize * 100 * double(1u << p.coarseShift));
        m.setting = setting;
        break;
    }
    }
    // The bitmap's bake is its preprocessing: planning, GPU bake, mips and upload.
    m.preprocessMs = m.method == Method::Bitmap ? m.bitmap.bakeMs
                   : std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    createRenderer(dev, *m.scene, m.renderer, ro);
    m.gpuBytes += sceneBufferBytes(m.renderer);
}

void destroyMethodRenderer(const Device& dev, MethodRenderer& m) {
    destroyRenderer(dev, m.renderer);
    destroyBitmap(dev, m.bitmap); // after the renderer, whose pipeline layout names its set layout
    m.ownScene.reset();
}

} // namespace tarmac
