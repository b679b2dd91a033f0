#include "airport/apt_scene.h"

#include <algorithm>
#include <cmath>

#include "airport/apt_lines.h"
#include "airport/bezier_fit.h"
#include "airport/runway_markings.h"

namespace tarmac {

namespace {

// Joins between two segments whose tangents differ by less than this are smooth and stay
// in one marking (with the mean tangent); larger ones are corners, where the marking
// ends and the next begins. 0.05 degrees tilts the ends of a 20 m segment by under 5 mm,
// and is above the noise of 8-decimal handles.
constexpr double kCornerDeg = 0.05;

// Whether the airport's runways are marked to the FAA's rules (AC 150/5340-1M: no leading
// zero): the United States by its 1302 country, else by its 1302 region code (K1-K7 the
// contiguous states, PA Alaska, PH Hawaii, PG Guam, TJ Puerto Rico, TI the Virgin
// Islands), else by a four-letter code in K. Without either, the number as the file
// writes it.
bool underFaaRules(const AptAirport& a) {
    if (!a.country.empty()) return a.country == "United States";
    const std::string& r = a.regionCode;
    if (!r.empty())
        return r[0] == 'K' || r == "PA" || r == "PH" || r == "PG" || r == "TJ" || r == "TI";
    return a.icao.size() == 4 && a.icao[0] == 'K';
}

// Surface colours (linear RGB) by apt.dat surface code: 1 asphalt, 2 concrete, 3 grass,
// 4 dirt, 5 gravel, 12 dry lakebed, 13 water, 14 snow; 20-38 and 50-57 are version 1200's
// asphalt and concrete shades. 15 (transparent) draws nothing.
bool surfaceColor(int code, glm::vec4& c) {
    if (code == 15) return false;
    if (code == 1 || (code >= 20 && code <= 38)) c = {0.055f, 0.055f, 0.06f, 1};
    else if (code == 2 || (code >= 50 && code <= 57)) c = {0.30f, 0.29f, 0.27f, 1};
    else if (code == 3) c = {0.10f, 0.19f, 0.05f, 1};
    else if (code == 4) c = {0.20f, 0.13f, 0.07f, 1};
    else if (code == 5) c = {0.24f, 0.22f, 0.19f, 1};
    else if (code == 12) c = {0.45f, 0.40f, 0.32f, 1};
    else if (code == 13) c = {0.02f, 0.05f, 0.10f, 1};
    else if (code == 14) c = {0.80f, 0.80f, 0.82f, 1};
    else c = {0.055f, 0.055f, 0.06f, 1}; // unknown codes: asphalt
    return true;
}

// Asphalt and concrete (1, 2 and X-Plane 11/12's variants 20-38, 50-57) carry paint, and so
// does the transparent surface (15: paint with no surface drawn, over pavement that a
// photo or the host's ground shows, as X-Plane draws it); grass, dirt, gravel, dry
// lakebed, water and snow do not.
bool paved(int surface) {
    return surface == 1 || surface == 2 || surface == 15 || (surface >= 20 && surface <= 38) ||
           (surface >= 50 && surface <= 57);
}

struct LocalSegment {
    Cubic cubic;
    int line = 0;
};

double angleBetween(glm::dvec2 a, glm::dvec2 b) { return std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b)); }

// apt.dat line types (row 120's nodes, field 4): the taxiway centre line, plain and with
// its black border.
constexpr int kTaxiCentreLine = 1, kTaxiCentreLineBordered = 51;

class Builder {
public:
    Builder(AptImport& imp) : imp_(imp), frame_(imp.frame) {}

    // The chain's segments, each with `lineCode` if its start node carries it (else 0);
    // `lineCode` -1: each with its start node's first line type.
    std::vector<LocalSegment> segments(const AptChain& ch, bool count = true, int lineCode = -1) {
        std::vector<LocalSegment> segs;
        size_t n = ch.nodes.size(), last = ch.closed ? n : n - 1;
        for (size_t i = 0; i < last; ++i) {
            const AptNode& a = ch.nodes[i];
            const AptNode& b = ch.nodes[(i + 1) % n];
            int line = lineCode >= 0 ? (std::count(a.lineCodes.begin(), a.lineCodes.end(), lineCode) ? lineCode : 0)
                                     : (a.lineCodes.empty() ? 0 : a.lineCodes.front());
            for (const Cubic& piece : frame_.toLocal(Cubic{a.pos, a.out, b.in, b.pos})) segs.push_back({piece, line});
            if (count) imp_.stats.segments += 1, imp_.stats.lightSegments += a.lightCode ? 1 : 0;
        }
        if (count) imp_.stats.nodes += int(n);
        return segs;
    }

    // The chain's drawn lines, one pass per line type its nodes carry (in the order they
    // first appear): a marking of that type starts at a node that carries it and runs on
    // through the nodes that carry it too, broken at corners.
    void chainMarkings(const AptChain& ch, const std::string& name) {
        std::vector<int> codes;
        for (const AptNode& node : ch.nodes)
            for (int c : node.lineCodes)
                if (std::find(codes.begin(), codes.end(), c) == codes.end()) codes.push_back(c);
        segments(ch); // counts the chain's segments, nodes and lit segments once
        for (int code : codes) chainMarkingsOf(ch, segments(ch, false, code), name);
        // All the black of the chain's bordered lines under all their colour: a border
        // drawn after the yellow of the run before it (a new run starts at every corner)
        // painted a black notch into that yellow.
        for (Marking& m : borders_) imp_.scene.markings.push_back(std::move(m));
        for (Marking& m : strokes_) imp_.scene.markings.push_back(std::move(m));
        borders_.clear(), strokes_.clear();
    }

    // One line type's runs of segments with smooth joins (segments of other types: line 0).
    void chainMarkingsOf(const AptChain& ch, std::vector<LocalSegment> segs, const std::string& name) {
        size_t n = segs.size();
        auto joinsSmoothly = [&](size_t i) { // segment i into segment i + 1
            const LocalSegment &a = segs[i], &b = segs[(i + 1) % n];
            return a.line == b.line &&
                   std::abs(angleBetween(cubicTangent(a.cubic, 1), cubicTangent(b.cubic, 0))) < kCornerDeg * M_PI / 180;
        };
        for (const LocalSegment& s : segs) {
            if (s.line == 0) continue;
            if (lineStyle(s.line)) ++imp_.stats.markedSegments;
            else ++imp_.stats.unknownLineCodes[s.line];
        }
        // A closed chain starts its runs at a break, or is one closed run.
        size_t start = 0;
        bool loop = ch.closed;
        if (ch.closed) {
            for (size_t i = 0; i < n; ++i)
                if (!joinsSmoothly(i)) {
                    start = (i + 1) % n, loop = false;
                    break;
                }
        }
        size_t i = 0;
        while (i < n) {
            size_t first = i;
            while (i + 1 < n && (loop || joinsSmoothly((start + i) % n))) ++i;
            ++i;
            int line = segs[(start + first) % n].line;
            const LineStyle* style = lineStyle(line);
            if (!style) continue;
            // Cut points: (segment, parameter) with the tangent drawn there. At a smooth
            // join both segments share one point and the mean of their tangents, so the
            // pieces next to it are checked again with that tangent and cut further
            // where it does not fit.
            struct Cut {
                size_t seg;
                double s;
                glm::dvec2 t;
            };
            std::vector<Cut> cuts;
            for (size_t k = first; k < i; ++k) {
                size_t seg = (start + k) % n;
                const Cubic& c = segs[seg].cubic;
                std::vector<double> ss = subdivideCubic(c, kBezierTolerance);
                if (k == first) cuts.push_back({seg, 0, cubicTangent(c, 0)});
                else cuts.back().t = glm::normalize(cuts.back().t + cubicTangent(c, 0));
                for (size_t j = 1; j < ss.size(); ++j) cuts.push_back({seg, ss[j], cubicTangent(c, ss[j])});
            }
            if (loop) cuts.front().t = cuts.back().t = glm::normalize(cuts.front().t + cuts.back().t);
            std::vector<glm::dvec2> pts, tans;
            for (size_t j = 0; j < cuts.size(); ++j) {
                if (j > 0) {
                    // The piece from cuts[j - 1] to cuts[j] lies on one segment: the
                    // later cut's, or it starts at the earlier segment's end.
                    Cut a = cuts[j - 1], b = cuts[j];
                    if (a.seg != b.seg) a = {b.seg, 0, a.t};
                    const Cubic& c = segs[b.seg].cubic;
                    std::vector<Cut> inner;
                    refine(c, a, b, inner, 0);
                    for (const Cut& m : inner) pts.push_back(cubicPoint(c, m.s)), tans.push_back(m.t);
                }
                pts.push_back(cubicPoint(segs[cuts[j].seg].cubic, cuts[j].s));
                tans.push_back(cuts[j].t);
            }
            if (loop) { // the last point is the first again
                pts.pop_back(), tans.pop_back();
            }
            addStrokes(*style, line, pts, tans, loop, name);
            if ((line == kTaxiCentreLine || line == kTaxiCentreLineBordered) && !loop) {
                double length = 0;
                for (size_t j = 1; j < pts.size(); ++j) length += glm::length(pts[j] - pts[j - 1]);
                if (length > longestTaxiLength_) longestTaxiLength_ = length, longestTaxiLine_ = pts;
            }
        }
    }

    // The longest open run of taxiway centre line: the taxi path follows it (a route the
    // airport paints), where the scene's bounds would send the camera across the grass.
    std::vector<glm::dvec2> longestTaxiLine_;
    double longestTaxiLength_ = 0;
    std::vector<Marking> borders_, strokes_; // of the chain being drawn

    // Cuts strictly between a and b (one segment's parameters) until every piece, with the
    // tangents it is drawn with, fits.
    template <typename Cut>
    static void refine(const Cubic& c, const Cut& a, const Cut& b, std::vector<Cut>& out, int depth) {
        if (depth >= 8 || pieceFits(c, a.s, b.s, a.t, b.t, kBezierTolerance)) return;
        Cut m{b.seg, 0.5 * (a.s + b.s), cubicTangent(c, 0.5 * (a.s + b.s))};
        refine(c, a, m, out, depth + 1);
        out.push_back(m);
        refine(c, m, b, out, depth + 1);
    }

    void addStrokes(const LineStyle& style, int line, const std::vector<glm::dvec2>& pts,
                    const std::vector<glm::dvec2>& tans, bool closed, const std::string& name) {
        for (size_t k = 0; k < style.strokes.size(); ++k) {
            const LineStroke& s = style.strokes[k];
            Marking m{.name = name + " line " + std::to_string(line) + " stroke " + std::to_string(k)};
            for (size_t j = 0; j < pts.size(); ++j) {
                glm::dvec2 normal{-tans[j].y, tans[j].x}; // left of the direction of travel
                m.points.push_back(pts[j] + s.offset * normal);
                m.normals.push_back(normal);
            }
            m.closed = closed;
            m.width = s.width;
            // Solid single lines end round, so that corners (where one marking ends and
            // the next starts) join without a notch; dashes and parallel lines end cut,
            // and so does a border under any stroke that ends cut (its ends follow the
            // line's, instead of round black caps past square yellow ends).
            auto endsRound = [](const LineStroke& x) { return x.dashOn == 0 && x.lines == 1; };
            bool round = endsRound(s);
            if (s.border)
                for (const LineStroke& other : style.strokes) round = round && (other.border || endsRound(other));
            m.cap = round ? Cap::Round : Cap::Butt;
            m.color = s.color;
            m.dashOn = s.dashOn, m.dashOff = s.dashOff;
            m.lines = s.lines, m.spacing = s.spacing;
            // A bordered style's other strokes lie wholly on its border (it spans them all).
            if (!s.border && style.strokes.front().border) m.rim = style.strokes.front().color;
            (s.border ? borders_ : strokes_).push_back(std::move(m));
        }
    }

    // A closed chain as a filled region's ring: its nodes and cut points with the
    // Beziers' own tangents, cut until each piece fits within kBezierTolerance of its
    // Bezier as lines are (not flattened). A node where the tangents differ by less than
    // kCornerDeg takes their mean on both sides; a corner keeps each side's own.
    Ring pavementRing(const AptChain& ch) {
        std::vector<LocalSegment> all = segments(ch, false), segs;
        for (const LocalSegment& x : all)
            if (!(x.cubic.p0 == x.cubic.p3 && x.cubic.p1 == x.cubic.p0 && x.cubic.p2 == x.cubic.p3)) segs.push_back(x);
        Ring ring;
        const size_t n = segs.size();
        if (n == 0) return ring;
        std::vector<glm::dvec2> leave(n), arrive(n); // at node k: the curve arriving from k - 1, leaving along k
        for (size_t k = 0; k < n; ++k) {
            leave[k] = cubicTangent(segs[k].cubic, 0);
            arrive[k] = cubicTangent(segs[(k + n - 1) % n].cubic, 1);
            if (std::abs(angleBetween(arrive[k], leave[k])) < kCornerDeg * M_PI / 180)
                leave[k] = arrive[k] = glm::normalize(leave[k] + arrive[k]);
        }
        struct Cut {
            size_t seg;
            double s;
            glm::dvec2 t;
        };
        auto add = [&](glm::dvec2 p, glm::dvec2 leaving, glm::dvec2 arriving) {
            ring.points.push_back(p), ring.leaving.push_back(leaving), ring.arriving.push_back(arriving);
        };
        for (size_t k = 0; k < n; ++k) {
            const Cubic& c = segs[k].cubic;
            std::vector<double> ss = subdivideCubic(c, kBezierTolerance);
            add(c.p0, leave[k], arrive[k]);
            for (size_t j = 1; j < ss.size(); ++j) {
                Cut a{k, ss[j - 1], j == 1 ? leave[k] : cubicTangent(c, ss[j - 1])};
                Cut b{k, ss[j], j + 1 == ss.size() ? arrive[(k + 1) % n] : cubicTangent(c, ss[j])};
                std::vector<Cut> inner;
                refine(c, a, b, inner, 0);
                for (const Cut& m : inner) add(cubicPoint(c, m.s), m.t, m.t);
                if (j + 1 < ss.size()) add(cubicPoint(c, ss[j]), b.t, b.t);
            }
        }
        return ring;
    }

    // A 110 pavement: a filled region (its first chain the outer ring, the others holes),
    // and the lines its chains carry.
    void pavement(const AptFeature& f) {
        Region region{.name = "pavement " + f.name, .rings = {}, .color = {}, .rule = FillRule::EvenOdd};
        if (surfaceColor(f.surface, region.color)) {
            for (const AptChain& ch : f.chains) {
                Ring ring = pavementRing(ch);
                if (ring.points.size() >= 3) region.rings.push_back(std::move(ring));
                else ++imp_.stats.degenerateRings;
                imp_.stats.ringPoints += int(ring.points.size());
            }
            if (!region.rings.empty()) imp_.scene.regions.push_back(std::move(region));
        }
        for (const AptChain& ch : f.chains) chainMarkings(ch, "pavement " + f.name);
    }

    // A rectangle's surface, drawn after every pavement (X-Plane draws runways on top).
    void surfaceRectangle(const std::string& name, int surface, std::vector<glm::dvec2> corners) {
        Region r{.name = name, .rings = {Ring{.points = std::move(corners), .normals = {}, .smooth = false}}};
        if (surfaceColor(surface, r.color)) surfaces_.push_back(std::move(r));
    }

    void runway(const AptRunway& r) {
        ++imp_.stats.runways;
        RunwaySpec spec;
        spec.width = r.width;
        spec.dropLeadingZero = underFaaRules(imp_.airport);
        for (int e = 0; e < 2; ++e) {
            spec.ends[e] = frame_.toLocal(r.ends[e].pos);
            spec.displaced[e] = r.ends[e].displacedThreshold;
            spec.designators[e] = r.ends[e].designator;
            spec.marking[e] = runwayClassFromAptCode(r.ends[e].markings);
        }
        glm::dvec2 along = glm::normalize(spec.ends[1] - spec.ends[0]), across{-along.y, along.x};
        {
            glm::dvec2 a = spec.ends[0], b = spec.ends[1], h = across * (0.5 * r.width);
            surfaceRectangle("runway " + r.ends[0].designator + "/" + r.ends[1].designator, r.surface,
                             {a - h, b - h, b + h, a + h});
        }
        if (paved(r.surface)) appendRunwayMarkings(spec, imp_.scene.markings);
        else ++imp_.stats.unpavedRunways; // no paint on grass, dirt, gravel, snow or water
        if (r.shoulder != 0) ++imp_.stats.shouldersNotDrawn;
        imp_.scene.runways.push_back({r.ends[0].designator + "/" + r.ends[1].designator,
                                      spec.ends[0] + along * spec.displaced[0], spec.ends[1] - along * spec.displaced[1],
                                      r.width});
    }

    // A helipad: its surface, and on paved ones the ICAO marks (Annex 14 Volume II, 5.2.3
    // and 5.2.4): the heliport identification "H", 3 m high, 1.8 m wide, strokes 0.4 m,
    // its legs along the pad's heading, and the perimeter as a 0.3 m white line on the
    // pad's edge. Pads too small for them scale the H down to 60% of their shorter side.
    // Field 8 (markings) is 0 on every helipad of the shared test file; X-Plane draws its
    // default pad for it.
    void helipad(const AptHelipad& p) {
        ++imp_.stats.helipads;
        glm::dvec2 c = frame_.toLocal(p.pos);
        double a = p.heading * M_PI / 180; // true heading: clockwise from north
        glm::dvec2 along{std::sin(a), std::cos(a)}, across{along.y, -along.x};
        glm::dvec2 l = along * (0.5 * p.length), w = across * (0.5 * p.width);
        surfaceRectangle("helipad " + p.designator, p.surface, {c - l - w, c + l - w, c + l + w, c - l + w});
        if (!paved(p.surface)) return void(++imp_.stats.unpavedHelipads);
        const glm::vec4 white{0.80f, 0.80f, 0.78f, 1};
        const std::string name = "helipad " + p.designator;
        double edge = 0.3, inL = 0.5 * p.length - 0.5 * edge, inW = 0.5 * p.width - 0.5 * edge;
        if (inL > 0 && inW > 0)
            imp_.scene.markings.push_back(
                {.name = name + " perimeter",
                 .points = {c - along * inL - across * inW, c + along * inL - across * inW, c + along * inL + across * inW,
                            c - along * inL + across * inW},
                 .closed = true, .smooth = false, .width = edge, .cap = Cap::Butt, .color = white});
        double scale = std::min(1.0, 0.6 * std::min(p.length, p.width) / 3.0);
        double h = 3.0 * scale, half = 0.9 * scale, stroke = 0.4 * scale, legOffset = half - 0.5 * stroke;
        auto bar = [&](glm::dvec2 from, glm::dvec2 to, const char* part) {
            imp_.scene.markings.push_back({.name = name + " H " + part, .points = {from, to}, .smooth = false,
                                           .width = stroke, .cap = Cap::Butt, .color = white});
        };
        for (int side : {-1, 1})
            bar(c + across * (side * legOffset) - along * (0.5 * h), c + across * (side * legOffset) + along * (0.5 * h),
                "leg");
        bar(c - across * (legOffset - 0.5 * stroke), c + across * (legOffset - 0.5 * stroke), "bar");
    }

    std::vector<Region> surfaces_; // runways' and helipads'

private:
    AptImport& imp_;
    const LocalFrame& frame_;
};

} // namespace

AptImport buildAptScene(AptAirport airport, const std::string& source) {
    AptImport imp;
    imp.airport = std::move(airport);
    const AptAirport& a = imp.airport;
    // The 810 layout gives runways and taxiways as code-10 rows (centre, heading, length,
    // width), which this reader does not read: an airport made of them alone would open
    // empty, and an empty airport with exit 0 is worse than a refusal.
    if (a.runways.empty() && a.features.empty() && a.skippedRows.count(10))
        throw InputError(source + ":" + std::to_string(a.row) + ": " + a.icao + " is in the 810 layout (" +
                         std::to_string(a.skippedRows.at(10)) +
                         " code-10 runway and taxiway rows), which tarmac does not read; open it in WorldEditor "
                         "and save it as apt.dat 1000 or later");
    glm::dvec2 datum{0};
    imp.datumSource = "none";
    if (a.hasDatum) {
        datum = a.datum, imp.datumSource = "1302 datum";
    } else if (!a.runways.empty()) {
        datum = 0.5 * (a.runways[0].ends[0].pos + a.runways[0].ends[1].pos), imp.datumSource = "first runway";
    } else if (!a.helipads.empty()) {
        datum = a.helipads[0].pos, imp.datumSource = "first helipad";
    } else if (!a.features.empty()) {
        datum = a.features[0].chains[0].nodes[0].pos, imp.datumSource = "first node";
    }
    imp.frame = localFrame(datum);
    auto check = [&](glm::dvec2 latLon, int row, const char* what) {
        // A control point mirrored about its node (the handle before a 112 node) can pass
        // a pole, where the frame has no answer.
        if (!(std::abs(latLon.x) <= 90))
            throw InputError(source + ":" + std::to_string(row) + ": " + what +
                             " mirrored about its node passes a pole (latitude " + std::to_string(latLon.x) + ")");
        double d = glm::length(imp.frame.toLocal(latLon));
        if (!(d <= kMaxAirportRadius))
            throw InputError(source + ":" + std::to_string(row) + ": " + what + " is " + std::to_string(int(d / 1000)) +
                             " km from the airport's datum (at most " + std::to_string(int(kMaxAirportRadius / 1000)) +
                             " km)");
    };
    for (const AptRunway& r : a.runways)
        for (const AptRunwayEnd& e : r.ends) check(e.pos, r.row, "a runway end");
    for (const AptHelipad& h : a.helipads) check(h.pos, h.row, "a helipad");
    for (const AptFeature& f : a.features)
        for (const AptChain& ch : f.chains)
            for (const AptNode& n : ch.nodes) {
                check(n.pos, n.row, "a node");
                check(n.in, n.row, "a control point");
                check(n.out, n.row, "a control point");
            }
    Scene& s = imp.scene;
    s.source = source;
    s.groundColor = {0.10f, 0.19f, 0.05f}; // grass around the pavement
    Builder b(imp);
    for (const AptRunway& r : a.runways) b.runway(r);
    for (const AptHelipad& h : a.helipads) b.helipad(h);
    for (const AptFeature& f : a.features) {
        if (f.code == 110) ++imp.stats.pavements, b.pavement(f);
        else if (f.code == 120) {
            ++imp.stats.linearFeatures;
            for (const AptChain& ch : f.chains) b.chainMarkings(ch, f.name.empty() ? "line" : f.name);
        } else {
            ++imp.stats.boundaries; // the airport boundary draws nothing
        }
        imp.stats.nodeRecords += f.nodeRecords;
    }
    // Runways on top of taxiway pavement, as X-Plane draws them.
    for (Region& r : b.surfaces_) s.regions.push_back(std::move(r));
    s.taxiRoute = b.longestTaxiLine_;
    validateScene(s);
    return imp;
}

AptImport importAptDat(const std::string& path, const std::string& icao) {
    return buildAptScene(readAptDatFile(path, icao), path);
}

std::string importSummary(const AptImport& imp) {
    const AptImportStats& st = imp.stats;
    const AptAirport& a = imp.airport;
    std::string s = a.icao + ": " + std::to_string(st.runways) + " runways, " +
                    (st.helipads ? std::to_string(st.helipads) + " helipads, " : std::string()) +
                    std::to_string(st.pavements) +
                    " pavements, " + std::to_string(st.linearFeatures) + " linear features, " +
                    std::to_string(st.nodes) + " nodes, " + std::to_string(st.segments) + " segments -> " +
                    std::to_string(imp.scene.regions.size()) + " filled regions, " +
                    std::to_string(imp.scene.markings.size()) + " markings";
    // What the scene does not show, each under its own name (rows that were not read are not
    // "skipped lights").
    std::string left;
    auto add = [&](const std::string& what) { left += (left.empty() ? "" : "; ") + what; };
    if (st.lightSegments) add("lights on " + std::to_string(st.lightSegments) + " segments (not drawn)");
    if (!st.unknownLineCodes.empty()) add("line types not drawn: " + describeSkipped(st.unknownLineCodes));
    if (!a.skippedRows.empty()) add("rows not read: " + describeSkipped(a.skippedRows));
    if (st.unpavedRunways) add(std::to_string(st.unpavedRunways) + " unpaved runways' markings (they carry no paint)");
    if (st.unpavedHelipads) add(std::to_string(st.unpavedHelipads) + " unpaved helipads' markings (they carry no paint)");
    if (st.shouldersNotDrawn) add(std::to_string(st.shouldersNotDrawn) + " runway shoulders (not drawn)");
    if (a.emptyFeatures) add(std::to_string(a.emptyFeatures) + " empty features");
    if (a.droppedChains) add(std::to_string(a.droppedChains) + " chains of one point");
    if (st.degenerateRings) add(std::to_string(st.degenerateRings) + " pavement rings of fewer than three points");
    return left.empty() ? s : s + "; left out: " + left;
}

} // namespace tarmac
