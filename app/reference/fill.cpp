#include "reference/fill.h"

#include <algorithm>
#include <cmath>

namespace tarmac {

namespace {

// Signed crossings, to the right of p, of the horizontal line through p with one piece:
// +1 for each crossing upwards, -1 downwards. That is the chord's crossing (the end points
// are the piece's own, so neighbours agree on a vertex at p's height) plus the winding
// about p of the loop the curve makes with its chord, which is nonzero only between them:
// -1 where the curve bulges to the chord's left, +1 to its right.
int crossings(const CurveSegment& s, const GroundBox& box, glm::dvec2 p) {
    if (p.y < box.lo.y || p.y > box.hi.y || box.hi.x <= p.x) return 0;
    int total = 0;
    if ((s.p1.y > p.y) != (s.p2.y > p.y)) {
        double x = s.p1.x + (p.y - s.p1.y) * (s.p2.x - s.p1.x) / (s.p2.y - s.p1.y);
        if (x > p.x) total += s.p2.y > s.p1.y ? 1 : -1;
    }
    if (s.s1 == 0 && s.s2 == 0) return total; // straight
    glm::dvec2 q = toChordFrame(s, p);
    if (std::abs(q.x) >= s.halfLength) return total;
    double y = curveOffset(s, q.x);
    if (y > 0 && q.y > 0 && q.y < y) total -= 1;
    else if (y < 0 && q.y <= 0 && q.y > y) total += 1;
    return total;
}

} // namespace

FillTester::FillTester(const Region& r, uint32_t i) : region(&r), index(i) {
    box = {glm::dvec2(1e300), glm::dvec2(-1e300)};
    for (const Ring& ring : r.rings)
        for (const CurveSegment& s : ringSegments(ring)) {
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
    long b0 = std::clamp(long((b.lo.y - bandY0) / bandHeight), 0L, long(bands.size()) - 1);
    long b1 = std::clamp(long((b.hi.y - bandY0) / bandHeight), 0L, long(bands.size()) - 1);
    for (long k = b0; k <= b1; ++k)
        for (uint32_t i : bands[size_t(k)])
            if (pieceBoxes[i].meets(b)) return true;
    return false;
}

} // namespace tarmac
