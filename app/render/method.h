// The marking renderers the benchmark compares, each set up over the same prepared scene:
// the published method as written (seed), tarmac's pass, the same evaluation without
// the grid (brute), a baked bitmap texture (bitmap), and a constant pass (empty).
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "render/bitmap.h"
#include "render/renderer.h"

namespace tarmac {

enum class Method { Seed, Tarmac, Brute, Bitmap, Empty };
// (Named and parsed where hosts choose them: tarmac::MarkingMethod, host/hosting.h.)

struct MethodOptions {
    double texelSize = 0.1; // metres, the bitmap's finest texel
    // Made by the caller for markingShader(method), kept past the renderer (not for the
    // bitmap, whose set 2 is its own textures): see RendererOptions::layouts.
    const PassLayouts* layouts = nullptr;
};

// The marking shader a method's pass runs.
MarkingShader markingShader(Method method);

// One method's GPU objects. `scene` is what it renders: the caller's, or its own (the
// seed lists segments by chord alone, so it prepares a grid of its own).
struct MethodRenderer {
    Method method = Method::Tarmac;
    std::unique_ptr<PreparedScene> ownScene;
    const PreparedScene* scene = nullptr;
    Renderer renderer;
    Bitmap bitmap; // Method::Bitmap only: read by its marking pass, destroyed after the renderer
    uint32_t variant = gpu::kVariantGrid; // FrameUniforms.variant for its frames
    double preprocessMs = 0;  // beyond the shared scene preparation
    size_t gpuBytes = 0;      // scene buffers plus the method's own (the bitmap's textures)
    std::string setting;      // what the method was set up with, for reports ("10 cm texels")
};

void createMethodRenderer(const Device& dev, const PreparedScene& scene, Method method, const MethodOptions& options,
                          MethodRenderer& m, uint32_t framesInFlight = 2);
void destroyMethodRenderer(const Device& dev, MethodRenderer& m);

} // namespace tarmac
