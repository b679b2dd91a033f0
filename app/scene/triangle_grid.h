// Triangles binned by their ground boxes into a uniform grid over their extent (about two
// a cell where they tile the ground): what the reference's ray trace walks and the
// terrain's height lookup reads, so that neither tests every triangle.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace tarmac {

struct GroundBox2 {
    glm::dvec2 lo, hi;
};

struct TriangleGrid {
    glm::dvec2 lo{0};
    double cell = 1; // metres
    int columns = 0, rows = 0;
    std::vector<uint32_t> start; // per cell, its first entry in items (columns * rows + 1)
    std::vector<uint32_t> items; // triangle indices, cell by cell

    bool empty() const { return columns == 0; }
    int column(double x) const { return std::clamp(int(std::floor((x - lo.x) / cell)), 0, columns - 1); }
    int row(double y) const { return std::clamp(int(std::floor((y - lo.y) / cell)), 0, rows - 1); }
    size_t index(int i, int j) const { return size_t(j) * size_t(columns) + size_t(i); }
};

// The grid of the triangles whose ground boxes are `boxes`, over [lo, hi]. Each box is
// shrunk by `inset` cells times (1 + the larger of columns and rows) before it is binned,
// a rounding margin: a grid's triangle that only touches a cell's side is then not listed
// there (a ray through that side meets it in its own cell). A box with no extent along an
// axis stays in one cell.
TriangleGrid buildTriangleGrid(const std::vector<GroundBox2>& boxes, glm::dvec2 lo, glm::dvec2 hi, double inset = 0);

} // namespace tarmac
