#include "reference/surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tarmac {

RaySurface::RaySurface(const Scene& scene, const HeightField* field) {
    std::vector<Triangle> guide;
    for (const GroundMesh& m : scene.ground)
        for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            glm::dvec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]], c = m.positions[m.indices[i + 2]];
            if (field && m.terrain) {
                const glm::dvec3 up(0, 0, field->meshTolerance);
                guide.push_back({a + up, b - a, c - a, true});
            } else {
                triangles_.push_back({a, b - a, c - a, m.terrain});
            }
        }
    if (field) {
        field_ = *field;
        guide_.reset(new RaySurface(std::move(guide)));
    }
    build();
}

RaySurface::RaySurface(std::vector<Triangle> triangles) : triangles_(std::move(triangles)) { build(); }

void RaySurface::build() {
    const double inf = std::numeric_limits<double>::infinity();
    lo_ = glm::dvec3(inf), hi_ = glm::dvec3(-inf);
    for (const Triangle& t : triangles_) {
        glm::dvec3 b = t.a + t.e1, c = t.a + t.e2;
        lo_ = glm::min(lo_, glm::min(t.a, glm::min(b, c)));
        hi_ = glm::max(hi_, glm::max(t.a, glm::max(b, c)));
    }
    if (triangles_.empty()) return;
    std::vector<GroundBox2> boxes;
    for (const Triangle& t : triangles_) {
        glm::dvec3 b = t.a + t.e1, c = t.a + t.e2;
        boxes.push_back({glm::dvec2(glm::min(t.a, glm::min(b, c))), glm::dvec2(glm::max(t.a, glm::max(b, c)))});
    }
    grid_ = buildTriangleGrid(boxes, glm::dvec2(lo_), glm::dvec2(hi_), 1e-9);
    cellTop_.assign(size_t(grid_.columns) * grid_.rows, -inf);
    for (size_t cell = 0; cell + 1 < grid_.start.size(); ++cell)
        for (uint32_t k = grid_.start[cell]; k < grid_.start[cell + 1]; ++k) {
            const Triangle& t = triangles_[grid_.items[k]];
            cellTop_[cell] = std::max(cellTop_[cell], std::max(t.a.z, std::max(t.a.z + t.e1.z, t.a.z + t.e2.z)));
        }
}

bool RaySurface::offsets(glm::dvec2 lo, glm::dvec2 hi, const glm::dvec3& n, double c, double& low, double& high) const {
    bool any = triangleOffsets(lo, hi, n, c, low, high);
    double l, h;
    // The field lies between its guide and the guide lowered by twice the tolerance.
    if (guide_ && guide_->triangleOffsets(lo, hi, n, c, l, h)) {
        const double drop = 2 * field_.meshTolerance * std::abs(n.z);
        low = any ? std::min(low, l - drop) : l - drop;
        high = any ? std::max(high, h + drop) : h + drop;
        any = true;
    }
    return any;
}

bool RaySurface::triangleOffsets(glm::dvec2 lo, glm::dvec2 hi, const glm::dvec3& n, double c, double& low,
                                 double& high) const {
    if (triangles_.empty()) return false;
    const int i0 = grid_.column(lo.x), i1 = grid_.column(hi.x), j0 = grid_.row(lo.y), j1 = grid_.row(hi.y);
    low = std::numeric_limits<double>::infinity(), high = -low;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
            for (uint32_t k = grid_.start[grid_.index(i, j)]; k < grid_.start[grid_.index(i, j) + 1]; ++k) {
                const Triangle& t = triangles_[grid_.items[k]];
                for (const glm::dvec3& p : {t.a, t.a + t.e1, t.a + t.e2}) {
                    double d = glm::dot(n, p) - c;
                    low = std::min(low, d), high = std::max(high, d);
                }
            }
    return low <= high;
}

bool RaySurface::hit(const glm::dvec3& eye, const glm::dvec3& v, double& tHit, bool& ground) const {
    if (!guide_) return trace(eye, v, tHit, ground);
    double t = 0, f = 0;
    bool standing = trace(eye, v, t, ground); // what stands on the field: never ground
    if (!fieldHit(eye, v, f)) {
        tHit = t;
        return standing;
    }
    if (!standing || f < t) t = f, ground = true;
    tHit = t;
    return true;
}

// The ray's first meeting with the field: from where it meets the raised guide (over the
// field), sphere tracing in one dimension. Along the ray the gap z - height changes at
// most |v.z| + maxSlope |v.xy| per unit of t, so a step of gap / that rate cannot pass the
// surface. A ray whose gap grows past twice the tolerance is over the guide again (it
// passes over a crest) and meets the guide further on; an eye already that low starts
// tracing where it is.
bool RaySurface::fieldHit(const glm::dvec3& eye, const glm::dvec3& v, double& tHit) const {
    const double rate = std::abs(v.z) + field_.maxSlope * glm::length(glm::dvec2(v));
    const double tol = field_.meshTolerance, settled = 1e-5; // metres: the gap counted as a hit
    if (!(rate > 0)) return false;
    auto gap = [&](double t) { return eye.z + t * v.z - field_.height(glm::dvec2(eye) + t * glm::dvec2(v)); };
    double t = 0, g = gap(0);
    for (int guideHits = 0; guideHits < 1000; ++guideHits) {
        if (g > 2 * tol) {
            double along;
            bool ground;
            if (!guide_->trace(eye + t * v, v, along, ground)) return false;
            t += along;
            g = gap(t);
            if (g < -1e-9 * (1 + std::abs(eye.z) + t * std::abs(v.z)))
                throw std::logic_error("the height field lies above its mesh raised by the tolerance");
        }
        for (int step = 0; g <= 2 * tol; ++step) {
            if (g <= settled) {
                tHit = t;
                return true;
            }
            // A ray this close to tangent for this long is beyond what the trace resolves:
            // say so rather than report a crossing further on.
            if (step == 1000000) throw std::logic_error("a ray grazes the height field too long to trace");
            t += g / rate;
            g = gap(t);
        }
    }
    throw std::logic_error("a ray passes over the height field's guide 1000 times");
}

bool RaySurface::trace(const glm::dvec3& eye, const glm::dvec3& v, double& tHit, bool& ground) const {
    if (triangles_.empty()) return false;
    // Where the ray is inside the triangles' box (padded by a rounding margin).
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    const double pad = 1e-9 * (1 + glm::length(hi_ - lo_) + glm::length(eye));
    for (int k = 0; k < 3; ++k) {
        double l = lo_[k] - pad, h = hi_[k] + pad;
        if (v[k] == 0) {
            if (eye[k] < l || eye[k] > h) return false;
            continue;
        }
        double a = (l - eye[k]) / v[k], b = (h - eye[k]) / v[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a), t1 = std::min(t1, b);
    }
    if (!(t0 <= t1)) return false;
    // Amanatides and Woo's walk through the cells the ray's ground track crosses.
    const double cell = grid_.cell;
    glm::dvec2 p = glm::dvec2(eye + t0 * v);
    int i = grid_.column(p.x), j = grid_.row(p.y);
    const int si = v.x > 0 ? 1 : -1, sj = v.y > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    auto boundary = [&](int c, int s, double origin, double dir) {
        if (dir == 0) return inf;
        double edge = (c + (s > 0 ? 1 : 0)) * cell;
        return (edge - origin) / dir;
    };
    const glm::dvec2 o = glm::dvec2(eye) - glm::dvec2(lo_);
    double tx = boundary(i, si, o.x, v.x), ty = boundary(j, sj, o.y, v.y);
    const double dx = v.x != 0 ? cell / std::abs(v.x) : inf, dy = v.y != 0 ? cell / std::abs(v.y) : inf;
    double best = inf;
    bool bestGround = false;
    const double tMin = 1e-9 * (1 + glm::length(eye));
    double enter = t0;
    for (;;) {
        const size_t c = grid_.index(i, j);
        const double exit = std::min(tx, ty);
        // A ray that stays above the cell's highest point meets nothing in it.
        const double lowest = eye.z + v.z * (v.z < 0 ? std::min(exit, t1) : enter);
        for (uint32_t k = lowest <= cellTop_[c] + pad ? grid_.start[c] : grid_.start[c + 1]; k < grid_.start[c + 1]; ++k) {
            const Triangle& tri = triangles_[grid_.items[k]];
            // Moller and Trumbore.
            glm::dvec3 pv = glm::cross(v, tri.e2);
            double det = glm::dot(tri.e1, pv);
            if (det == 0) continue;
            double inv = 1.0 / det;
            glm::dvec3 s = eye - tri.a;
            double u = glm::dot(s, pv) * inv;
            if (u < 0 || u > 1) continue;
            glm::dvec3 q = glm::cross(s, tri.e1);
            double w = glm::dot(v, q) * inv;
            if (w < 0 || u + w > 1) continue;
            double t = glm::dot(tri.e2, q) * inv;
            if (t > tMin && t < best) best = t, bestGround = tri.ground;
        }
        if (best <= exit || exit > t1) break;
        enter = exit;
        if (tx < ty) {
            i += si, tx += dx;
            if (i < 0 || i >= grid_.columns) break;
        } else {
            j += sj, ty += dy;
            if (j < 0 || j >= grid_.rows) break;
        }
    }
    if (best == inf) return false;
    tHit = best;
    ground = bestGround;
    return true;
}

} // namespace tarmac
