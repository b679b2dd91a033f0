#include "scene/triangle_grid.h"

namespace tarmac {

TriangleGrid buildTriangleGrid(const std::vector<GroundBox2>& boxes, glm::dvec2 lo, glm::dvec2 hi, double inset) {
    TriangleGrid g;
    if (boxes.empty()) return g;
    g.lo = lo;
    glm::dvec2 size = hi - lo;
    g.cell = std::max(0.01, std::sqrt(std::max(size.x * size.y, 1e-4) / (0.5 * double(boxes.size()))));
    g.columns = std::max(1, int(std::ceil(size.x / g.cell)));
    g.rows = std::max(1, int(std::ceil(size.y / g.cell)));
    const double in = inset * g.cell * (1 + double(std::max(g.columns, g.rows)));
    auto range = [&](const GroundBox2& b, int& i0, int& j0, int& i1, int& j1) {
        i0 = g.column(b.lo.x + in), i1 = std::max(i0, g.column(b.hi.x - in));
        j0 = g.row(b.lo.y + in), j1 = std::max(j0, g.row(b.hi.y - in));
    };
    g.start.assign(size_t(g.columns) * g.rows + 1, 0);
    for (const GroundBox2& b : boxes) {
        int i0, j0, i1, j1;
        range(b, i0, j0, i1, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) ++g.start[g.index(i, j) + 1];
    }
    for (size_t k = 1; k < g.start.size(); ++k) g.start[k] += g.start[k - 1];
    g.items.resize(g.start.back());
    std::vector<uint32_t> fill(g.start.begin(), g.start.end() - 1);
    for (uint32_t n = 0; n < boxes.size(); ++n) {
        int i0, j0, i1, j1;
        range(boxes[n], i0, j0, i1, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) g.items[fill[g.index(i, j)]++] = n;
    }
    return g;
}

} // namespace tarmac
