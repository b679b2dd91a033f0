// The reference's layers (issue 17's colour truth): the union's coverage is the same as
// referenceCoverage gives, bit for bit, and each sample composites the markings that hold
// it in file order, the later over the earlier, by the marking's alpha.
#include <gtest/gtest.h>

#include <functional>

#include "marking/curve.h"
#include "reference/reference.h"

using namespace tarmac;

namespace {

const int kSize = 64;
const Camera kTop{{0, 0, 100}, {0, 0.01, 0}, 45}; // looking straight down, about 1.3 m per pixel

Marking bar(glm::dvec2 a, glm::dvec2 b, double width, glm::vec4 colour) {
    Marking m;
    m.points = {a, b};
    m.smooth = false;
    m.width = width;
    m.cap = Cap::Butt;
    m.color = colour;
    return m;
}

// Every pixel whose centre's ground point satisfies `where`, 3 m inside it: the checks.
void forPixelsWhere(const std::function<bool(glm::dvec2)>& where, const std::function<void(size_t)>& check) {
    CameraBasis b = cameraBasis(kTop);
    int checked = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::dvec3 v = pixelRay(b, kSize, kSize, x + 0.5, y + 0.5);
            glm::dvec2 p = glm::dvec2(kTop.eye) + glm::dvec2(v) * (-kTop.eye.z / v.z);
            bool inside = true;
            for (glm::dvec2 d : {glm::dvec2(3, 0), glm::dvec2(-3, 0), glm::dvec2(0, 3), glm::dvec2(0, -3)})
                inside &= where(p + d);
            if (inside) check(size_t(y) * kSize + x), ++checked;
        }
    EXPECT_GT(checked, 4);
}

bool within(glm::dvec2 p, double x0, double x1, double y0, double y1) {
    return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1;
}

} // namespace

TEST(ReferenceLayers, CoverageIsTheUnionsBitForBit) {
    Scene scene;
    scene.markings = {bar({-30, 0}, {0, 0}, 20, {1, 0, 0, 1}), bar({-15, 0}, {15, 0}, 20, {0, 0, 1, 1})};
    Marking curved;
    curved.points = {{-20, -25}, {0, -15}, {20, -25}};
    curved.width = 2;
    curved.dashOn = 3, curved.dashOff = 2;
    scene.markings.push_back(curved);
    std::vector<CurveSegment> segs = buildSegments(scene);
    ReferenceOptions opt;
    opt.minPerAxis = 8; // quick: the two must agree at any density
    std::vector<double> coverage = referenceCoverage(segs, scene, kTop, kSize, kSize, opt);
    ReferenceLayers layers = referenceLayers(segs, scene, kTop, kSize, kSize, opt);
    ASSERT_EQ(layers.coverage.size(), coverage.size());
    double ink = 0;
    for (size_t i = 0; i < coverage.size(); ++i) {
        EXPECT_DOUBLE_EQ(layers.coverage[i], coverage[i]) << "pixel " << i;
        EXPECT_NEAR(layers.premultiplied[i].w, coverage[i], 1e-12) << "opaque markings: alpha is the coverage";
        ink += coverage[i];
    }
    EXPECT_GT(ink, 100);
}

TEST(ReferenceLayers, LaterMarkingsGoOverEarlierOnesByTheirAlpha) {
    Scene scene;
    // Red under, opaque blue over its east half, half-transparent green over both.
    scene.markings = {bar({-30, 0}, {0, 0}, 20, {1, 0, 0, 1}), bar({-15, 0}, {15, 0}, 20, {0, 0, 1, 1}),
                      bar({-25, -5}, {10, -5}, 10, {0, 1, 0, 0.5f})};
    ReferenceOptions opt;
    opt.minPerAxis = 8;
    ReferenceLayers l = referenceLayers(buildSegments(scene), scene, kTop, kSize, kSize, opt);
    // `summed`: how many markings hold the pixel (what the far model adds).
    auto expect = [&](glm::dvec4 want, double summed) {
        return [&l, want, summed](size_t i) {
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(l.premultiplied[i][c], want[c], 1e-9) << "pixel " << i << " channel " << c;
            EXPECT_NEAR(l.coverage[i], 1.0, 1e-9);
            EXPECT_NEAR(l.summed[i], summed, 1e-9);
        };
    };
    // Red alone, blue over red, blue alone (all above the green bar).
    forPixelsWhere([](glm::dvec2 p) { return within(p, -30, -15, 0, 10); }, expect({1, 0, 0, 1}, 1));
    forPixelsWhere([](glm::dvec2 p) { return within(p, -15, 0, 0, 10); }, expect({0, 0, 1, 1}, 2));
    forPixelsWhere([](glm::dvec2 p) { return within(p, 0, 15, 0, 10); }, expect({0, 0, 1, 1}, 1));
    // Green at alpha 0.5 over red, and over blue: half of each.
    forPixelsWhere([](glm::dvec2 p) { return within(p, -25, -15, -10, 0); }, expect({0.5, 0.5, 0, 1}, 2));
    forPixelsWhere([](glm::dvec2 p) { return within(p, -15, 0, -10, 0); }, expect({0, 0.5, 0.5, 1}, 3));
    forPixelsWhere([](glm::dvec2 p) { return within(p, 0, 10, -10, 0); }, expect({0, 0.5, 0.5, 1}, 2));
}
