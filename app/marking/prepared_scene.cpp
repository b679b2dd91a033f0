#include "marking/prepared_scene.h"
#include "marking/tile_occupancy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/packing.hpp>

#include "marking/gpu_image_check.h"
#include "marking/parallel.h"

namespace tarmac {

static_assert(kMaxParallelLines == int(gpu::kMaxLinesPerMarking), "the shader bounds a marking's lines by the scene's limit");

namespace {

// Splits each mesh's triangles into flat, raised and terrain runs. Flat runs keep file
// order (they are painted over one another); raised and terrain ones are depth-tested.
// Over terrain every other triangle stands on it (depth-tested, no marking drapes on it),
// and none is dropped for lying below z = 0 (a valley may).
void prepareGround(PreparedScene& p) {
    if (p.segments.empty() && !p.scene.ground.empty()) {
        glm::dvec2 lo, hi;
        sceneBounds(p.scene, lo, hi);
        p.localOrigin = glm::floor(0.5 * (lo + hi));
    }
    const bool overTerrain = hasTerrain(p.scene);
    std::vector<uint32_t> raised, terrain;
    std::vector<std::pair<size_t, int>> raisedRuns, terrainRuns; // (count, material) in their order
    for (const GroundMesh& mesh : p.scene.ground) {
        uint32_t base = uint32_t(p.groundVertices.size());
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            glm::dvec3 local = mesh.positions[i] - glm::dvec3(p.localOrigin, 0);
            p.groundVertices.push_back({glm::vec3(local), mesh.uvs.empty() ? glm::vec2(0) : mesh.uvs[i]});
        }
        uint32_t flatStart = uint32_t(p.groundIndices.size());
        size_t raisedStart = raised.size(), terrainStart = terrain.size();
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            double zmin = 1e300, zmax = -1e300;
            for (int k = 0; k < 3; ++k) {
                double z = mesh.positions[mesh.indices[t + size_t(k)]].z;
                zmin = std::min(zmin, z), zmax = std::max(zmax, z);
            }
            ++p.groundTriangles;
            std::vector<uint32_t>* dst = &raised;
            if (mesh.terrain) dst = &terrain;
            else if (!overTerrain && zmax < -gpu::kFlatHeight) {
                ++p.droppedTriangles;
                continue;
            } else if (!overTerrain && zmin >= -gpu::kFlatHeight && zmax <= gpu::kFlatHeight) dst = &p.groundIndices;
            for (int k = 0; k < 3; ++k) dst->push_back(base + mesh.indices[t + size_t(k)]);
        }
        if (p.groundIndices.size() > flatStart)
            p.flatDraws.push_back({flatStart, uint32_t(p.groundIndices.size() - flatStart), mesh.material});
        if (raised.size() > raisedStart) raisedRuns.push_back({raised.size() - raisedStart, mesh.material});
        if (terrain.size() > terrainStart) terrainRuns.push_back({terrain.size() - terrainStart, mesh.material});
    }
    auto append = [&](const std::vector<uint32_t>& indices, const std::vector<std::pair<size_t, int>>& runs,
                      std::vector<GroundDraw>& draws) {
        uint32_t at = uint32_t(p.groundIndices.size());
        p.groundIndices.insert(p.groundIndices.end(), indices.begin(), indices.end());
        for (auto [count, material] : runs) {
            draws.push_back({at, uint32_t(count), material});
            at += uint32_t(count);
        }
    };
    append(raised, raisedRuns, p.raisedDraws);
    append(terrain, terrainRuns, p.terrainDraws);
}

} // namespace

PreparedScene prepareScene(Scene scene, const GridOptions& gridOptions) {
    auto start = std::chrono::steady_clock::now();
    PreparedScene p;
    PhaseClock clock(p.phases);
    p.scene = std::move(scene);
    p.segments = buildSegments(p.scene);
    clock.mark("curves");
    if (gridOptions.overlapShares) p.overlaps = shareOverlaps(p.scene, p.segments, gridOptions.threads);
    clock.mark("overlaps");
    p.grid = buildPyramid(p.scene, p.segments, gridOptions);
    clock.mark("");
    p.phases.pop_back();
    p.phases.insert(p.phases.end(), p.grid.phases.begin(), p.grid.phases.end());
    if (!p.segments.empty()) {
        const Grid& g = p.grid.levels[0];
        p.localOrigin = glm::floor(g.origin + 0.5 * g.cellSize * glm::dvec2(g.columns, g.rows));
    } else if (!p.scene.regions.empty()) {
        glm::dvec2 lo, hi;
        sceneBounds(p.scene, lo, hi);
        p.localOrigin = glm::floor(0.5 * (lo + hi));
    }
    p.fills = buildFillGrid(p.scene, p.localOrigin, gridOptions.filterMargin, uint32_t(p.grid.table.size()),
                            uint32_t(p.grid.lists.size()));
    clock.mark("fills");
    // Scene segments then stand-ins, each converted on its own: on all threads.
    const size_t sceneCount = p.segments.size();
    p.gpuSegments.resize(sceneCount + p.grid.standIns.size());
    parallelChunks(p.gpuSegments.size(), threadCount(gridOptions.threads), 16384, [&](size_t, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const CurveSegment& s = i < sceneCount ? p.segments[i] : p.grid.standIns[i - sceneCount];
            gpu::Segment g{};
            g.mid = glm::vec2(s.mid - p.localOrigin);
            g.dir = glm::vec2(s.dir);
            g.halfLength = float(s.halfLength);
            g.halfWidth = float(s.halfWidth);
            g.halfTan1 = float(s.s1 / (1 + s.c1)), g.halfTan2 = float(s.s2 / (1 + s.c2)); // c > 0 (end angles <= 80 deg)
            g.marking = s.marking;
            g.flags = s.flags;
            if (s.density < 1.0) g.flags |= uint32_t(glm::packHalf1x16(float(std::max(s.density, 1e-7)))) << gpu::kSegDensityShift;
            g.arcStart = float(s.arcStart);
            g.reach = float(s.reach);
            g.joinTurns = glm::packHalf2x16(glm::vec2(float(s.joinTurn1), float(s.joinTurn2)));
            g.farShare = float(s.farShare);
            p.gpuSegments[i] = g;
        }
    });
    for (size_t k = 0; k < p.grid.levels.size(); ++k) {
        const Grid& g = p.grid.levels[k];
        gpu::GridLevel l{};
        l.origin = glm::vec2(g.origin - p.localOrigin);
        l.cellSize = float(g.cellSize);
        l.margin = float(g.filterMargin);
        l.columns = g.columns;
        l.rows = g.rows;
        l.tableOffset = p.grid.tableOffsets[k];
        l.hashMask = uint32_t(g.table.size() - 1);
        l.maxProbe = g.maxProbe;
        p.gpuLevels.push_back(l);
    }
    if (!p.segments.empty()) {
        p.strokeLo = glm::dvec2(1e300), p.strokeHi = glm::dvec2(-1e300);
        for (const CurveSegment& s : p.segments) {
            double r = s.reach + s.halfLength;
            p.strokeLo = glm::min(p.strokeLo, s.mid - r);
            p.strokeHi = glm::max(p.strokeHi, s.mid + r);
        }
    }
    for (const Marking& m : p.scene.markings)
        p.gpuMarkings.push_back({m.color, float(m.dashOn), float(m.dashOff), float(m.spacing), uint32_t(m.lines),
                                 glm::packUnorm4x8(glm::clamp(m.rim, 0.0f, 1.0f)), 0, 0, 0});
    for (const Paint& paint : p.grid.paints)
        p.gpuMarkings.push_back({paint.colour, 0.0f, 0.0f, 0.0f, 1u, glm::packUnorm4x8(glm::clamp(paint.rim, 0.0f, 1.0f)), 0, 0, 0});
    // A builder's mistake here would be read by the GPU: an internal failure, named.
    GpuImageCheck check = checkGpuImages(p);
    if (!check.problem.empty()) throw std::logic_error("the prepared scene's GPU buffers are inconsistent: " + check.problem);
    p.longestCellList = check.longestCellList;
    clock.mark("GPU images");
    p.tileOccupancy = buildTileOccupancy(p);
    clock.mark("tile occupancy");
    prepareGround(p);
    clock.mark("ground");
    p.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return p;
}

namespace {
template <class T> size_t bytesOf(const std::vector<T>& v) { return v.capacity() * sizeof(T); }
} // namespace

size_t hostBytes(const PreparedScene& p) {
    const Scene& s = p.scene;
    size_t n = sizeof p + bytesOf(s.markings) + bytesOf(s.ground) + bytesOf(s.materials) + bytesOf(s.textures) +
               bytesOf(s.runways) + bytesOf(s.taxiRoute);
    for (const Marking& m : s.markings) n += bytesOf(m.points) + bytesOf(m.normals);
    for (const GroundMesh& g : s.ground) n += bytesOf(g.positions) + bytesOf(g.uvs) + bytesOf(g.indices);
    for (const Texture& t : s.textures) n += bytesOf(t.rgba);
    n += bytesOf(p.segments) + bytesOf(p.grid.levels) + bytesOf(p.grid.standIns) + bytesOf(p.grid.paints) +
         bytesOf(p.grid.table) + bytesOf(p.grid.lists) + bytesOf(p.grid.tableOffsets);
    for (const Grid& g : p.grid.levels) n += bytesOf(g.table) + bytesOf(g.lists);
    for (const LevelOccupancy& l : p.tileOccupancy.levels) n += bytesOf(l.sums);
    for (const Region& r : s.regions)
        for (const Ring& ring : r.rings) n += bytesOf(ring.points) + bytesOf(ring.normals);
    n += bytesOf(s.regions) + bytesOf(p.fills.pieces) + bytesOf(p.fills.gpuPieces) + bytesOf(p.fills.gpuRegions) +
         bytesOf(p.fills.table) + bytesOf(p.fills.lists) + bytesOf(p.fills.gpuLevels) + bytesOf(p.fills.levels);
    for (const Grid& g : p.fills.levels) n += bytesOf(g.table) + bytesOf(g.lists);
    n += bytesOf(p.gpuSegments) + bytesOf(p.gpuMarkings) + bytesOf(p.gpuLevels) + bytesOf(p.groundVertices) +
         bytesOf(p.groundIndices) + bytesOf(p.flatDraws) + bytesOf(p.raisedDraws) + bytesOf(p.terrainDraws);
    return n;
}

} // namespace tarmac
