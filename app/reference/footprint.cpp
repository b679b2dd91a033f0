#include "reference/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tarmac {

namespace {

// Sutherland-Hodgman against one half plane a.p + b >= 0 (any dimension).
template <typename P, typename F> std::vector<P> clip(const std::vector<P>& poly, F side) {
    std::vector<P> out;
    for (size_t i = 0; i < poly.size(); ++i) {
        const P& a = poly[i];
        const P& b = poly[(i + 1) % poly.size()];
        double fa = side(a), fb = side(b);
        if (fa >= 0) out.push_back(a);
        if ((fa >= 0) != (fb >= 0)) out.push_back(a + (b - a) * (fa / (fa - fb)));
    }
    return out;
}

std::vector<glm::dvec2> clipToRect(std::vector<glm::dvec2> poly, const ScreenRect& r) {
    poly = clip(poly, [&](glm::dvec2 p) { return p.x - r.x0; });
    poly = clip(poly, [&](glm::dvec2 p) { return r.x1 - p.x; });
    poly = clip(poly, [&](glm::dvec2 p) { return p.y - r.y0; });
    poly = clip(poly, [&](glm::dvec2 p) { return r.y1 - p.y; });
    return poly;
}

int clampCount(double wanted, int lo, int hi) {
    if (!(wanted < hi)) return hi; // NaN and infinity included
    return std::max(lo, int(std::ceil(wanted)));
}

// Over the per-pixel budget the longer axis gives way first, never below the floor.
void fitBudget(PixelFootprint& f, int floor, long long total) {
    while ((long long)f.across * f.along > total) {
        int& big = f.across >= f.along ? f.across : f.along;
        int other = &big == &f.across ? f.along : f.across;
        int next = std::max(floor, int(total / other));
        if (next >= big) break;
        big = next;
    }
}

} // namespace

FootprintPlanner::FootprintPlanner(const Camera& cam, int width, int height, const GroundBox& scene,
                                   const ReferenceOptions& opt, const RaySurface* surface)
    : cam_(cam), basis_(cameraBasis(cam)), width_(width), height_(height), opt_(opt), scene_(scene), surface_(surface) {
    if (surface_) {
        bounds_ = {0, 0, double(width), double(height)};
        return;
    }
    if (!(cam.eye.z > 0) || !(scene.lo.x <= scene.hi.x && scene.lo.y <= scene.hi.y)) return;
    // The box's corners relative to the eye, cut to the half space in front of it (a point
    // just in front projects far off screen, which clipping handles in double).
    std::vector<glm::dvec3> ring;
    for (glm::dvec2 c : {scene.lo, glm::dvec2(scene.hi.x, scene.lo.y), scene.hi, glm::dvec2(scene.lo.x, scene.hi.y)})
        ring.push_back(glm::dvec3(c, 0) - cam.eye);
    double nearDepth = 1e-9 * (1 + glm::length(cam.eye) + glm::length(scene.hi - scene.lo));
    ring = clip(ring, [&](const glm::dvec3& d) { return glm::dot(d, basis_.forward) - nearDepth; });
    double step = 2.0 * basis_.tanHalfFov / height;
    for (const glm::dvec3& d : ring) {
        double depth = glm::dot(d, basis_.forward);
        polygon_.push_back({0.5 * width + glm::dot(d, basis_.right) / depth / step,
                            0.5 * height - glm::dot(d, basis_.up) / depth / step});
    }
    polygon_ = clipToRect(polygon_, {0, 0, double(width), double(height)});
    if (polygon_.size() < 3) return;
    ScreenRect b{1e300, 1e300, -1e300, -1e300};
    for (glm::dvec2 p : polygon_)
        b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
    // Clipped to the image, yet a vertex can land a rounding error below 0: floored, that
    // was pixel -1 (a write before the image's first row, seen with a 1.8 degree lens).
    bounds_ = {std::max(0.0, std::floor(b.x0)), std::max(0.0, std::floor(b.y0)),
               std::min(double(width), std::floor(b.x1) + 1), std::min(double(height), std::floor(b.y1) + 1)};
}

bool FootprintPlanner::ground(double px, double py, glm::dvec2& hit) const {
    glm::dvec3 v = pixelRay(basis_, width_, height_, px, py);
    if (surface_) {
        double t;
        bool isGround;
        if (!surface_->hit(cam_.eye, v, t, isGround) || !isGround) return false;
        hit = glm::dvec2(cam_.eye + t * v);
        return true;
    }
    if (!(cam_.eye.z > 0 && v.z < 0)) return false;
    double t = -cam_.eye.z / v.z;
    hit = glm::dvec2(cam_.eye + t * v);
    return std::isfinite(hit.x) && std::isfinite(hit.y);
}

PixelFootprint FootprintPlanner::onSurface(int x, int y) const {
    PixelFootprint f;
    f.empty = false;
    f.rect = {double(x), double(y), x + 1.0, y + 1.0};
    glm::dvec3 hits[4], rays[4];
    bool whole = false; // a corner sees no ground: the whole scene may be under the pixel
    for (int k = 0; k < 4; ++k) {
        double px = k == 1 || k == 2 ? x + 1.0 : x, py = k >= 2 ? y + 1.0 : y;
        rays[k] = pixelRay(basis_, width_, height_, px, py);
        double t;
        bool isGround;
        if (!surface_->hit(cam_.eye, rays[k], t, isGround) || !isGround) {
            whole = true;
            break;
        }
        hits[k] = cam_.eye + t * rays[k];
    }
    // The pixel's rays between two planes parallel to its corners' hits lie over the box
    // of its corner rays between them. Widened until every triangle over that box lies
    // between them (each ray's direction is bilinear in the pixel, so the box of the
    // corners holds them), the rays meet the surface over the box: but for one that meets
    // something above the upper plane before it comes down to it, outside the box (a
    // crest or a pole between the corners, seen nearer), which only a depth edge inside
    // the pixel allows. Tilted with the surface, the planes stay close on a slope.
    glm::dvec3 n(0, 0, 1);
    double c = 0, dlo = 0, dhi = 0;
    if (!whole) {
        glm::dvec3 m = glm::cross(hits[2] - hits[0], hits[3] - hits[1]);
        if (glm::length(m) > 0) n = glm::normalize(m);
        if (glm::dot(n, cam_.eye - hits[0]) < 0) n = -n;
        for (const glm::dvec3& h : hits) c += 0.25 * glm::dot(n, h);
        for (const glm::dvec3& h : hits) dlo = std::min(dlo, glm::dot(n, h) - c), dhi = std::max(dhi, glm::dot(n, h) - c);
    }
    auto boxBetween = [&](double low, double high, GroundBox& box) {
        box = {glm::dvec2(std::numeric_limits<double>::infinity()), glm::dvec2(-std::numeric_limits<double>::infinity())};
        for (int k = 0; k < 4; ++k) {
            // A ray that rises from the planes, or an eye between them, bounds nothing.
            double toward = glm::dot(n, rays[k]), above = glm::dot(n, cam_.eye) - c;
            if (!(toward < 0) || !(above > high)) return false;
            for (double d : {low, high}) {
                glm::dvec2 p = glm::dvec2(cam_.eye + rays[k] * ((d - above) / toward));
                box.lo = glm::min(box.lo, p), box.hi = glm::max(box.hi, p);
            }
        }
        return true;
    };
    bool bounded = !whole;
    for (int round = 0; bounded; ++round) {
        double low, high;
        if (round == 8 || !boxBetween(dlo, dhi, f.ground) || !surface_->offsets(f.ground.lo, f.ground.hi, n, c, low, high)) {
            bounded = false;
            break;
        }
        if (low >= dlo && high <= dhi) break;
        dlo = std::min(dlo, low), dhi = std::max(dhi, high);
    }
    if (!bounded) f.ground = scene_;
    double s = opt_.scale;
    int lo = int(std::lround(s * opt_.minPerAxis)), hi = int(std::lround(s * opt_.maxPerAxis));
    if (whole) {
        f.across = f.along = lo;
        return f;
    }
    // Ground metres per pixel along each screen axis, from the corners' hits.
    double across = std::max(glm::length(glm::dvec2(hits[1] - hits[0])), glm::length(glm::dvec2(hits[2] - hits[3])));
    double along = std::max(glm::length(glm::dvec2(hits[3] - hits[0])), glm::length(glm::dvec2(hits[2] - hits[1])));
    f.across = clampCount(s * across / opt_.spacing, lo, hi);
    f.along = clampCount(s * along / opt_.spacing, lo, hi);
    fitBudget(f, lo, std::llround(s * s * opt_.maxPerPixel));
    return f;
}

PixelFootprint FootprintPlanner::pixel(int x, int y) const {
    if (surface_) return onSurface(x, y);
    PixelFootprint f;
    if (polygon_.size() < 3) return f;
    std::vector<glm::dvec2> part = clipToRect(polygon_, {double(x), double(y), x + 1.0, y + 1.0});
    if (part.size() < 3) return f;
    ScreenRect r{x + 1.0, y + 1.0, double(x), double(y)};
    for (glm::dvec2 p : part) r = {std::min(r.x0, p.x), std::min(r.y0, p.y), std::max(r.x1, p.x), std::max(r.y1, p.y)};
    if (!(r.x1 > r.x0 && r.y1 > r.y0)) return f;
    f.empty = false;
    f.rect = r;
    // The hits inside the scene box form a convex ground polygon whose corners are the
    // unprojected corners of `part`; its bounds are the cull box. A corner whose ray
    // grazes the horizon in rounding falls back to the whole scene box.
    f.ground = {glm::dvec2(std::numeric_limits<double>::infinity()), glm::dvec2(-std::numeric_limits<double>::infinity())};
    double stepAcross = 0, stepAlong = 0; // largest ground metres per screen pixel, per axis
    double k = 2.0 * basis_.tanHalfFov / height_;
    glm::dvec3 dx = k * basis_.right, dy = -k * basis_.up;
    for (glm::dvec2 p : part) {
        glm::dvec3 v = pixelRay(basis_, width_, height_, p.x, p.y);
        glm::dvec2 hit;
        if (!ground(p.x, p.y, hit)) {
            f.ground = scene_;
            stepAcross = stepAlong = std::numeric_limits<double>::infinity();
            break;
        }
        f.ground.lo = glm::min(f.ground.lo, hit), f.ground.hi = glm::max(f.ground.hi, hit);
        // d(hit)/d(screen) = t (dv - v dv.z / v.z): the ray moves, and so does its length.
        double t = -cam_.eye.z / v.z;
        stepAcross = std::max(stepAcross, glm::length(t * (glm::dvec2(dx) - glm::dvec2(v) * (dx.z / v.z))));
        stepAlong = std::max(stepAlong, glm::length(t * (glm::dvec2(dy) - glm::dvec2(v) * (dy.z / v.z))));
    }
    double pad = 1e-9 * (1 + glm::length(f.ground.hi) + glm::length(f.ground.lo));
    f.ground.lo -= pad, f.ground.hi += pad;
    double s = opt_.scale;
    int lo = int(std::lround(s * opt_.minPerAxis)), hi = int(std::lround(s * opt_.maxPerAxis));
    long long total = std::llround(s * s * opt_.maxPerPixel);
    f.across = clampCount(s * stepAcross * (r.x1 - r.x0) / opt_.spacing, lo, hi);
    f.along = clampCount(s * stepAlong * (r.y1 - r.y0) / opt_.spacing, lo, hi);
    fitBudget(f, lo, total);
    return f;
}

} // namespace tarmac
