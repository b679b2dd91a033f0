// The scene prepared for the GPU: segments, the domain grid, and their buffer images in
// the shared layout, with the figures `tarmac info` reports.
#pragma once
#include <vector>

#include "marking/curve.h"
#include "marking/fill_grid.h"
#include "marking/grid_pyramid.h"
#include "marking/overlap.h"
#include "marking/tile_occupancy.h"
#include "layout.h"
#include "scene/scene.h"

namespace tarmac {

// A run of ground triangles with one material, drawn in file order.
struct GroundDraw {
    uint32_t firstIndex, indexCount;
    int material; // -1: white, untextured
};

struct PreparedScene {
    Scene scene;
    std::vector<CurveSegment> segments; // double precision, world frame
    GridPyramid grid; // level 0 is the fine grid
    glm::dvec2 localOrigin{0};           // world point that scene-local coordinates start from
    std::vector<gpu::Segment> gpuSegments;
    std::vector<gpu::Marking> gpuMarkings;
    std::vector<gpu::GridLevel> gpuLevels; // the pyramid's levels, scene-local
    FillGrid fills; // the filled regions' pieces and pyramid (empty without regions)
    TileOccupancy tileOccupancy;           // where the levels list anything, for skipping screen tiles
    uint32_t longestCellList = 0;          // the longest list a cell lookup returns (the coarsest set included)
    glm::dvec2 strokeLo{0}, strokeHi{0};   // world bounds of every stroke with its reach
    std::vector<gpu::GroundVertex> groundVertices; // scene-local
    std::vector<uint32_t> groundIndices;
    std::vector<GroundDraw> flatDraws;   // lying on z = 0: painter's order, no depth
    std::vector<GroundDraw> raisedDraws; // standing above it: depth-tested, hide markings
    std::vector<GroundDraw> terrainDraws; // the ground surface markings drape onto: depth-tested
    size_t groundTriangles = 0, droppedTriangles = 0; // dropped: wholly below the ground z = 0 (no terrain)
    OverlapStats overlaps; // what far away each segment adds of its ink (marking/overlap.h)
    double prepareMs = 0;
    std::vector<PhaseTime> phases; // curves, the pyramid's phases, GPU images, ground
};

// Builds segments and grid; positions go to the GPU relative to localOrigin (the scene's
// centre) so float keeps sub-millimetre precision across an airport.
PreparedScene prepareScene(Scene scene, const GridOptions& grid = {});

// The CPU memory a prepared scene holds (its vectors' capacities: the scene, segments,
// every level's grid, the flattened buffers' images, the ground), what a host keeps per
// scene beside its GPU buffers.
size_t hostBytes(const PreparedScene& p);

} // namespace tarmac
