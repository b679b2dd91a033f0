#include "airport/runway_markings.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "airport/stroke_font.h"

namespace tarmac {

namespace {

constexpr double kFt = 0.3048, kIn = 0.0254;
const glm::vec4 kWhite{0.80f, 0.80f, 0.78f, 1};

glm::dvec2 leftOf(glm::dvec2 d) { return {-d.y, d.x}; }

constexpr double kDesignatorRowGapFt = 20; // between a parallel runway's letter and its number

// How far past the threshold stripes' far end a designator reaches, feet: one row of
// glyphs, or two with a letter.
double designatorDepthFt(const std::string& designator) {
    return designatorRows(designator, false).letter.empty() ? kGlyphHeightFt
                                                            : 2 * kGlyphHeightFt + kDesignatorRowGapFt;
}

// A filled bar: a 2-point strip with butt caps is exactly a rectangle.
void bar(std::vector<Marking>& out, const std::string& name, glm::dvec2 centre, glm::dvec2 along, double length,
         double width) {
    out.push_back({.name = name, .points = {centre - 0.5 * length * along, centre + 0.5 * length * along}, .smooth = false,
                   .width = width, .cap = Cap::Butt, .color = kWhite});
}

// Threshold stripes per side by runway width (AC 150/5340-1M: 60, 75, 100, 150
// and 200 ft wide runways have 4, 6, 8, 12 and 16 stripes). The classes are taken a few
// feet below the FAA widths so that metric runways (23, 30, 45, 60 m) fall into them.
int stripesPerSide(double widthM) {
    double ft = widthM / kFt;
    return ft >= 195 ? 8 : ft >= 145 ? 6 : ft >= 97 ? 4 : ft >= 73 ? 3 : 2;
}

// Markings of one runway end: threshold at `t`, landing direction `h` (unit), `length`
// from the threshold to the far end.
void runwayEnd(std::vector<Marking>& out, const RunwaySpec& s, RunwayClass cls, glm::dvec2 t, glm::dvec2 h,
               double length, bool displaced, const std::string& designator) {
    glm::dvec2 right = -leftOf(h);
    const std::string end = "runway " + designator + " ";
    // Lateral dimensions below are the FAA's for a 150 ft runway; narrower runways scale
    // them with their width so that the bars stay on the pavement.
    double lateral = std::min(1.0, s.width / kFt / 145);
    if (displaced) // threshold bar: 10 ft wide across the runway (AC 150/5340-1M)
        bar(out, end + "threshold bar", t + h * (5 * kFt), right, s.width, 10 * kFt);
    if (cls >= RunwayClass::NonPrecision) {
        // Threshold: 150 ft stripes, 5.75 ft wide and apart, from 20 ft inside the threshold.
        int perSide = stripesPerSide(s.width);
        for (int side : {-1, 1})
            for (int k = 0; k < perSide; ++k) {
                double y = side * (5.75 + 5.75 / 2 + 11.5 * k) * kFt;
                bar(out, end + "threshold stripe", t + h * ((20 + 75) * kFt) + right * y, h, 150 * kFt, 5.75 * kFt);
            }
    }
    // Designator: 60 ft numerals with a 5 ft stroke, 40 ft past the threshold stripes,
    // read by the landing pilot (glyph up = landing direction); a parallel runway's letter
    // in a row of its own between the number and the threshold (UFC 3-260-01 3.7: "placed
    // between the designation numbers and the threshold"; FAA AC 150/5340-1M and ICAO
    // Annex 14 5.2.2 draw it so), the number 20 ft beyond it.
    DesignatorRows rows = designatorRows(designator, s.dropLeadingZero);
    double gap = 10 * kFt, width = kGlyphWidthFt * kFt;
    double along = (20 + 150 + 40) * kFt;
    for (const std::string& row : {rows.letter, rows.number}) {
        if (row.empty()) continue;
        double total = double(row.size()) * width + double(row.size() - 1) * gap;
        glm::dvec2 origin = t + h * along - right * (0.5 * total);
        for (size_t i = 0; i < row.size(); ++i)
            for (const GlyphStroke& g : glyph(row[i])) {
                std::vector<glm::dvec2> pts;
                for (glm::dvec2 p : g.points)
                    pts.push_back(origin + right * (double(i) * (width + gap) + p.x * kFt) + h * (p.y * kFt));
                out.push_back({.name = end + "designator " + row[i], .points = pts, .closed = g.closed,
                               .smooth = g.smooth, .width = kGlyphStrokeFt * kFt, .color = kWhite});
            }
        along += (kGlyphHeightFt + kDesignatorRowGapFt) * kFt;
    }
    // Aiming point: 150 x 30 ft bars from 1020 ft, inner edges 72 ft apart; on runways of
    // 4200 ft and more (AC 150/5340-1M places shorter runways' elsewhere: not
    // drawn).
    if (cls >= RunwayClass::Visual && length >= 4200 * kFt)
        for (int side : {-1, 1})
            bar(out, end + "aiming point", t + h * ((1020 + 75) * kFt) + right * (side * (36 + 15) * kFt * lateral), h,
                150 * kFt, 30 * kFt * lateral);
    // Touchdown zone: 75 x 6 ft bars in groups every 500 ft (3, -, 2, 2, 1, 1), inner edge
    // 36 ft from the centre line, 5 ft apart; up to the runway's middle.
    if (cls == RunwayClass::Precision) {
        const int groups[] = {3, 0, 2, 2, 1, 1};
        for (int g = 0; g < 6; ++g) {
            if ((500 + 500 * g + 75) * kFt > 0.5 * length) break;
            for (int side : {-1, 1})
                for (int k = 0; k < groups[g]; ++k) {
                    double y = side * (36 + 3 + 11 * k) * kFt * lateral;
                    bar(out, end + "touchdown zone", t + h * ((500 + 500 * g) + 37.5) * kFt + right * y, h, 75 * kFt,
                        6 * kFt);
                }
        }
    }
}

} // namespace

DesignatorRows designatorRows(const std::string& designator, bool dropLeadingZero) {
    DesignatorRows rows;
    for (char c : designator)
        if (std::isdigit((unsigned char)c)) rows.number += c;
        else if (c == 'L' || c == 'C' || c == 'R') rows.letter = std::string(1, c);
    if (dropLeadingZero && rows.number.size() == 2 && rows.number[0] == '0') rows.number.erase(0, 1);
    return rows;
}

RunwayClass runwayClassFromAptCode(int code) {
    switch (code) {
    case 1: return RunwayClass::Visual;
    case 2: case 4: case 6: return RunwayClass::NonPrecision; // FAA, UK, EASA non-precision
    case 3: case 5: case 7: return RunwayClass::Precision;    // FAA, UK, EASA precision
    default: return RunwayClass::None;
    }
}

void appendRunwayMarkings(const RunwaySpec& s, std::vector<Marking>& out) {
    glm::dvec2 h0 = glm::normalize(s.ends[1] - s.ends[0]), h1 = -h0;
    double length = glm::length(s.ends[1] - s.ends[0]);
    glm::dvec2 t0 = s.ends[0] + h0 * s.displaced[0], t1 = s.ends[1] + h1 * s.displaced[1];
    RunwayClass top = std::max(s.marking[0], s.marking[1]);
    double hw = 0.5 * s.width;
    // Side stripes on precision runways: 3 ft, outer edge on the pavement edge, the full
    // length (AC 150/5340-1M).
    if (top == RunwayClass::Precision)
        for (int side : {-1, 1}) {
            glm::dvec2 off = leftOf(h0) * (side * (hw - 1.5 * kFt));
            out.push_back({.name = "runway side stripe", .points = {s.ends[0] + off, s.ends[1] + off}, .smooth = false,
                           .width = 3 * kFt, .cap = Cap::Butt, .color = kWhite});
        }
    // Centre line between the designators: 120 ft stripes, 80 ft gaps, 36 in wide on
    // precision runways, 18 in on non-precision ones, 12 in on visual ones (AC 150/5340-1M
    // 2.4.2).
    if (top != RunwayClass::None) {
        double w = top == RunwayClass::Precision ? 36 * kIn : top == RunwayClass::NonPrecision ? 18 * kIn : 12 * kIn;
        // From 20 ft past each end's designator.
        glm::dvec2 a = t0 + h0 * ((20 + 150 + 40 + designatorDepthFt(s.designators[0]) + 20) * kFt),
                   b = t1 + h1 * ((20 + 150 + 40 + designatorDepthFt(s.designators[1]) + 20) * kFt);
        if (glm::dot(b - a, h0) > 0)
            out.push_back({.name = "runway centre line", .points = {a, b}, .smooth = false, .width = w, .cap = Cap::Butt,
                           .color = kWhite, .dashOn = 120 * kFt, .dashOff = 80 * kFt});
    }
    if (s.marking[0] != RunwayClass::None)
        runwayEnd(out, s, s.marking[0], t0, h0, length - s.displaced[0], s.displaced[0] > 0, s.designators[0]);
    if (s.marking[1] != RunwayClass::None)
        runwayEnd(out, s, s.marking[1], t1, h1, length - s.displaced[1], s.displaced[1] > 0, s.designators[1]);
}

} // namespace tarmac
