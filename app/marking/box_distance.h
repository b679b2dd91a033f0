// Distances between chords and axis-aligned boxes, for listing the cells a stroke reaches.
#pragma once
#include <algorithm>
#include <glm/glm.hpp>

namespace tarmac {

inline double pointSegmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

inline bool segmentsIntersect(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
    double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Whether the distance from the segment ab to the axis-aligned box [lo, hi] is at most r:
// it is when the segment meets the box, else when one of the distances between the
// segment's and the edges' ends and the other is, so the first such ends the test.
inline bool segmentNearBox(glm::dvec2 a, glm::dvec2 b, glm::dvec2 lo, glm::dvec2 hi, double r) {
    auto inside = [&](glm::dvec2 p) { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; };
    if (inside(a) || inside(b)) return 0 <= r;
    glm::dvec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    for (int i = 0; i < 4; ++i) {
        glm::dvec2 c = corners[i], d = corners[(i + 1) % 4];
        if (segmentsIntersect(a, b, c, d)) return 0 <= r;
        if (pointSegmentDistance(c, a, b) <= r || pointSegmentDistance(a, c, d) <= r || pointSegmentDistance(b, c, d) <= r)
            return true;
    }
    return false;
}

} // namespace tarmac
