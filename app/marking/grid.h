// The domain grid (METHOD.md's list1 / list2): square cells over the ground, each listing
// the segments whose stroke, widened by the filter margin, reaches it. Only occupied
// cells are stored, in an open-addressing hash table keyed by the cell's corner, so
// memory grows with the markings and not with the airport's area.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "marking/curve.h"
#include "marking/phase_times.h"

namespace tarmac {

struct GridOptions {
    double filterMargin = 2.0; // metres: the largest pixel footprint half-extent served
    double cellSize = 0;       // 0: choose from the scene
    // Cell size choice: the smallest power of two whose lists hold at most this many
    // entries per segment (each segment in a few cells, few segments per cell), or
    // minEntries, whichever is more: a small scene can afford fine cells.
    double entriesPerSegment = 4.0;
    size_t minEntries = 16384;
    // Threads for preprocessing (0: the machine's, at most 8). The lists do not depend on it.
    unsigned threads = 0;
    // Split dense cells into finer children (marking/cell_split.h); off only to compare.
    bool splitDenseCells = true;
    // Far away each segment adds only the share of its ink later markings leave showing
    // (marking/overlap.h); off only to compare.
    bool overlapShares = true;
};

struct Grid {
    double cellSize = 1;
    double filterMargin = 0;
    glm::dvec2 origin{0};          // world corner of cell (0, 0)
    uint32_t columns = 0, rows = 0;
    std::vector<glm::uvec2> table; // list1: {key, offset into lists} or {kEmptyCellKey, 0}
    std::vector<uint32_t> lists;   // list2: per cell: count, then segment indices ascending (or a split)
    uint32_t maxProbe = 0;
    uint32_t occupiedCells = 0;
    uint32_t maxSegmentsPerCell = 0; // over the lists a point finds (split cells' leaves)
    double meanSegmentsPerCell = 0;
    uint32_t splitCells = 0;         // hashed cells split into smaller ones (cell_split.h)
    uint32_t leafLists = 0;          // the lists a point can find: unsplit cells and leaves
    std::vector<PhaseTime> phases; // where buildGrid spent its time
};

Grid buildGrid(const std::vector<CurveSegment>& segments, const GridOptions& options);

// Fills a grid's hash table (list1) and cell lists (list2) from (cell key << 32 | segment)
// entries, in any order with duplicates; the grid's frame (origin, size, cells) is the
// caller's. buildGrid and other membership rules (the seed's chords) share it.
void fillCells(Grid& g, std::vector<uint64_t> entries);
// The same from entries already ascending and without duplicates (buildGrid's sort).
void fillSortedCells(Grid& g, const std::vector<uint64_t>& entries);

// The segments listed for the cell holding a world point (empty outside every cell).
std::span<const uint32_t> cellSegments(const Grid& grid, glm::dvec2 world);

// Lower bound of the distance from a segment's curve to a point; used to list the cells a
// stroke reaches, and by tests. Exact to within the sub-chord deviation bound.
struct CurveHull {
    std::vector<glm::dvec2> vertices; // the curve as sub-chords
    double slack;                     // bound on the curve's distance from those chords
};
CurveHull curveHull(const CurveSegment& s);

// Every segment's hull, computed once and shared by the levels of the pyramid: the same
// vertices and slack as curveHull, kHullVertices per segment in one array.
constexpr int kHullVertices = 17;
struct HullTable {
    std::vector<glm::dvec2> vertices;
    std::vector<double> slack;
    // The vertices' largest distance from the chord of the first and last: how far the
    // curve bends, which the cell listing asks of every hull at every level.
    std::vector<double> deviation;
    const glm::dvec2* of(size_t i) const { return vertices.data() + i * kHullVertices; }
};
HullTable curveHulls(const std::vector<CurveSegment>& segments, unsigned threads);

// One level's hulls, segment by segment, pointing into HullTables that outlive the build.
struct HullRefs {
    std::vector<const glm::dvec2*> vertices;
    std::vector<double> slack, deviation;
};
Grid buildGrid(const std::vector<CurveSegment>& segments, const HullRefs& hulls, const GridOptions& options);

} // namespace tarmac
