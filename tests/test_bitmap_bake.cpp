// The bitmap's bake, in process on lavapipe: texel (i, j) must hold the area coverage of
// its own square, so a bar whose edges fall half way across texels gives exactly half
// (and a quarter at its corners), which a half-texel shift or a flipped row would break.
#include <gtest/gtest.h>

#include <cstdlib>

#include "gpu/session.h"
#include "render/bitmap_bake.h"
#include "render/bitmap_plan.h"

using namespace tarmac;

namespace {

// A 10 x 0.5 m butt-capped bar from (0.05, 0.35) to (10.05, 0.85): at 10 cm texels every
// edge lies half way across a texel.
Scene barScene() {
    Scene s;
    Marking m;
    m.name = "bar";
    m.points = {{0.05, 0.6}, {10.05, 0.6}};
    m.smooth = false;
    m.width = 0.5;
    m.cap = Cap::Butt;
    s.markings.push_back(m);
    return s;
}

// The baked coverage of the fine texel holding world point q (0 in a tile without ink).
double texelAt(const BitmapPlan& p, const BakedBitmap& b, glm::dvec2 q) {
    glm::ivec2 g(glm::floor((q - p.originWorld) / p.texel));
    glm::ivec2 tile = g / int(p.tileTexels);
    uint32_t layer = b.tileLayer[size_t(tile.y) * p.columns + size_t(tile.x)];
    if (layer == 0) return 0;
    glm::ivec2 t = g - tile * int(p.tileTexels) + int(p.gutter);
    return b.layers[layer - 1][size_t(t.y) * p.layerTexels + size_t(t.x)] / 255.0;
}

} // namespace

TEST(BitmapBake, TexelsHoldTheirSquaresCoverage) {
    // Pinned to lavapipe under the validation layer, as test::runTarmac pins its runs.
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 1);
    setenv("VK_INSTANCE_LAYERS", "VK_LAYER_KHRONOS_validation", 1);
    PreparedScene scene = prepareScene(barScene());
    Session session;
    BitmapPlan plan = planBitmap(scene, 0.1, session.dev.properties.limits.maxImageDimension2D);
    ASSERT_FALSE(plan.candidates.empty());
    BakedBitmap baked = bakeBitmap(session.dev, scene, plan);
    EXPECT_EQ(session.dev.validation->errors.load(), 0);
    ASSERT_EQ(baked.layers.size(), 1u);
    const double tol = 1.5 / 255; // 8-bit storage
    EXPECT_NEAR(texelAt(plan, baked, {5.0, 0.6}), 1.0, tol) << "inside";
    EXPECT_NEAR(texelAt(plan, baked, {5.0, 0.35}), 0.5, tol) << "lower edge";
    EXPECT_NEAR(texelAt(plan, baked, {5.0, 0.85}), 0.5, tol) << "upper edge";
    EXPECT_NEAR(texelAt(plan, baked, {0.05, 0.6}), 0.5, tol) << "left end";
    EXPECT_NEAR(texelAt(plan, baked, {10.05, 0.6}), 0.5, tol) << "right end";
    EXPECT_NEAR(texelAt(plan, baked, {0.05, 0.35}), 0.25, tol) << "corner";
    EXPECT_NEAR(texelAt(plan, baked, {10.05, 0.85}), 0.25, tol) << "corner";
    EXPECT_NEAR(texelAt(plan, baked, {5.0, 0.25}), 0.0, tol) << "outside, below";
    EXPECT_NEAR(texelAt(plan, baked, {5.0, 0.95}), 0.0, tol) << "outside, above";
    EXPECT_NEAR(texelAt(plan, baked, {-0.05, 0.6}), 0.0, tol) << "outside, left";
    // The coarse texture is the box mean of the fine texels: its ink is the bar's area.
    double ink = 0;
    for (uint8_t v : baked.coarse) ink += v / 255.0;
    double coarseArea = plan.texel * plan.texel * double(1u << (2 * plan.coarseShift));
    EXPECT_NEAR(ink * coarseArea, 10.0 * 0.5, 0.05);
}
