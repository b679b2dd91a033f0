// X-Plane apt.dat (versions 850 to 12xx): a streaming reader that returns one airport's
// rows as they are written, in geographic coordinates. Row layouts follow Laminar
// Research's apt.dat 1100/1200 specification (checked against WorldEditor's reader);
// turning them into a scene is apt_scene.h's job.
#pragma once
#include <glm/glm.hpp>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace tarmac {

// A chain node after split-corner merging. Positions and handles are (lat, lon) degrees.
// `in` and `out` are the Bezier control points before and after the node; a straight
// side's handle is the node itself.
struct AptNode {
    glm::dvec2 pos{0};
    glm::dvec2 in{0}, out{0};
    // Line types of the segment that starts here, in the record's order (none: no line).
    // WorldEditor writes several on one node (`111 lat lon 20 22`): each is its own
    // marking, which runs on while the following nodes carry the same code.
    std::vector<int> lineCodes;
    int lightCode = 0; // light type of that segment (0: none); lights are not markings
    int row = 0;       // file line of the node's (last) record
};

// Nodes up to an end (115/116: open) or a close (113/114: the last node joins the first).
struct AptChain {
    std::vector<AptNode> nodes;
    bool closed = false;
    int row = 0; // file line of the chain's first node
};

// A 110 pavement (rings: the first the outer boundary, the others holes), a 120 linear
// feature or a 130 boundary.
struct AptFeature {
    int code = 0;         // 110, 120 or 130
    int surface = 0;      // 110 only: 1 asphalt, 2 concrete, 3 grass, 4 dirt, 5 gravel, ...
    std::string name;
    std::vector<AptChain> chains;
    int nodeRecords = 0; // node rows as written, before merging
    int row = 0;
};

struct AptRunwayEnd {
    std::string designator;
    glm::dvec2 pos{0};          // (lat, lon) of the runway end
    double displacedThreshold = 0; // metres
    double blastPad = 0;        // metres
    int markings = 0;           // 0 none, 1 visual, 2 non-precision, 3 precision, 4/5 UK, 6/7 EASA
};

struct AptRunway {
    double width = 0; // metres
    int surface = 0;
    int shoulder = 0; // 0 none, 1 asphalt, 2 concrete (field 3)
    AptRunwayEnd ends[2];
    int row = 0;
};

// Row 102: a helicopter landing pad, a rectangle centred on its position.
struct AptHelipad {
    std::string designator; // "H1"
    glm::dvec2 pos{0};      // (lat, lon) of its centre
    double heading = 0;     // true heading of its length, degrees
    double length = 0, width = 0; // metres
    int surface = 0, markings = 0;
    int row = 0;
};

struct AptAirport {
    std::string icao, name;
    int headerCode = 1; // 1 land airport, 16 seaplane base, 17 heliport
    int version = 0;    // the file's
    int row = 0;        // file line of the airport header
    bool hasDatum = false;
    glm::dvec2 datum{0}; // (lat, lon) from 1302 datum_lat / datum_lon
    std::string country, regionCode; // 1302 country, 1302 region_code ("United States", "K2")
    std::vector<AptRunway> runways;
    std::vector<AptHelipad> helipads;
    std::vector<AptFeature> features; // in file order (pavement draw order)
    std::map<int, int> skippedRows;   // row code -> count, for rows this reader does not use
    int nodeRecords = 0;              // node rows read (111-116)
    int mergedRecords = 0;            // node rows folded into a split corner or repeat (kept chains)
    int droppedNodeRecords = 0;       // node rows of dropped chains
    int emptyFeatures = 0;            // 110/120/130 without a usable chain, dropped
    int droppedChains = 0;            // chains of fewer than 2 (open) or 3 (closed) distinct nodes
};

// Reads `in` (the file called `source` in messages) up to the end of airport `icao`,
// stopping there. Throws InputError "source:line: what" on a malformed row of that
// airport or a bad header, and "source: no airport ICAO (closest: ...)" when it is not
// in the file. Rows of other airports are not parsed beyond their header's code.
AptAirport readAptDat(std::istream& in, const std::string& source, const std::string& icao);

// Opens `path` and reads airport `icao` from it.
AptAirport readAptDatFile(const std::string& path, const std::string& icao);

// Every airport code in the file, in order (for tests and `info`).
std::vector<std::string> aptDatAirports(std::istream& in, const std::string& source);

// Up to `count` codes nearest to `icao` by edit distance, nearest first.
std::vector<std::string> closestCodes(const std::vector<std::string>& codes, const std::string& icao, size_t count);

// "14 x2, 1302 x9": the skipped rows for a one-line report.
std::string describeSkipped(const std::map<int, int>& skipped);

} // namespace tarmac
