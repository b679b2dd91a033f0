#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/command_setup.h"
#include "cli/commands.h"

namespace tarmac {

namespace {
// The process's peak resident set so far, as /proc/self/status gives it.
std::string peakMemory() {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return "unknown";
    char line[256];
    std::string out = "unknown";
    while (std::fgets(line, sizeof line, f))
        if (std::strncmp(line, "VmHWM:", 6) == 0) {
            out = line + 6;
            out.erase(0, out.find_first_not_of(" \t"));
            out.erase(out.find_last_not_of(" \t\n") + 1);
        }
    std::fclose(f);
    return out;
}

const char* kInfoHelp = R"(usage: tarmac info [SCENE] [--airport ICAO] [--terrain FILE] [--cell-size M]
                   [--filter-margin M] [--no-cell-split] [--no-overlap-shares]

Prints the scene's segment count, extent, ground geometry, domain grid (cell size, cells,
segments per cell), the bytes of every GPU buffer, how many segments later markings
overlap (far away each adds only what they leave showing; --no-overlap-shares: all of
it), the preprocessing time per phase and the peak memory (VmHWM). SCENE defaults to
the built-in default airport; an X-Plane apt.dat file (FILE.dat) needs --airport ICAO,
and info then also prints the airport's datum (the origin of its x east, y north frame)
and what the import drew and skipped. --terrain FILE (glTF) adds its triangles as the
ground surface the markings drape onto (the terrain draws).
)";
}

int runInfo(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kInfoHelp), 0;
    ParsedArgs p = parseArgs(args, {{"--cell-size", "--filter-margin", "--airport", "--terrain"}, {"--no-cell-split", "--no-overlap-shares"}});
    std::vector<std::string> details;
    const GridOptions options = gridOptions(p);
    PreparedScene s = prepareScene(loadScene(p, &details), options);
    const Grid& g = s.grid.levels[0];
    size_t segBytes = s.gpuSegments.size() * sizeof(gpu::Segment);
    size_t markBytes = s.gpuMarkings.size() * sizeof(gpu::Marking);
    size_t tableBytes = s.grid.table.size() * sizeof(glm::uvec2);
    size_t listBytes = s.grid.lists.size() * sizeof(uint32_t);
    size_t levelBytes = s.grid.levels.size() * sizeof(gpu::GridLevel);
    size_t vertexBytes = s.groundVertices.size() * sizeof(gpu::GroundVertex);
    size_t indexBytes = s.groundIndices.size() * sizeof(uint32_t);
    size_t textureBytes = 0;
    for (const Texture& t : s.scene.textures) textureBytes += t.rgba.size() * 4 / 3; // with mips
    glm::dvec2 lo, hi;
    sceneBounds(s.scene, lo, hi);
    std::printf("scene: %s\n", s.scene.source.c_str());
    for (const std::string& line : details) std::printf("%s\n", line.c_str());
    std::printf("markings: %zu\nsegments: %zu\n", s.scene.markings.size(), s.segments.size());
    if (!s.scene.regions.empty()) {
        const FillGridStats& f = s.fills.stats;
        std::printf("filled regions: %zu, %zu boundary pieces; fill pyramid: %zu levels, %zu headers (%zu cells inside a region), "
                    "%zu piece entries, longest list %u words, %zu cells without a clear reference point\n",
                    s.scene.regions.size(), f.pieces, s.fills.levels.size(), f.headers, f.insideCells, f.pieceEntries,
                    s.fills.longestList, f.crowdedPoints);
    }
    std::printf("extent: (%.1f, %.1f) to (%.1f, %.1f), %.0f x %.0f m\n", lo.x, lo.y, hi.x, hi.y, hi.x - lo.x, hi.y - lo.y);
    std::printf("ground: %zu meshes, %zu triangles (%zu flat, %zu raised, %zu terrain draws, %zu below the ground dropped), "
                "%zu textures\n",
                s.scene.ground.size(), s.groundTriangles, s.flatDraws.size(), s.raisedDraws.size(), s.terrainDraws.size(),
                s.droppedTriangles,
                s.scene.textures.size());
    for (const Runway& r : s.scene.runways)
        std::printf("runway %s: (%.1f, %.1f) to (%.1f, %.1f), %.0f m wide\n", r.name.c_str(), r.threshold1.x, r.threshold1.y,
                    r.threshold2.x, r.threshold2.y, r.width);
    std::printf("grid: %u x %u cells of %g m, origin (%.3f, %.3f); filter margin %g m\n", g.columns, g.rows, g.cellSize,
                g.origin.x, g.origin.y, g.filterMargin);
    std::printf("occupied cells: %u; cell table: %zu slots, longest probe %u\n", g.occupiedCells, g.table.size(), g.maxProbe);
    std::printf("segments per list: mean %.2f, max %u (%u dense cells split into %u lists)\n", g.meanSegmentsPerCell,
                g.maxSegmentsPerCell, g.splitCells, g.leafLists);
    std::printf("pyramid: %zu levels\n", s.grid.levels.size());
    for (size_t k = 0; k < s.grid.levels.size(); ++k) {
        const Grid& l = s.grid.levels[k];
        std::printf("  level %zu: margin %g m, %g m cells, %u occupied, %u split (%u lists), segments per list mean %.2f, "
                    "max %u\n",
                    k, l.filterMargin, l.cellSize, l.occupiedCells, l.splitCells, l.leafLists, l.meanSegmentsPerCell,
                    l.maxSegmentsPerCell);
    }
    std::printf("GPU buffers: segments %zu B, markings %zu B, cell table (list1) %zu B, cell lists (list2) %zu B, "
                "levels %zu B, frame uniforms %zu B, ground vertices %zu B, ground indices %zu B, textures %zu B; total %zu B\n",
                segBytes, markBytes, tableBytes, listBytes, levelBytes, sizeof(gpu::FrameUniforms), vertexBytes,
                indexBytes, textureBytes,
                segBytes + markBytes + tableBytes + listBytes + levelBytes + sizeof(gpu::FrameUniforms) + vertexBytes +
                    indexBytes + textureBytes);
    if (!s.segments.empty())
        std::printf("per scene segment: %.1f B of segment data (%zu stand-ins beside the %zu segments), %.1f B of cells\n",
                    double(segBytes) / double(s.segments.size()), s.grid.standIns.size(), s.segments.size(),
                    double(tableBytes + listBytes + levelBytes) / double(s.segments.size()));
    if (options.overlapShares && s.overlaps.measured)
        std::printf("overlap shares: %zu segments near later markings, %zu pairs\n", s.overlaps.segments, s.overlaps.pairs);
    else if (options.overlapShares)
        std::printf("overlap shares: not measured, over %zu pairs: far away overlaps add twice\n", kMaxOverlapPairs);
    std::printf("preprocessing: %.2f ms\n", s.prepareMs);
    // Per phase, summed over the pyramid's levels ("level 3 cells" counts as "cells").
    std::vector<std::pair<std::string, double>> phases;
    for (const PhaseTime& t : s.phases) {
        std::string name = t.name;
        if (name.rfind("level ", 0) == 0 && name.find(' ', 6) != std::string::npos) name = name.substr(name.find(' ', 6) + 1);
        auto it = std::find_if(phases.begin(), phases.end(), [&](const auto& e) { return e.first == name; });
        if (it == phases.end()) phases.emplace_back(name, t.ms);
        else it->second += t.ms;
    }
    for (const auto& [name, ms] : phases) std::printf("  %s: %.2f ms\n", name.c_str(), ms);
    std::printf("peak memory (VmHWM): %s\n", peakMemory().c_str());
    return 0;
}

} // namespace tarmac
