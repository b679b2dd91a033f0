#include "scene/texture_fit.h"

#include <stb_image_resize.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tarmac {

Texture fitTexture(const Texture& t, int maxSide) {
    if (t.width <= maxSide && t.height <= maxSide) return t;
    double scale = double(maxSide) / double(std::max(t.width, t.height));
    auto side = [&](int n) { return std::clamp(int(std::lround(n * scale)), 1, maxSide); };
    Texture out = t;
    out.width = side(t.width);
    out.height = side(t.height);
    out.rgba.assign(size_t(out.width) * size_t(out.height) * 4, 0);
    if (!stbir_resize_uint8_srgb(t.rgba.data(), t.width, t.height, 0, out.rgba.data(), out.width, out.height, 0, 4, 3, 0))
        throw std::runtime_error("cannot downscale a texture (out of memory)");
    return out;
}

} // namespace tarmac
