// The built-in default airport, generated from dimensions rather than placed points: one
// precision runway marked to FAA AC 150/5340-1, a parallel taxiway with curved entries
// and exits, hold-short markings, and an apron with lead-in lines to three stands.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tarmac {

struct AirportSpec {
    double runwayLength = 3000; // metres, along world x, centred on the origin
    double runwayWidth = 45;    // 150 ft: 12 threshold stripes
    std::string designators[2] = {"09", "27"}; // at the west (x < 0) and east thresholds
    double taxiwayOffset = 180; // runway to parallel taxiway centre lines (+y), metres
    double taxiwayWidth = 23;   // 75 ft
    double turnRadius = 45;     // taxiway centre-line turns
    double exitDistance = 1800; // high-speed exits: from each threshold, metres
    double holdDistance = 75;   // hold-short lines from the runway centre line (250 ft)
    int stands = 3;
    double standSpacing = 80;
    // Pavement as ground triangles (and the grass as a rectangle), as before 0.3, instead
    // of filled regions: what the bench compares the fills with.
    bool pavementAsTriangles = false;
};

Scene defaultAirport(const AirportSpec& spec = {});

} // namespace tarmac
