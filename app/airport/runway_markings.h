// Runway markings generated from a runway's dimensions, to FAA AC 150/5340-1M:
// used by the default airport and by apt.dat runways (row 100).
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tarmac {

// FAA runway marking classes (apt.dat's codes 0-3; its UK and EASA codes 4-7 are drawn as
// the FAA class of the same kind).
enum class RunwayClass { None = 0, Visual = 1, NonPrecision = 2, Precision = 3 };

RunwayClass runwayClassFromAptCode(int code);

struct RunwaySpec {
    glm::dvec2 ends[2];              // world positions of the two runway ends
    double width = 45;               // metres
    double displaced[2] = {0, 0};    // displaced threshold of each end, metres from the end
    std::string designators[2];      // "09", "27L": digits and L, C, R (others get none)
    RunwayClass marking[2] = {RunwayClass::Precision, RunwayClass::Precision};
    // FAA's convention (AC 150/5340-1M: "a single-digit runway designation number is not
    // preceded by a zero"), for airports under it; otherwise the number as written (ICAO
    // Annex 14 5.2.2.4: "09").
    bool dropLeadingZero = false;
};

// What a designator paints: its number, and a parallel runway's letter (L, C or R) in a
// row of its own nearer the threshold; anything else in it is not painted.
struct DesignatorRows {
    std::string number, letter;
};
DesignatorRows designatorRows(const std::string& designator, bool dropLeadingZero);

// Appends the runway's markings: side stripes, centre line, then each end's threshold
// bar (when displaced), threshold stripes, designator, aiming point and touchdown zone as
// its class asks.
void appendRunwayMarkings(const RunwaySpec& spec, std::vector<Marking>& out);

} // namespace tarmac
