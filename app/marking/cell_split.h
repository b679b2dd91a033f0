// Cells that adapt to density: a hashed cell whose list is long is split into n x n
// children (a two-level grid in the same hash), each listing only the segments that
// reach it (stroke plus the level's margin). n is chosen per cell, as fine as keeps
// shortening the lists, so memory grows only where markings are dense. The children's
// lists live in the cell lists (layout.h's kCellSplit): a pixel reads one more word.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "marking/grid.h"

namespace tarmac {

struct SplitOptions {
    uint32_t splitAbove = 8; // lists at most this long are left alone
    // A finer split is taken only if a point's list (the children's mean) shrinks to at
    // most this fraction: below a cell size of about the margin, halving it helps little.
    double gain = 0.7;
    double targetMean = 2;   // no finer than needed for this mean
    double minChildOfMargin = 1.0; // children no smaller than this fraction of the margin
    // Memory bound: a split may use at most this many words per entry of the cell's list.
    double wordsPerEntry = 8;
    unsigned threads = 0;
};

// An id's geometry as the split's tests need it: its chord, the chord's box, a bound on
// how far the curve strays from the chord (its support arcs' larger sagitta) and its reach.
struct SplitShape {
    glm::dvec2 a, b, lo, hi;
    double deviation, reach;
};
// Of the scene segments, then the stand-ins: global ids, once for every level.
std::vector<SplitShape> splitShapes(const std::vector<CurveSegment>& segments, const std::vector<CurveSegment>& standIns,
                                    unsigned threads);

struct SplitStats {
    uint32_t splitCells = 0; // hashed cells split
    uint32_t leaves = 0;     // lists a point can find (unsplit cells and children)
    uint32_t maxLeaf = 0;    // longest of them
    double meanLeaf = 0;     // per unit area: what a point finds on average in occupied cells
};

// Splits g's long cells in place and rewrites its lists compactly (lists no cell points
// to are dropped). `shapes` holds every id the lists hold.
SplitStats splitDenseCells(Grid& g, const std::vector<SplitShape>& shapes, const SplitOptions& options);

// The offset in g.lists of the list a world point finds in the hashed cell whose head is
// at `head` and whose corner is `cellLo`.
uint32_t leafAt(const Grid& g, uint32_t head, glm::dvec2 cellLo, glm::dvec2 world);

} // namespace tarmac
