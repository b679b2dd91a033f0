#include "reference/surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tarmac {

RaySurface::RaySurface(const Scene& scene) {
    const double inf = std::numeric_limits<double>::infinity();
    lo_ = glm::dvec3(inf), hi_ = glm::dvec3(-inf);
    for (const GroundMesh& m : scene.ground)
        for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            glm::dvec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]], c = m.positions[m.indices[i + 2]];
            triangles_.push_back({a, b - a, c - a, m.terrain});
            lo_ = glm::min(lo_, glm::min(a, glm::min(b, c)));
            hi_ = glm::max(hi_, glm::max(a, glm::max(b, c)));
        }
    if (triangles_.empty()) return;
    // About two triangles per cell where they tile the ground.
    glm::dvec2 size = glm::dvec2(hi_ - lo_);
    cell_ = std::max(0.01, std::sqrt(std::max(size.x * size.y, 1e-4) / (0.5 * double(triangles_.size()))));
    columns_ = std::max(1, int(std::ceil(size.x / cell_)));
    rows_ = std::max(1, int(std::ceil(size.y / cell_)));
    auto cellRange = [&](const Triangle& t, int& i0, int& j0, int& i1, int& j1) {
        glm::dvec3 b = t.a + t.e1, c = t.a + t.e2;
        // Shrunk by a rounding margin: a grid's triangle that only touches a cell's side is
        // not listed there (a ray through that side meets it in its own cell).
        const double in = 1e-9 * cell_ * (1 + double(std::max(columns_, rows_)));
        glm::dvec2 l = glm::dvec2(glm::min(t.a, glm::min(b, c)) - lo_) + in, h = glm::dvec2(glm::max(t.a, glm::max(b, c)) - lo_) - in;
        i0 = std::clamp(int(std::floor(l.x / cell_)), 0, columns_ - 1), i1 = std::clamp(int(std::floor(h.x / cell_)), 0, columns_ - 1);
        j0 = std::clamp(int(std::floor(l.y / cell_)), 0, rows_ - 1), j1 = std::clamp(int(std::floor(h.y / cell_)), 0, rows_ - 1);
        // A wall with no extent along an axis, on a cell's side, stays in one of them.
        i1 = std::max(i1, i0), j1 = std::max(j1, j0);
    };
    start_.assign(size_t(columns_) * rows_ + 1, 0);
    for (const Triangle& t : triangles_) {
        int i0, j0, i1, j1;
        cellRange(t, i0, j0, i1, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) ++start_[size_t(j) * columns_ + i + 1];
    }
    for (size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    items_.resize(start_.back());
    cellTop_.assign(size_t(columns_) * rows_, -inf);
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t n = 0; n < triangles_.size(); ++n) {
        const Triangle& t = triangles_[n];
        const double top = std::max(t.a.z, std::max(t.a.z + t.e1.z, t.a.z + t.e2.z));
        int i0, j0, i1, j1;
        cellRange(t, i0, j0, i1, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                items_[fill[size_t(j) * columns_ + i]++] = n;
                double& c = cellTop_[size_t(j) * columns_ + i];
                c = std::max(c, top);
            }
    }
}

bool RaySurface::offsets(glm::dvec2 lo, glm::dvec2 hi, const glm::dvec3& n, double c, double& low, double& high) const {
    if (triangles_.empty()) return false;
    const int i0 = std::clamp(int(std::floor((lo.x - lo_.x) / cell_)), 0, columns_ - 1);
    const int i1 = std::clamp(int(std::floor((hi.x - lo_.x) / cell_)), 0, columns_ - 1);
    const int j0 = std::clamp(int(std::floor((lo.y - lo_.y) / cell_)), 0, rows_ - 1);
    const int j1 = std::clamp(int(std::floor((hi.y - lo_.y) / cell_)), 0, rows_ - 1);
    low = std::numeric_limits<double>::infinity(), high = -low;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
            for (uint32_t k = start_[size_t(j) * columns_ + i]; k < start_[size_t(j) * columns_ + i + 1]; ++k) {
                const Triangle& t = triangles_[items_[k]];
                for (const glm::dvec3& p : {t.a, t.a + t.e1, t.a + t.e2}) {
                    double d = glm::dot(n, p) - c;
                    low = std::min(low, d), high = std::max(high, d);
                }
            }
    return low <= high;
}

bool RaySurface::hit(const glm::dvec3& eye, const glm::dvec3& v, double& tHit, bool& ground) const {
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
    glm::dvec2 p = glm::dvec2(eye + t0 * v) - glm::dvec2(lo_);
    int i = std::clamp(int(std::floor(p.x / cell_)), 0, columns_ - 1);
    int j = std::clamp(int(std::floor(p.y / cell_)), 0, rows_ - 1);
    const int si = v.x > 0 ? 1 : -1, sj = v.y > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    auto boundary = [&](int c, int s, double origin, double dir) {
        if (dir == 0) return inf;
        double edge = (c + (s > 0 ? 1 : 0)) * cell_;
        return (edge - origin) / dir;
    };
    const glm::dvec2 o = glm::dvec2(eye) - glm::dvec2(lo_);
    double tx = boundary(i, si, o.x, v.x), ty = boundary(j, sj, o.y, v.y);
    const double dx = v.x != 0 ? cell_ / std::abs(v.x) : inf, dy = v.y != 0 ? cell_ / std::abs(v.y) : inf;
    double best = inf;
    bool bestGround = false;
    const double tMin = 1e-9 * (1 + glm::length(eye));
    double enter = t0;
    for (;;) {
        const size_t cell = size_t(j) * columns_ + i;
        const double exit = std::min(tx, ty);
        // A ray that stays above the cell's highest point meets nothing in it.
        const double lowest = eye.z + v.z * (v.z < 0 ? std::min(exit, t1) : enter);
        for (uint32_t k = lowest <= cellTop_[cell] + pad ? start_[cell] : start_[cell + 1]; k < start_[cell + 1]; ++k) {
            const Triangle& tri = triangles_[items_[k]];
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
            if (i < 0 || i >= columns_) break;
        } else {
            j += sj, ty += dy;
            if (j < 0 || j >= rows_) break;
        }
    }
    if (best == inf) return false;
    tHit = best;
    ground = bestGround;
    return true;
}

} // namespace tarmac
