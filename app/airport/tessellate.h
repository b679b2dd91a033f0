// Polygons with holes as triangles, by GLU's tessellator (libglu1-mesa, the SGI reference
// tessellator: robust to self-touching rings and to either winding). The odd winding
// rule makes every ring after the first a hole however it is wound, as apt.dat's ring
// order asks.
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
