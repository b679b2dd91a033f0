#include "gpu_scene.h"

#include <chrono>

namespace tarmac {

PreparedScene prepareScene(Scene scene, const GridOptions& gridOptions) {
    auto start = std::chrono::steady_clock::now();
    PreparedScene p;
    p.scene = std::move(scene);
    p.segments = buildSegments(p.scene);
    p.grid = buildGrid(p.segments, gridOptions);
    if (!p.segments.empty())
        p.localOrigin = glm::floor(p.grid.origin + 0.5 * p.grid.cellSize * glm::dvec2(p.grid.columns, p.grid.rows));
    for (const CurveSegment& s : p.segments) {
        gpu::Segment g{};
        g.mid = glm::vec2(s.mid - p.localOrigin);
        g.dir = glm::vec2(s.dir);
        g.halfLength = float(s.halfLength);
        g.halfWidth = float(s.halfWidth);
        g.c1 = float(s.c1), g.s1 = float(s.s1), g.c2 = float(s.c2), g.s2 = float(s.s2);
        g.marking = s.marking;
        g.flags = s.flags;
        g.arcStart = float(s.arcStart);
        g.reach = float(s.reach);
        p.gpuSegments.push_back(g);
    }
    for (const Marking& m : p.scene.markings)
        p.gpuMarkings.push_back({m.color, float(m.dashOn), float(m.dashOff), float(m.spacing), uint32_t(m.lines)});
    p.prepareMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return p;
}

} // namespace tarmac
