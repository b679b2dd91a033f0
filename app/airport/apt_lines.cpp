#include "airport/apt_lines.h"

#include <algorithm>
#include <map>

namespace tarmac {

namespace {

constexpr double kIn = 0.0254, kFt = 0.3048;
// Paint colours as the default airport's (linear RGB of worn FAA yellow and white).
const glm::vec4 kYellow{0.78f, 0.52f, 0.04f, 1}, kWhite{0.80f, 0.80f, 0.78f, 1};
const glm::vec4 kRed{0.60f, 0.03f, 0.02f, 1}, kOrange{0.85f, 0.25f, 0.02f, 1};
const glm::vec4 kBlue{0.02f, 0.10f, 0.55f, 1}, kGreen{0.03f, 0.35f, 0.06f, 1}, kBlack{0.01f, 0.01f, 0.01f, 1};

LineStroke solid(double width, glm::vec4 c, double offset = 0) { return {.offset = offset, .width = width, .color = c}; }
LineStroke dashed(double width, double on, double off, glm::vec4 c, double offset = 0) {
    return {.offset = offset, .width = width, .dashOn = on, .dashOff = off, .color = c};
}
LineStroke doubled(LineStroke s, double spacing) {
    s.lines = 2, s.spacing = spacing;
    return s;
}

// Runway holding position (AC 150/5340-1M): two solid and two dashed
// lines of width w with gaps of w (centres 2w apart), dashes 3 ft on, 3 ft off, the
// dashed pair on the runway side, which apt.dat puts on the left of the chain.
std::vector<LineStroke> runwayHold(double w, glm::vec4 c) {
    return {doubled(dashed(w, 3 * kFt, 3 * kFt, c, 2 * w), 2 * w), doubled(solid(w, c, -2 * w), 2 * w)};
}
// One dashed and one solid line of width w, w apart, the dashed on the left: the
// non-movement area boundary (AC 150/5340-1M: 6 in lines 6 in apart, dashes 3 ft on,
// 3 ft off), which is what apt.dat's "other hold" line draws.
std::vector<LineStroke> otherHold(double w, glm::vec4 c) {
    return {dashed(w, 3 * kFt, 3 * kFt, c, w), solid(w, c, -w)};
}
// ILS critical area holding position (AC 150/5340-1M): a ladder of two
// solid lines 2 ft apart joined by rungs; the rungs here are bars of width 2 ft + w along
// the chain, w long, every 10 ft (the figure's pairs of rungs drawn as one per 10 ft).
std::vector<LineStroke> ilsHold(double w, glm::vec4 c) {
    return {doubled(solid(w, c), 2 * kFt), dashed(2 * kFt + w, w, 10 * kFt - w, c)};
}

std::map<int, LineStyle> makeStyles() {
    const double w = 6 * kIn, wide = 12 * kIn;
    std::map<int, LineStyle> m;
    // Taxiway centre line: 6 in solid yellow (AC 150/5340-1M).
    m[1] = {"solid yellow (taxiway centre line)", {solid(w, kYellow)}};
    // Dashed taxiway edge: 6 in yellow, 15 ft on, 25 ft off (AC 150/5340-1M).
    m[2] = {"broken yellow", {dashed(w, 15 * kFt, 25 * kFt, kYellow)}};
    // Continuous taxiway edge: two 6 in lines 6 in apart (AC 150/5340-1M).
    m[3] = {"double solid yellow (taxiway edge)", {doubled(solid(w, kYellow), 2 * w)}};
    m[4] = {"runway holding position", runwayHold(w, kYellow)};
    m[5] = {"other holding position", otherHold(w, kYellow)};
    m[6] = {"ILS critical area holding position", ilsHold(w, kYellow)};
    // Enhanced taxiway centre line: dashed 6 in lines 6 in each side of the centre line,
    // 9 ft on, 3 ft off (AC 150/5340-1M).
    m[7] = {"taxiway centre line in a runway safety area",
            {solid(w, kYellow), doubled(dashed(w, 9 * kFt, 3 * kFt, kYellow), 4 * w)}};
    // Lane and queue lines have no FAA marking: 6 in dashes, 3 ft on, 9 ft off ("widely
    // separated", X-Plane's description), single or two 2 ft apart.
    m[8] = {"single lane queue", {dashed(w, 3 * kFt, 9 * kFt, kYellow)}};
    m[9] = {"double lane queue", {doubled(dashed(w, 3 * kFt, 9 * kFt, kYellow), 2 * kFt)}};
    // Wide versions: 12 in lines, the width AC 150/5340-1M allows (and requires at larger
    // airports) for centre lines and holding positions.
    m[10] = {"wide solid yellow", {solid(wide, kYellow)}};
    // Taxiway/taxiway intermediate holding position: one 12 in dashed yellow line, 3 ft on,
    // 3 ft off (AC 150/5340-1M).
    m[11] = {"taxiway holding position (wide)", {dashed(wide, 3 * kFt, 3 * kFt, kYellow)}};
    m[12] = {"runway holding position (wide)", runwayHold(wide, kYellow)};
    m[13] = {"other holding position (wide)", otherHold(wide, kYellow)};
    m[14] = {"ILS critical area holding position (wide)", ilsHold(wide, kYellow)};
    // Hatched yellow: no FAA dimension; 2 ft wide with 1 ft bars every 3 ft.
    m[19] = {"yellow hatched", {dashed(2 * kFt, 1 * kFt, 2 * kFt, kYellow)}};
    // Vehicle roadways (AC 150/5340-1M: white 6 in edge lines; the zipper edge is
    // two offset rows of 2 ft dashes, drawn here as one row over a solid edge line).
    m[20] = {"solid white (roadway edge)", {solid(w, kWhite)}};
    m[21] = {"white zipper (roadway edge at a taxiway)",
             {solid(w, kWhite, -w), dashed(w, 2 * kFt, 2 * kFt, kWhite, w)}};
    // Broken white lines: MUTCD broken line, 10 ft on, 30 ft off.
    m[22] = {"broken white", {dashed(w, 10 * kFt, 30 * kFt, kWhite)}};
    m[23] = {"broken white (roadway centre line)", {dashed(w, 10 * kFt, 30 * kFt, kWhite)}};
    m[24] = {"wide solid white", {solid(wide, kWhite)}};
    m[25] = {"wide broken white", {dashed(wide, 10 * kFt, 30 * kFt, kWhite)}};
    // Coloured lines (apron and stand markings) have no FAA dimension: 6 in, or 12 in wide.
    m[30] = {"solid red", {solid(w, kRed)}};
    m[31] = {"broken red", {dashed(w, 3 * kFt, 3 * kFt, kRed)}};
    m[32] = {"wide solid red", {solid(wide, kRed)}};
    m[40] = {"solid orange", {solid(w, kOrange)}};
    m[41] = {"solid blue", {solid(w, kBlue)}};
    m[42] = {"solid green", {solid(w, kGreen)}};
    // Black-bordered versions.
    std::map<int, LineStyle> bordered;
    for (auto& [code, style] : m) {
        if (code == 19) continue; // no bordered hatch (69 is not a line type)
        double lo = 1e9, hi = -1e9;
        for (const LineStroke& s : style.strokes) {
            double half = 0.5 * (s.width + (s.lines - 1) * s.spacing);
            lo = std::min(lo, s.offset - half), hi = std::max(hi, s.offset + half);
        }
        LineStroke under = solid(hi - lo + 2 * w, kBlack, 0.5 * (lo + hi));
        under.border = true;
        LineStyle b{style.name, {under}};
        b.strokes.insert(b.strokes.end(), style.strokes.begin(), style.strokes.end());
        bordered[code + 50] = b;
    }
    m.merge(bordered);
    return m;
}

} // namespace

const LineStyle* lineStyle(int code) {
    static const std::map<int, LineStyle> styles = makeStyles();
    auto it = styles.find(code);
    return it == styles.end() ? nullptr : &it->second;
}

} // namespace tarmac
