#include "render/bitmap_bake.h"

#include "gpu/owner.h"
#include "render/frame_loop.h"
#include "render/readback.h"
#include "render/view.h"

namespace tarmac {

namespace {

// 90 degrees: tan(fov / 2) = 1, so the ray step per pixel is 2 / layerTexels, a power of
// two, and the shader's float rays land on texel centres without rounding.
constexpr double kBakeFov = 90.0;

uint8_t to8(uint16_t v) { return uint8_t((uint32_t(v) * 255u + 32767u) / 65535u); }

} // namespace

Camera bakeCamera(const BitmapPlan& p, uint32_t tile) {
    Camera cam;
    glm::dvec2 c = layerCentre(p, tile);
    // Straight down: cameraBasis then takes +X as screen-right and +Y as screen-up.
    cam.eye = glm::dvec3(c, 0.5 * p.texel * p.layerTexels); // the layer spans 2 * height at fov 90
    cam.target = glm::dvec3(c, 0.0);
    cam.fovDeg = kBakeFov;
    return cam;
}

BakedBitmap bakeBitmap(const Device& dev, const PreparedScene& scene, const BitmapPlan& plan) {
    BakedBitmap out;
    out.tileLayer.assign(size_t(plan.columns) * plan.rows, 0);
    const uint32_t L = plan.layerTexels, T = plan.tileTexels, G = plan.gutter, k = plan.coarseShift;
    const size_t cw = plan.coarseSize.x;
    // Sums of 16-bit coverage per coarse texel: exact until divided once at the end.
    std::vector<uint32_t> coarseSum(cw * plan.coarseSize.y, 0);

    // What the loop's frames use is declared before the loop: destroyed after it, when its
    // frames' fences have signalled.
    Owned<Renderer, destroyRenderer> renderer(dev);
    createRenderer(dev, scene, *renderer);
    Owned<PassPipelines, destroyPassPipelines> pipes(dev);
    *pipes = createPassPipelines(dev, *renderer, {kCoverageFormat, kDepthFormat, VK_SAMPLE_COUNT_1_BIT, PassOutput::Coverage});
    Owned<FrameLoop, destroyFrameLoop> loop(dev);
    VkExtent2D extent{L, L};
    FrameLoopSettings settings;
    settings.extent = extent;
    settings.outputFormat = kCoverageFormat;
    createFrameLoop(dev, settings, *loop);
    ReadbackPresenter take([&](uint64_t frame, HeadlessFrame&& f, const PassTimes&) {
        uint32_t tile = plan.candidates[frame];
        std::vector<uint8_t> layer(size_t(L) * L);
        bool ink = false;
        for (uint32_t v = 0; v < L; ++v) {
            const uint16_t* row = &f.samples[size_t(L - 1 - v) * L]; // image row 0 is the top
            for (uint32_t u = 0; u < L; ++u) ink |= (layer[size_t(v) * L + u] = to8(row[u])) != 0;
        }
        // The interior alone goes into the coarse texture: each fine texel once.
        uint32_t col = tile % plan.columns, rowIndex = tile / plan.columns;
        for (uint32_t v = G; v < G + T; ++v) {
            const uint16_t* row = &f.samples[size_t(L - 1 - v) * L];
            size_t gy = size_t(rowIndex) * T + v - G;
            uint32_t* sums = &coarseSum[(gy >> k) * cw];
            for (uint32_t u = G; u < G + T; ++u) sums[(size_t(col) * T + u - G) >> k] += row[u];
        }
        if (!ink) return;
        out.layers.push_back(std::move(layer));
        out.tileLayer[tile] = uint32_t(out.layers.size());
    });
    // Inside the library, below its API: the renderer's own passes, as the API records them.
    for (uint32_t tile : plan.candidates) {
        ViewSetup view = viewSetup(*renderer, cameraView(bakeCamera(plan, tile), extent, false), gpu::kOutputCoverage,
                                   gpu::kVariantGrid, false);
        renderFrame(*loop, take, [&](VkCommandBuffer cmd, uint32_t slot, FramePhase phase) {
            if (phase == FramePhase::Begin) return beginSlot(*renderer, slot);
            if (phase == FramePhase::Markings)
                recordMarkingPass(cmd, dev, *renderer, *pipes, slot, writeView(*renderer, slot, view.uniforms),
                                  {{0, 0}, extent}, false);
        });
    }
    finishFrames(*loop, take);

    out.coarse.resize(coarseSum.size());
    const double scale = 255.0 / (65535.0 * double(1u << (2 * k)));
    for (size_t i = 0; i < coarseSum.size(); ++i) out.coarse[i] = uint8_t(coarseSum[i] * scale + 0.5);
    return out;
}

} // namespace tarmac
