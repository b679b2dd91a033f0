#include "airport/default_airport.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "airport/runway_markings.h"

namespace tarmac {

namespace {

constexpr double kFt = 0.3048;
const glm::vec4 kWhite{0.80f, 0.80f, 0.78f, 1}, kYellow{0.78f, 0.52f, 0.04f, 1};

glm::dvec2 leftOf(glm::dvec2 d) { return {-d.y, d.x}; }
glm::dvec2 heading(double deg) { return {std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)}; }

// A centre line traced by a turtle: straights and arcs, with points every few metres on
// arcs so that the renderer's circle rules reproduce them exactly.
struct Path {
    // From point i to i + 1: a straight, or an arc about `centre` sweeping the radius from
    // angle `from` by `sweep` degrees. Exact, so the pavement's edges are exact offsets.
    struct Step {
        bool arc = false;
        glm::dvec2 centre{0};
        double radius = 0, from = 0, sweep = 0;
    };
    std::vector<glm::dvec2> points;
    std::vector<double> headings; // at each point
    std::vector<Step> steps;
    glm::dvec2 at;
    double deg; // heading, degrees anticlockwise from +x

    Path(glm::dvec2 start, double headingDeg) : points{start}, headings{headingDeg}, at(start), deg(headingDeg) {}
    Path& straight(double metres) {
        at += metres * heading(deg);
        points.push_back(at);
        headings.push_back(deg);
        steps.push_back({});
        return *this;
    }
    // Turn by `turnDeg` (positive: left) on a circle of `radius`.
    Path& arc(double radius, double turnDeg) {
        double side = turnDeg > 0 ? 1 : -1;
        glm::dvec2 centre = at + side * radius * leftOf(heading(deg));
        int n = std::max(2, int(std::ceil(std::abs(turnDeg) / 15)));
        double start = deg - side * 90;
        for (int i = 1; i <= n; ++i) {
            points.push_back(centre + radius * heading(start + turnDeg * i / n));
            headings.push_back(deg + turnDeg * i / n);
            steps.push_back({true, centre, radius, start + turnDeg * (i - 1) / n, turnDeg / n});
        }
        deg += turnDeg;
        at = points.back();
        return *this;
    }
    // The point a fraction u along step i, offset by `offset` to the left, and the heading there.
    glm::dvec2 pointAt(size_t i, double u, double offset, double& headingDeg) const {
        headingDeg = headings[i] + u * (headings[i + 1] - headings[i]);
        const Step& st = steps[i];
        glm::dvec2 c = st.arc ? st.centre + st.radius * heading(st.from + u * st.sweep) : glm::mix(points[i], points[i + 1], u);
        return c + offset * leftOf(heading(headingDeg));
    }
};

// One edge of a ribbon (the centre line offset to the left by `offset`), as ring points
// with their headings, from where it first crosses the line y = `from` (or its start) to
// where it last crosses y = `to` (or its end): where a connector's pavement meets the
// runway's or the taxiway's edge, it stops on that edge, which the two then share.
struct EdgePoint {
    glm::dvec2 p;
    double headingDeg;
};
std::vector<EdgePoint> ribbonEdge(const Path& path, double offset, std::optional<double> from, std::optional<double> to) {
    const size_t steps = path.steps.size();
    auto y = [&](size_t i, double u) {
        double h;
        return path.pointAt(i, u, offset, h).y;
    };
    // The crossing of y = c within step i, by bisection (both ends' sides differ).
    auto crossing = [&](size_t i, double c) {
        double lo = 0, hi = 1;
        const bool below = y(i, 0) < c;
        for (int k = 0; k < 60; ++k) {
            double mid = 0.5 * (lo + hi);
            ((y(i, mid) < c) == below ? lo : hi) = mid;
        }
        double h;
        glm::dvec2 p = path.pointAt(i, 0.5 * (lo + hi), offset, h);
        p.y = c; // on the line itself, as the shared edge's other side has it
        return EdgePoint{p, h};
    };
    auto crosses = [&](size_t i, double c) { return (y(i, 0) < c) != (y(i, 1) < c); };
    size_t first = 0, last = steps; // the whole steps kept: points first+1 .. last-1 stay
    std::vector<EdgePoint> out;
    double h;
    // An edge that only touches its line (an exit's inner edge meets the taxiway's
    // tangentially where it ends) may miss it by a rounding error either way: then it
    // runs from its start or to its end, which lies on the line but for that error.
    bool cutFrom = false, cutTo = false;
    if (from) {
        while (first < steps && !crosses(first, *from)) ++first;
        cutFrom = first < steps;
        if (!cutFrom) first = 0;
    }
    if (to) {
        while (last > 0 && !crosses(last - 1, *to)) --last;
        cutTo = last > 0;
        if (!cutTo) last = steps;
    }
    out.push_back(cutFrom ? crossing(first, *from) : EdgePoint{path.pointAt(0, 0, offset, h), h});
    for (size_t i = first + 1; i < last; ++i) out.push_back({path.pointAt(i, 0, offset, h), h});
    out.push_back(cutTo ? crossing(last - 1, *to) : EdgePoint{path.pointAt(steps - 1, 1, offset, h), h});
    return out;
}

struct Builder {
    Scene scene;
    int grass, asphalt, concrete;
    bool triangles = false; // AirportSpec::pavementAsTriangles

    Builder() {
        scene.source = "<default airport>";
        scene.materials = {{.color = {0.10f, 0.19f, 0.05f, 1}},  // grass
                           {.color = {0.055f, 0.055f, 0.06f, 1}}, // asphalt
                           {.color = {0.30f, 0.29f, 0.27f, 1}}};  // concrete
        grass = 0, asphalt = 1, concrete = 2;
        scene.groundColor = {0.10f, 0.19f, 0.05f};
    }

    void region(const std::string& name, Ring ring, int material) {
        scene.regions.push_back({.name = name, .rings = {std::move(ring)}, .color = scene.materials[size_t(material)].color});
    }
    void rect(const std::string& name, glm::dvec2 lo, glm::dvec2 hi, int material) {
        if (triangles) {
            GroundMesh m{.name = name, .material = material};
            m.positions = {{lo, 0}, {hi.x, lo.y, 0}, {hi, 0}, {lo.x, hi.y, 0}};
            m.indices = {0, 1, 2, 0, 2, 3};
            scene.ground.push_back(m);
            return;
        }
        region(name, {.points = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}, .smooth = false}, material);
    }
    // Pavement of `width` along a centre line: as a region, its edges are the centre line's
    // exact offsets (arcs stay arcs), squared off at the ends; as triangles, a strip mitred
    // at the points, which is what the ground pass drew before 0.3.
    void ribbon(const std::string& name, const Path& path, double width, int material, std::optional<double> from = {},
                std::optional<double> to = {}) {
        const std::vector<glm::dvec2>& pts = path.points;
        const size_t n = pts.size();
        if (triangles) {
            GroundMesh m{.name = name, .material = material};
            for (size_t i = 0; i < n; ++i) {
                glm::dvec2 d = glm::normalize(pts[std::min(i + 1, n - 1)] - pts[i > 0 ? i - 1 : 0]);
                m.positions.push_back({pts[i] + 0.5 * width * leftOf(d), 0});
                m.positions.push_back({pts[i] - 0.5 * width * leftOf(d), 0});
                if (i > 0) {
                    uint32_t k = uint32_t(2 * i);
                    m.indices.insert(m.indices.end(), {k - 2, k - 1, k, k - 1, k + 1, k});
                }
            }
            scene.ground.push_back(m);
            return;
        }
        // Along the left edge, across the far end, back along the right edge and across the
        // near end (the fill grid orients even-odd rings itself); each end straight across,
        // or along the edge of the pavement it stops on.
        std::vector<EdgePoint> left = ribbonEdge(path, 0.5 * width, from, to);
        std::vector<EdgePoint> right = ribbonEdge(path, -0.5 * width, from, to);
        Ring ring;
        auto add = [&](glm::dvec2 p, glm::dvec2 arriving, glm::dvec2 leaving) {
            ring.points.push_back(p), ring.arriving.push_back(arriving), ring.leaving.push_back(leaving);
        };
        const glm::dvec2 farEnd = glm::normalize(right.back().p - left.back().p);
        const glm::dvec2 nearEnd = glm::normalize(left.front().p - right.front().p);
        for (size_t i = 0; i < left.size(); ++i) {
            glm::dvec2 d = heading(left[i].headingDeg);
            add(left[i].p, i == 0 ? nearEnd : d, i + 1 == left.size() ? farEnd : d);
        }
        for (size_t k = right.size(); k-- > 0;) {
            glm::dvec2 d = heading(right[k].headingDeg);
            add(right[k].p, k + 1 == right.size() ? farEnd : -d, k == 0 ? nearEnd : -d);
        }
        region(name, std::move(ring), material);
    }
    void line(const std::string& name, std::vector<glm::dvec2> pts, double width, glm::vec4 color, Cap cap,
              bool smooth = true) {
        scene.markings.push_back({.name = name, .points = std::move(pts), .smooth = smooth, .width = width, .cap = cap,
                                  .color = color});
    }
    // A filled bar: a 2-point strip with butt caps is exactly a rectangle.
    void bar(const std::string& name, glm::dvec2 centre, glm::dvec2 along, double length, double width) {
        line(name, {centre - 0.5 * length * along, centre + 0.5 * length * along}, width, kWhite, Cap::Butt, false);
    }
};

// Hold-short marking across a taxiway at `p`, with `towardRunway` the unit direction to
// the runway: four 6 in lines 12 in apart, the dashed pair (3 ft on, 3 ft off) on the
// runway side, the solid pair on the holding side.
void holdShort(Builder& b, glm::dvec2 p, glm::dvec2 towardRunway, double width) {
    glm::dvec2 across = leftOf(towardRunway);
    std::vector<glm::dvec2> dashed = {p + towardRunway * 0.3 - across * 0.5 * width, p + towardRunway * 0.3 + across * 0.5 * width};
    std::vector<glm::dvec2> solid = {p - towardRunway * 0.3 - across * 0.5 * width, p - towardRunway * 0.3 + across * 0.5 * width};
    b.scene.markings.push_back({.name = "hold-short dashed", .points = dashed, .smooth = false, .width = 0.15,
                                .cap = Cap::Butt, .color = kYellow, .dashOn = 3 * kFt, .dashOff = 3 * kFt, .lines = 2,
                                .spacing = 0.3});
    b.scene.markings.push_back({.name = "hold-short solid", .points = solid, .smooth = false, .width = 0.15, .cap = Cap::Butt,
                                .color = kYellow, .lines = 2, .spacing = 0.3});
}

// The point at arc length `d` along a polyline and its direction there.
glm::dvec2 alongPath(const std::vector<glm::dvec2>& pts, double d, glm::dvec2& dir) {
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        double len = glm::length(pts[i + 1] - pts[i]);
        dir = (pts[i + 1] - pts[i]) / len;
        if (d <= len) return pts[i] + dir * d;
        d -= len;
    }
    return pts.back();
}

} // namespace

Scene defaultAirport(const AirportSpec& s) {
    Builder b;
    b.triangles = s.pavementAsTriangles;
    const double half = 0.5 * s.runwayLength, hw = 0.5 * s.runwayWidth, ty = s.taxiwayOffset, tw = s.taxiwayWidth;
    // Entries turn onto the runway past its ends, so their lead-on lines meet the centre
    // line before the threshold stripes.
    const double r = s.turnRadius, entryX = half + 55;
    const double taxiEnd = entryX - r;                  // the parallel taxiway ends where they turn off
    const double apronLo = ty + 0.5 * tw + 15, apronHi = apronLo + 110;
    const double apronHalf = 0.5 * (s.stands + 1) * s.standSpacing, apronX = 1000;

    // Connectors, each traced from the parallel taxiway to the runway centre line... or the
    // other way round: an entry at each threshold (two 90 degree turns), and a high-speed
    // exit for each landing direction that leaves the runway at 30 degrees.
    std::vector<Path> connectors;
    for (int side : {-1, 1}) {
        Path entry({side * taxiEnd, ty}, side < 0 ? 180 : 0);
        double turn = side < 0 ? 90 : -90;
        entry.arc(r, turn).straight(ty - 2 * r).arc(r, turn);
        connectors.push_back(entry);
    }
    for (int side : {-1, 1}) {
        // side -1: landing on 09 (heading east) exits to the left; +1: on 27, to the right.
        Path exit({side * (half - s.exitDistance), 0}, side < 0 ? 0 : 180);
        double turn = side < 0 ? 30 : -30, r2 = 3 * r;
        exit.arc(500, turn);
        exit.straight((ty - exit.at.y - r2 * (1 - std::cos(M_PI / 6))) / std::sin(M_PI / 6));
        exit.arc(r2, -turn);
        connectors.push_back(exit);
    }

    // Ground, in painting order: grass (as triangles only: it is the ground colour, which
    // every ground pixel has under the regions), runway and taxiways, apron.
    if (b.triangles) b.rect("grass", {-half - 600, -500}, {half + 600, apronHi + 300}, b.grass);
    b.rect("runway", {-half - 70, -hw - 1.5}, {half + 70, hw + 1.5}, b.asphalt);
    b.rect("parallel taxiway", {-taxiEnd, ty - 0.5 * tw}, {taxiEnd, ty + 0.5 * tw}, b.asphalt);
    // The connectors' pavement stops on the runway's and the taxiway's edges, sharing them:
    // overlapping regions would meet at a slant (the exits merge into the taxiway over
    // tens of metres), where their coverages cannot be composited without knowing how
    // much of each other they cover (the pass assumes as little as they can).
    const double runwayEdge = hw + 1.5, taxiwayEdge = ty - 0.5 * tw;
    for (size_t i = 0; i < connectors.size(); ++i) {
        const bool entry = i < 2; // from the taxiway's end (abutting it) to the runway
        b.ribbon("connector " + std::to_string(i), connectors[i], tw, b.asphalt,
                 entry ? std::optional<double>() : runwayEdge, entry ? runwayEdge : taxiwayEdge);
    }
    b.rect("apron", {apronX - apronHalf, apronLo - 15}, {apronX + apronHalf, apronHi}, b.concrete);

    // Runway markings: precision at both ends, from the shared generator.
    RunwaySpec runway{.ends = {{-half, 0}, {half, 0}}, .width = s.runwayWidth,
                      .designators = {s.designators[0], s.designators[1]}};
    appendRunwayMarkings(runway, b.scene.markings);

    // Taxiway centre lines (yellow, 6 in) and hold-short markings on every connector.
    b.line("parallel taxiway centre line", {{-taxiEnd, ty}, {taxiEnd, ty}}, 0.15, kYellow, Cap::Butt, false);
    std::vector<std::pair<double, double>> southGaps;
    for (size_t i = 0; i < connectors.size(); ++i) {
        std::vector<glm::dvec2> cl = connectors[i].points;
        if (cl.front().y > cl.back().y) std::reverse(cl.begin(), cl.end()); // from the runway outwards
        b.line("connector centre line " + std::to_string(i), cl, 0.15, kYellow, Cap::Butt);
        glm::dvec2 dir{1, 0}, p = cl.front();
        for (double d = 0; d < 2000 && p.y < s.holdDistance; d += 0.25) p = alongPath(cl, d, dir);
        holdShort(b, p, -dir, tw);
        // Where the connector's pavement crosses the taxiway's south edge, the edge line
        // breaks for the whole crossing (wider when it crosses at a slant).
        for (double d = 0; d < 2000; d += 0.25) {
            p = alongPath(cl, d, dir);
            if (p.y >= ty - 0.5 * tw) break;
        }
        double halfGap = 0.5 * tw / std::max(0.2, std::abs(dir.y)) + 3;
        if (std::abs(p.x) < taxiEnd) southGaps.push_back({p.x - halfGap, p.x + halfGap});
    }
    // Taxiway edges: double 6 in yellow lines 6 in apart on the pavement edge, broken where
    // the connectors and the apron meet the taxiway.
    auto edge = [&](double y, std::vector<std::pair<double, double>> gaps) {
        double from = -taxiEnd;
        gaps.push_back({taxiEnd, 1e9});
        std::sort(gaps.begin(), gaps.end());
        for (auto [lo, hi] : gaps) {
            if (lo > from + 1)
                b.scene.markings.push_back({.name = "taxiway edge", .points = {{from, y}, {lo, y}}, .smooth = false,
                                            .width = 0.15, .cap = Cap::Butt, .color = kYellow, .lines = 2, .spacing = 0.3});
            from = std::max(from, hi);
        }
    };
    edge(ty - 0.5 * tw + 0.45, southGaps);
    edge(ty + 0.5 * tw - 0.45, {{apronX - apronHalf, apronX + apronHalf}});

    // Stands: lead-in lines leaving the taxiway centre line with a 90 degree turn, a stop
    // bar at each stand.
    std::vector<glm::dvec2> routeToStand;
    for (int k = 0; k < s.stands; ++k) {
        double x = apronX + (k - 0.5 * (s.stands - 1)) * s.standSpacing;
        Path lead({x - 40, ty}, 0);
        lead.arc(40, 90).straight(apronHi - 30 - (ty + 40));
        b.line("stand " + std::to_string(k + 1) + " lead-in", lead.points, 0.15, kYellow, Cap::Butt);
        b.bar("stand " + std::to_string(k + 1) + " stop bar", lead.at, {1, 0}, 4, 0.3);
        b.scene.markings.back().color = kYellow;
        if (k == s.stands / 2) routeToStand = lead.points;
    }

    // Where paths go: the runway, and a taxi route from the 09 landing's exit along the
    // taxiway to the middle stand.
    b.scene.runways.push_back({s.designators[0] + "/" + s.designators[1], {-half, 0}, {half, 0}, s.runwayWidth});
    b.scene.taxiRoute = connectors[2].points;
    b.scene.taxiRoute.insert(b.scene.taxiRoute.end(), routeToStand.begin(), routeToStand.end());
    b.scene.hasExtent = true;
    b.scene.extentMin = {-half - 600, -500};
    b.scene.extentMax = {half + 600, apronHi + 300};
    return b.scene;
}

} // namespace tarmac
