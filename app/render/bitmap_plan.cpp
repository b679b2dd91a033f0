#include "render/bitmap_plan.h"

#include <algorithm>
#include <cmath>

namespace tarmac {

namespace {

// The shader's cheap reject (markings.frag's kBulgeReach): a segment's stroke lies within
// this many half lengths of its chord midpoint, plus its reach.
constexpr double kBulgeReach = 1.35;

uint32_t padTo(uint64_t n, uint32_t m) { return uint32_t((n + m - 1) / m * m); }

} // namespace

BitmapPlan planBitmap(const PreparedScene& scene, double texel, uint32_t maxDimension) {
    BitmapPlan p;
    p.texel = texel;
    p.originWorld = glm::floor(scene.strokeLo / texel) * texel;
    glm::dvec2 span = glm::max(scene.strokeHi - p.originWorld, glm::dvec2(texel));
    uint64_t nx = uint64_t(std::ceil(span.x / texel)), ny = uint64_t(std::ceil(span.y / texel));
    // The smallest k whose coarse texture fits the device. The gutter then grows with k:
    // the fine tiles must serve footprints up to a few coarse texels long, so the coarse
    // texture is never magnified, and the fine filter of such a footprint must stay
    // inside the gutter.
    for (p.coarseShift = 0;; ++p.coarseShift) {
        p.gutter = std::max(16u, 8u << p.coarseShift);
        p.layerTexels = std::max(1024u, 32 * p.gutter);
        p.tileTexels = p.layerTexels - 2 * p.gutter;
        p.columns = uint32_t((nx + p.tileTexels - 1) / p.tileTexels);
        p.rows = uint32_t((ny + p.tileTexels - 1) / p.tileTexels);
        uint64_t cx = (uint64_t(p.columns) * p.tileTexels) >> p.coarseShift;
        uint64_t cy = (uint64_t(p.rows) * p.tileTexels) >> p.coarseShift;
        p.coarseSize = glm::uvec2(padTo(cx, kCoarsePad), padTo(cy, kCoarsePad));
        if ((p.coarseSize.x <= maxDimension && p.coarseSize.y <= maxDimension && p.layerTexels <= maxDimension) ||
            p.coarseShift >= 10)
            break;
    }
    p.layerMips = uint32_t(std::log2(p.layerTexels)) + 1;
    p.coarseMips = uint32_t(std::floor(std::log2(double(std::max(p.coarseSize.x, p.coarseSize.y))))) + 1;
    // A 16x anisotropic trilinear footprint of major axis m (texels) reaches about
    // m / 2 + 2 * m from its centre (samples along the axis, each a bilinear kernel at
    // the next coarser level); one texel spare.
    p.fineLimit = float(p.gutter - 2) / 2.5f;

    std::vector<bool> marked(size_t(p.columns) * p.rows, false);
    double T = p.tileTexels, G = p.gutter;
    for (const gpu::Segment& s : scene.gpuSegments) {
        glm::dvec2 c = glm::dvec2(s.mid) + scene.localOrigin;
        double r = kBulgeReach * s.halfLength + s.reach + texel; // a texel spare: partial coverage
        glm::dvec2 lo = (c - r - p.originWorld) / texel - G, hi = (c + r - p.originWorld) / texel + G;
        int c0 = std::max(0, int(std::floor(lo.x / T))), c1 = std::min(int(p.columns) - 1, int(std::floor(hi.x / T)));
        int r0 = std::max(0, int(std::floor(lo.y / T))), r1 = std::min(int(p.rows) - 1, int(std::floor(hi.y / T)));
        for (int row = r0; row <= r1; ++row)
            for (int col = c0; col <= c1; ++col) marked[size_t(row) * p.columns + size_t(col)] = true;
    }
    for (uint32_t i = 0; i < marked.size(); ++i)
        if (marked[i]) p.candidates.push_back(i);
    return p;
}

size_t mipChainBytes(uint32_t width, uint32_t height, uint32_t levels) {
    size_t bytes = 0;
    for (uint32_t l = 0; l < levels; ++l) bytes += size_t(std::max(1u, width >> l)) * std::max(1u, height >> l);
    return bytes;
}

size_t layerBytes(const BitmapPlan& p) { return mipChainBytes(p.layerTexels, p.layerTexels, p.layerMips); }

size_t coarseBytes(const BitmapPlan& p) { return mipChainBytes(p.coarseSize.x, p.coarseSize.y, p.coarseMips); }

size_t plannedBytes(const BitmapPlan& p) {
    return std::max<size_t>(1, p.candidates.size()) * layerBytes(p) + coarseBytes(p) +
           size_t(p.columns) * p.rows * sizeof(uint32_t);
}

glm::dvec2 layerCentre(const BitmapPlan& p, uint32_t tile) {
    glm::dvec2 cr(tile % p.columns, tile / p.columns);
    return p.originWorld + (cr * double(p.tileTexels) - double(p.gutter) + 0.5 * p.layerTexels) * p.texel;
}

gpu::BitmapInfo bitmapInfo(const BitmapPlan& p, glm::dvec2 localOrigin) {
    gpu::BitmapInfo b{};
    b.origin = glm::vec2(p.originWorld - localOrigin);
    b.texel = float(p.texel);
    b.coarseTexel = float(p.texel * double(1u << p.coarseShift));
    b.columns = p.columns;
    b.rows = p.rows;
    b.tileTexels = p.tileTexels;
    b.layerTexels = p.layerTexels;
    b.gutter = p.gutter;
    b.fineLimit = p.fineLimit;
    b.coarseSize = p.coarseSize;
    return b;
}

} // namespace tarmac
