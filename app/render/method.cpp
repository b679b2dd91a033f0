#include "render/method.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "marking/seed_grid.h"

namespace tarmac {

const char* methodName(Method m) {
    switch (m) {
    case Method::Seed: return "seed";
    case Method::Tarmac: return "tarmac";
    case Method::Brute: return "brute";
    case Method::Bitmap: return "bitmap";
    case Method::Empty: return "empty";
    }
    return "?";
}

std::optional<Method> parseMethod(const std::string& name) {
    for (Method m : kAllMethods)
        if (name == methodName(m)) return m;
    return std::nullopt;
}

void createMethodRenderer(const Device& dev, const PreparedScene& scene, Method method, const MethodOptions& options,
                          MethodRenderer& m) {
    (void)options;
    m.method = method;
    m.scene = &scene;
    RendererOptions ro;
    auto start = std::chrono::steady_clock::now();
    switch (method) {
    case Method::Tarmac: break;
    case Method::Brute: m.variant = gpu::kVariantBruteForce; break;
    case Method::Empty: ro.shader = MarkingShader::Empty; break;
    case Method::Seed: {
        m.ownScene = std::make_unique<PreparedScene>(prepareSeedScene(scene));
        m.scene = m.ownScene.get();
        ro.shader = MarkingShader::Seed;
        char buf[64];
        std::snprintf(buf, sizeof buf, "chord-only cells of %g m", m.scene->grid.levels[0].cellSize);
        m.setting = buf;
        break;
    }
    case Method::Bitmap: throw std::runtime_error(std::string("method ") + methodName(method) + " is not built yet");
    }
    m.preprocessMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    createRenderer(dev, *m.scene, m.renderer, ro);
    m.gpuBytes += sceneBufferBytes(m.renderer);
}

void destroyMethodRenderer(const Device& dev, MethodRenderer& m) {
    destroyRenderer(dev, m.renderer);
    m.ownScene.reset();
}

} // namespace tarmac
