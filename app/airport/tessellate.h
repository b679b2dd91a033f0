// Polygons with holes as triangles, by GLU's tessellator (libglu1-mesa, the SGI reference
// tessellator: robust to self-touching and overlapping rings). apt.dat's rings count by
// order, not winding: the first is the boundary, every later one a hole. So the first is
// wound anticlockwise and the others clockwise before tessellating with the positive
// winding rule: inside the boundary and outside every hole is +1, and where holes
// overlap each other it stays a hole.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace tarmac {

struct Triangulation {
    std::vector<glm::dvec2> positions;
    std::vector<uint32_t> indices; // triangle list
};

// Rings: closed, without repeating the first point. Returns no triangles when the rings
// enclose nothing (or the tessellator reports an error).
Triangulation tessellateRings(const std::vector<std::vector<glm::dvec2>>& rings);

} // namespace tarmac
