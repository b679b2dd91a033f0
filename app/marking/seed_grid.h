// The seed's grid: the published method's cell lists (METHOD.md, "Lists built from
// chords"). A segment is listed in exactly the cells its straight chord p1-p2 passes
// through, not widened by its half width, its bulge or any footprint, so strokes that
// reach a cell their chord misses are cut off there. That defect is what the seed
// method exists to show, so this grid must not be "fixed".
#pragma once
#include <vector>

#include "marking/grid.h"
#include "marking/prepared_scene.h"

namespace tarmac {

// The cells (keys, in traversal order, each once) that the chord a-b passes through, in
// the frame of `grid` (origin, cell size, columns and rows): an exact traversal
// (Amanatides-Woo), clipped to the grid.
std::vector<uint32_t> chordCells(const Grid& grid, glm::dvec2 a, glm::dvec2 b);

// One level over the scene segments of `scene` with the cell size and frame of its
// level 0, by chord-only membership; margin 0.
Grid buildSeedGrid(const PreparedScene& scene);

// A copy of `scene` whose pyramid is that one level (stand-ins are unlisted; their
// buffer entries stay, unused), with coarsestList and sceneList listing every scene
// segment. prepareMs is the time this took.
PreparedScene prepareSeedScene(const PreparedScene& scene);

} // namespace tarmac
