#include "reference/fill.h"

#include <algorithm>
#include <cmath>

namespace tarmac {

namespace {

// Signed crossings, to the right of p, of the horizontal line through p with one piece:
// +1 for each crossing upwards, -1 downwards. The end points are the piece's own, so
// neighbours agree on a vertex at p's height (counted on the side above).
int crossings(const CurveSegment& s, const GroundBox& box, glm::dvec2 p) {
    if (p.y < box.lo.y || p.y > box.hi.y || box.hi.x <= p.x) return 0;
    auto above = [&](glm::dvec2 q) { return q.y > p.y; };
    if (box.lo.x > p.x) return int(above(s.p2)) - int(above(s.p1)); // wholly to the right
    constexpr int kSteps = 64;
    int total = 0;
    double x0 = -s.halfLength;
    glm::dvec2 q0 = s.p1;
    for (int i = 1; i <= kSteps; ++i) {
        double x1 = i == kSteps ? s.halfLength : -s.halfLength + 2 * s.halfLength * i / kSteps;
        glm::dvec2 q1 = i == kSteps ? s.p2 : curvePoint(s, x1);
        if (above(q0) != above(q1)) {
            double a = x0, b = x1;
            bool aboveA = above(q0);
            for (int k = 0; k < 60; ++k) {
                double m = 0.5 * (a + b);
                if (above(curvePoint(s, m)) == aboveA) a = m;
                else b = m;
            }
            if (curvePoint(s, 0.5 * (a + b)).x > p.x) total += aboveA ? -1 : 1;
        }
        x0 = x1;
        q0 = q1;
    }
    return total;
}

} // namespace

FillTester::FillTester(const Region& r, uint32_t i) : region(&r), index(i) {
    box = {glm::dvec2(1e300), glm::dvec2(-1e300)};
    for (const Ring& ring : r.rings)
        for (const CurveSegment& s : polylineSegments(ring.points, ring.normals, true, ring.smooth)) {
            pieces.push_back(s);
            // The curve stays within its larger support arc's sagitta of the chord.
            double bulge = s.halfLength * std::max(std::abs(s.s1 / (1 + s.c1)), std::abs(s.s2 / (1 + s.c2))) + 1e-9;
            GroundBox b{glm::min(s.p1, s.p2) - bulge, glm::max(s.p1, s.p2) + bulge};
            pieceBoxes.push_back(b);
            box.lo = glm::min(box.lo, b.lo), box.hi = glm::max(box.hi, b.hi);
        }
    size_t count = std::clamp<size_t>(pieces.size() / 4, 1, 4096);
    bandY0 = box.lo.y;
    bandHeight = std::max((box.hi.y - box.lo.y) / double(count), 1e-9);
    bands.resize(count);
    for (uint32_t k = 0; k < pieces.size(); ++k) {
        long b0 = std::clamp(long((pieceBoxes[k].lo.y - bandY0) / bandHeight), 0L, long(count) - 1);
        long b1 = std::clamp(long((pieceBoxes[k].hi.y - bandY0) / bandHeight), 0L, long(count) - 1);
        for (long b = b0; b <= b1; ++b) bands[size_t(b)].push_back(k);
    }
}

bool FillTester::contains(glm::dvec2 p) const {
    if (!box.contains(p)) return false;
    long b = std::clamp(long((p.y - bandY0) / bandHeight), 0L, long(bands.size()) - 1);
    int winding = 0;
    for (uint32_t k : bands[size_t(b)]) winding += crossings(pieces[k], pieceBoxes[k], p);
    return region->rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0;
}

bool FillTester::boundaryMeets(const GroundBox& b) const {
    if (!box.meets(b)) return false;
    for (const GroundBox& pb : pieceBoxes)
        if (pb.meets(b)) return true;
    return false;
}

} // namespace tarmac
