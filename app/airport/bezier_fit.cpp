#include "airport/bezier_fit.h"

#include <algorithm>
#include <cmath>

namespace tarmac {

glm::dvec2 cubicPoint(const Cubic& c, double s) {
    double r = 1 - s;
    return r * r * r * c.p0 + 3 * r * r * s * c.p1 + 3 * r * s * s * c.p2 + s * s * s * c.p3;
}

namespace {

glm::dvec2 derivative(const Cubic& c, double s) {
    double r = 1 - s;
    return 3.0 * (r * r * (c.p1 - c.p0) + 2 * r * s * (c.p2 - c.p1) + s * s * (c.p3 - c.p2));
}

double size(const Cubic& c) {
    return glm::length(c.p1 - c.p0) + glm::length(c.p2 - c.p1) + glm::length(c.p3 - c.p2);
}

glm::dvec2 firstNonZero(std::initializer_list<glm::dvec2> vs, double eps) {
    for (glm::dvec2 v : vs)
        if (glm::length(v) > eps) return glm::normalize(v);
    return {1, 0};
}

double angleFrom(glm::dvec2 e, glm::dvec2 t) { return std::atan2(e.x * t.y - e.y * t.x, glm::dot(e, t)); }

// Halves [s0, s1] until `fits(s0, s1)` or `maxDepth` halvings, handing each piece's end to
// `emit`, in order.
template <typename Fits, typename Emit>
void bisect(double s0, double s1, int depth, int maxDepth, const Fits& fits, const Emit& emit) {
    if (depth >= maxDepth || fits(s0, s1)) return emit(s1);
    double m = 0.5 * (s0 + s1);
    bisect(s0, m, depth + 1, maxDepth, fits, emit);
    bisect(m, s1, depth + 1, maxDepth, fits, emit);
}

} // namespace

glm::dvec2 cubicTangent(const Cubic& c, double s) {
    double eps = 1e-12 * std::max(1.0, size(c));
    if (s <= 0) return firstNonZero({c.p1 - c.p0, c.p2 - c.p0, c.p3 - c.p0}, eps);
    if (s >= 1) return firstNonZero({c.p3 - c.p2, c.p3 - c.p1, c.p3 - c.p0}, eps);
    glm::dvec2 d = derivative(c, s);
    if (glm::length(d) > eps) return glm::normalize(d);
    return firstNonZero({cubicPoint(c, std::min(1.0, s + 1e-6)) - cubicPoint(c, std::max(0.0, s - 1e-6))}, 0);
}

bool pieceFits(const Cubic& c, double s0, double s1, glm::dvec2 t0, glm::dvec2 t1, double tol) {
    glm::dvec2 a = cubicPoint(c, s0), b = cubicPoint(c, s1);
    double h = 0.5 * glm::length(b - a);
    if (h < 1e-9) return true;
    glm::dvec2 e = (b - a) / (2 * h), n{-e.y, e.x}, mid = 0.5 * (a + b);
    double a1 = angleFrom(e, t0), a2 = -angleFrom(e, t1);
    // Beyond this the piece is far from a circle anyway, and the renderer would split it.
    const double kMaxAngle = 45 * M_PI / 180;
    if (std::abs(a1) > kMaxAngle || std::abs(a2) > kMaxAngle) return false;
    const int kSamples = 16;
    for (int k = 1; k < kSamples; ++k) {
        glm::dvec2 q = cubicPoint(c, s0 + (s1 - s0) * k / kSamples) - mid;
        double x = glm::dot(q, e), y = glm::dot(q, n);
        if (std::abs(x) > h) return false;
        double y1 = supportCircleOffset(h, a1, x), y2 = supportCircleOffset(h, a2, x);
        if (std::max(std::abs(y - y1), std::abs(y - y2)) > tol) return false;
    }
    return true;
}

double supportCircleOffset(double h, double angle, double x) {
    double u = std::clamp(x / h, -1.0, 1.0), q = std::max(0.0, (1 - u) * (1 + u));
    double sn = std::sin(angle), cs = std::cos(angle);
    // The sagitta h q sin / (cos + sqrt(cos^2 + q sin^2)): finite as the angle goes to 0.
    return h * q * sn / (cs + std::sqrt(cs * cs + q * sn * sn));
}

std::vector<double> subdivideCubic(const Cubic& c, double tolerance) {
    std::vector<double> out{0.0};
    bisect(
        0, 1, 0, 20,
        [&](double s0, double s1) { return pieceFits(c, s0, s1, cubicTangent(c, s0), cubicTangent(c, s1), tolerance); },
        [&](double s) { out.push_back(s); });
    return out;
}

} // namespace tarmac

namespace tarmac {

namespace {
double chordDistance(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    glm::dvec2 d = b - a;
    double len = glm::length(d);
    if (len < 1e-12) return glm::length(p - a);
    return std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)) / len;
}

// Whether the chord from s0 to s1 stays within `tol` of the curve at three inner points.
bool chordFits(const Cubic& c, double s0, double s1, double tol) {
    glm::dvec2 a = cubicPoint(c, s0), b = cubicPoint(c, s1);
    double worst = 0;
    for (int k = 1; k < 4; ++k) worst = std::max(worst, chordDistance(a, b, cubicPoint(c, s0 + (s1 - s0) * k / 4)));
    return worst <= tol;
}
} // namespace

void flattenCubic(const Cubic& c, double tolerance, std::vector<glm::dvec2>& out) {
    // Start split in four: a cubic's chord test at three points can miss an S bend.
    for (int k = 0; k < 4; ++k)
        bisect(
            k / 4.0, (k + 1) / 4.0, 0, 16, [&](double s0, double s1) { return chordFits(c, s0, s1, tolerance); },
            [&](double s) { out.push_back(cubicPoint(c, s)); });
}

} // namespace tarmac
