#include "render/bitmap_mips.h"

#include <algorithm>

namespace tarmac {

std::vector<uint8_t> mipChain(const std::vector<uint8_t>& level0, uint32_t width, uint32_t height, uint32_t levels) {
    std::vector<uint8_t> out(level0);
    size_t src = 0;
    uint32_t w = width, h = height;
    for (uint32_t l = 1; l < levels; ++l) {
        uint32_t nw = std::max(1u, w >> 1), nh = std::max(1u, h >> 1);
        size_t dst = out.size();
        out.resize(dst + size_t(nw) * nh);
        for (uint32_t y = 0; y < nh; ++y)
            for (uint32_t x = 0; x < nw; ++x) {
                // An odd side (only at the 1-texel end of a chain) reads its last texel twice.
                uint32_t x0 = std::min(2 * x, w - 1), x1 = std::min(2 * x + 1, w - 1);
                uint32_t y0 = std::min(2 * y, h - 1), y1 = std::min(2 * y + 1, h - 1);
                const uint8_t* s = &out[src];
                uint32_t sum = s[size_t(y0) * w + x0] + s[size_t(y0) * w + x1] + s[size_t(y1) * w + x0] +
                               s[size_t(y1) * w + x1];
                out[dst + size_t(y) * nw + x] = uint8_t((sum + 2) / 4);
            }
        src = dst;
        w = nw, h = nh;
    }
    return out;
}

} // namespace tarmac
