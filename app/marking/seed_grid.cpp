#include "marking/seed_grid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "marking/gpu_image_check.h"

namespace tarmac {

std::vector<uint32_t> chordCells(const Grid& grid, glm::dvec2 a, glm::dvec2 b) {
    std::vector<uint32_t> keys;
    // In cell units. Clip the chord to the grid's box [0, columns] x [0, rows] first
    // (Liang-Barsky), so the walk starts inside.
    glm::dvec2 p = (a - grid.origin) / grid.cellSize, q = (b - grid.origin) / grid.cellSize;
    glm::dvec2 d = q - p, hi(grid.columns, grid.rows);
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 2; ++k) {
        if (d[k] == 0) {
            if (p[k] < 0 || p[k] >= hi[k]) return keys;
            continue;
        }
        double ta = (0 - p[k]) / d[k], tb = (hi[k] - p[k]) / d[k];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
    }
    if (t0 > t1) return keys;
    glm::dvec2 start = p + t0 * d;
    auto cellOf = [&](double v, int k) { return std::clamp(int(std::floor(v)), 0, int(hi[k]) - 1); };
    int cell[2] = {cellOf(start.x, 0), cellOf(start.y, 1)};
    int last[2] = {cellOf((p + t1 * d).x, 0), cellOf((p + t1 * d).y, 1)};
    // Amanatides-Woo: tMax is the chord parameter of the next cell boundary per axis,
    // tDelta the parameter step across one cell.
    int step[2];
    double tMax[2], tDelta[2];
    for (int k = 0; k < 2; ++k) {
        step[k] = d[k] > 0 ? 1 : -1;
        if (d[k] == 0) {
            tMax[k] = tDelta[k] = std::numeric_limits<double>::infinity();
            continue;
        }
        double boundary = d[k] > 0 ? cell[k] + 1 : cell[k];
        tMax[k] = (boundary - p[k]) / d[k];
        tDelta[k] = 1.0 / std::abs(d[k]);
    }
    const int maxSteps = int(std::abs(last[0] - cell[0]) + std::abs(last[1] - cell[1])) + 1;
    for (int i = 0; i < maxSteps + 1; ++i) {
        keys.push_back(gpu::tm_cellKey(uint32_t(cell[0]), uint32_t(cell[1])));
        if (cell[0] == last[0] && cell[1] == last[1]) break;
        int k = tMax[0] < tMax[1] ? 0 : 1;
        if (tMax[k] > t1) break;
        cell[k] += step[k];
        tMax[k] += tDelta[k];
    }
    return keys;
}

Grid buildSeedGrid(const PreparedScene& scene) {
    Grid g;
    if (scene.grid.levels.empty()) {
        g.table.assign(2, glm::uvec2(gpu::kEmptyCellKey, 0));
        return g;
    }
    const Grid& fine = scene.grid.levels[0];
    g.cellSize = fine.cellSize;
    g.origin = fine.origin;
    g.columns = fine.columns;
    g.rows = fine.rows;
    g.filterMargin = 0;
    std::vector<uint64_t> entries;
    for (size_t i = 0; i < scene.segments.size(); ++i)
        for (uint32_t key : chordCells(g, scene.segments[i].p1, scene.segments[i].p2))
            entries.push_back((uint64_t(key) << 32) | i);
    fillCells(g, std::move(entries));
    return g;
}

PreparedScene prepareSeedScene(const PreparedScene& scene) {
    auto start = std::chrono::steady_clock::now();
    PreparedScene p = scene;
    GridPyramid& pyr = p.grid;
    pyr.levels = {buildSeedGrid(scene)};
    const Grid& g = pyr.levels[0];
    pyr.table = g.table;
    pyr.lists = g.lists;
    pyr.tableOffsets = {0};
    // Brute force and the coarsest list (unused by seed.frag, kept valid): every scene
    // segment.
    pyr.sceneList = pyr.coarsestList = uint32_t(pyr.lists.size());
    pyr.lists.push_back(uint32_t(scene.segments.size()));
    for (uint32_t i = 0; i < scene.segments.size(); ++i) pyr.lists.push_back(i);
    gpu::GridLevel l{};
    l.origin = glm::vec2(g.origin - p.localOrigin);
    l.cellSize = float(g.cellSize);
    l.margin = 0;
    l.columns = g.columns;
    l.rows = g.rows;
    l.tableOffset = 0;
    l.hashMask = uint32_t(g.table.size() - 1);
    l.maxProbe = g.maxProbe;
    p.gpuLevels = {l};
    GpuImageCheck check = checkGpuImages(p);
    if (!check.problem.empty()) throw std::logic_error("the seed's GPU buffers are inconsistent: " + check.problem);
    p.longestCellList = check.longestCellList;
    p.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return p;
}

} // namespace tarmac
