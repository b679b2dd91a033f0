// An apt.dat airport as a tarmac scene in its local frame (local_frame.h): linear
// features and pavement edge lines as styled markings from their Bezier chains, runways
// with generated FAA markings, pavement as ground triangles.
#pragma once
#include <map>
#include <string>

#include "airport/apt_dat.h"
#include "airport/local_frame.h"
#include "scene/scene.h"

namespace tarmac {

// The drawn curve through the marking points stays within this of the Bezier chain.
constexpr double kBezierTolerance = 0.01;
// Pavement outlines (straight polygon edges) stay within this of their Bezier edges.
constexpr double kPavementTolerance = 0.02;
// Nodes, control points and runway ends farther than this from the datum are refused:
// no airport is that large, the frame's error grows with the square of the distance, and
// curves that long would be cut into millions of pieces.
constexpr double kMaxAirportRadius = 50000;

struct AptImportStats {
    int pavements = 0, linearFeatures = 0, boundaries = 0;
    int nodeRecords = 0;   // node rows in those features
    int nodes = 0;         // after merging split corners and repeats
    int segments = 0;      // Bezier segments between nodes (including closing ones)
    int markedSegments = 0; // segments with a line type tarmac draws
    int lightSegments = 0; // segments with a light code (not drawn)
    std::map<int, int> unknownLineCodes; // code -> segments, not drawn
    int runways = 0;
    int unpavedRunways = 0;   // grass, dirt, gravel, lakebed, snow, water: surface only, no paint
    int helipads = 0;         // row 102: surface, and the H and perimeter when paved
    int unpavedHelipads = 0;
    int shouldersNotDrawn = 0; // runways whose shoulder (row 100 field 3) is not drawn
    int ringPoints = 0;      // points of the pavements' rings (nodes and the curve fit's cuts)
    int degenerateRings = 0; // chains of fewer than three distinct points (dropped)
};

struct AptImport {
    Scene scene;
    AptAirport airport;
    LocalFrame frame;
    std::string datumSource; // "1302 datum", "first runway", "first helipad", "first node", "none"
    AptImportStats stats;
};

// Reads `icao` from `path` and builds its scene. Throws InputError as readAptDat does.
AptImport importAptDat(const std::string& path, const std::string& icao);
AptImport buildAptScene(AptAirport airport, const std::string& source);

// One line: what was imported and what was skipped (rows, lights, unknown line types).
std::string importSummary(const AptImport& imp);

} // namespace tarmac
