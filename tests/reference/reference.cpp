#include "reference/reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "layout.h"

namespace tarmac {

namespace {

// method.md's minor-arc offset, written out again here in double so the reference does
// not run the shader's code path.
double arc(double halfLength, double q, double c, double s) {
    double root = std::sqrt(c * c + q * s * s);
    return c + root > 0 ? -halfLength * q * s / (c + root) : 0.0;
}

glm::dvec2 localPoint(const CurveSegment& s, double x) {
    double u = std::clamp(x / s.halfLength, -1.0, 1.0);
    double q = (1 - u) * (1 + u), t = 0.5 * (u + 1);
    return {x, (1 - t) * arc(s.halfLength, q, s.c1, s.s1) + t * arc(s.halfLength, q, s.c2, s.s2)};
}

struct Box {
    glm::dvec2 lo, hi;
};

} // namespace

double exactCurveDistance(const CurveSegment& s, glm::dvec2 world, double* nearestX) {
    glm::dvec2 r = world - s.mid;
    glm::dvec2 p{glm::dot(r, s.dir), glm::dot(r, glm::dvec2(-s.dir.y, s.dir.x))};
    auto d2 = [&](double x) {
        glm::dvec2 q = localPoint(s, x) - p;
        return glm::dot(q, q);
    };
    const int n = 64;
    int best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) {
        double v = d2(s.halfLength * (-1 + 2.0 * i / n));
        if (v < bestD) bestD = v, best = i;
    }
    // Golden-section search on the bracket around the best sample.
    double lo = s.halfLength * (-1 + 2.0 * std::max(best - 1, 0) / n);
    double hi = s.halfLength * (-1 + 2.0 * std::min(best + 1, n) / n);
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double a = hi - g * (hi - lo), b = lo + g * (hi - lo), fa = d2(a), fb = d2(b);
    for (int i = 0; i < 60; ++i) {
        if (fa < fb) hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = d2(a);
        else lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = d2(b);
    }
    double x = 0.5 * (lo + hi);
    // The bracket's ends are candidates too: the minimum may sit on a segment end.
    for (double cand : {-s.halfLength, s.halfLength})
        if (d2(cand) <= d2(x)) x = cand;
    if (nearestX) *nearestX = x;
    return std::sqrt(d2(x));
}

bool insideStroke(const CurveSegment& s, const Marking& style, glm::dvec2 p) {
    double x;
    if (exactCurveDistance(s, p, &x) > s.reach) return false;
    glm::dvec2 r = p - s.mid;
    glm::dvec2 local{glm::dot(r, s.dir), glm::dot(r, glm::dvec2(-s.dir.y, s.dir.x))};
    // Signed distance to the base curve, positive on its left: from the curve's normal
    // at the nearest point, found by a central difference here.
    double h = 1e-6 * s.halfLength;
    glm::dvec2 q = localPoint(s, x);
    glm::dvec2 tangent = glm::normalize(localPoint(s, std::min(x + h, s.halfLength)) - localPoint(s, std::max(x - h, -s.halfLength)));
    glm::dvec2 normal{-tangent.y, tangent.x};
    bool atStart = std::abs(x + s.halfLength) <= 1e-7 * s.halfLength;
    bool atEnd = std::abs(x - s.halfLength) <= 1e-7 * s.halfLength;
    bool openEnd = (atStart && (s.flags & (gpu::kSegButtStart | gpu::kSegRoundStart))) ||
                   (atEnd && (s.flags & (gpu::kSegButtEnd | gpu::kSegRoundEnd)));
    // Past a join the neighbour's own curve holds the parallel copies (their joins are not
    // rounded); a single line's join is the disc around the vertex.
    if ((atStart || atEnd) && !openEnd && style.lines > 1) return false;
    double side = glm::dot(local - q, normal) >= 0 ? 1.0 : -1.0;
    double signedDistance = (atStart || atEnd) ? side * glm::length(local - q) : glm::dot(local - q, normal);
    bool inAny = false;
    for (int k = 0; k < style.lines && !inAny; ++k) {
        double offset = (k - 0.5 * (style.lines - 1)) * style.spacing;
        // Each copy is the parallel curve at `offset`. At an open end its cap is the disc
        // around its own end point; elsewhere (joins included, where the parallel curve's
        // round join is an arc around the vertex) it is the band |sd - offset| <= w/2.
        double d = openEnd ? glm::length(local - (q + offset * normal)) : std::abs(signedDistance - offset);
        inAny = d <= s.halfWidth;
    }
    if (!inAny) return false;
    // A butt end removes the part of the end disc that lies past the end's normal line.
    for (int end = 0; end < 2; ++end) {
        if (!(s.flags & (end == 0 ? gpu::kSegButtStart : gpu::kSegButtEnd))) continue;
        if (!(end == 0 ? atStart : atEnd)) continue;
        glm::dvec2 outward = end == 0 ? -tangent : tangent;
        if (glm::dot(local - q, outward) > 0) return false;
    }
    if (style.dashOn > 0) {
        double arc = s.arcStart + x + s.halfLength;
        if (std::fmod(arc, style.dashOn + style.dashOff) >= style.dashOn) return false;
    }
    return true;
}

std::vector<double> referenceCoverage(const std::vector<CurveSegment>& segs, const Scene& scene, const Camera& cam,
                                      int width, int height, const ReferenceOptions& opt) {
    CameraBasis basis = cameraBasis(cam);
    std::vector<Box> boxes;
    for (const CurveSegment& s : segs) {
        Box b{glm::dvec2(std::numeric_limits<double>::infinity()), glm::dvec2(-std::numeric_limits<double>::infinity())};
        for (int i = 0; i <= 256; ++i) {
            glm::dvec2 l = localPoint(s, s.halfLength * (-1 + i / 128.0));
            glm::dvec2 w = s.mid + l.x * s.dir + l.y * glm::dvec2(-s.dir.y, s.dir.x);
            b.lo = glm::min(b.lo, w), b.hi = glm::max(b.hi, w);
        }
        // Sampling at 1/128 of the chord misses at most a sliver of bulge.
        double pad = s.reach + 1e-3 * s.halfLength + 1e-9;
        boxes.push_back({b.lo - pad, b.hi + pad});
    }
    auto ground = [&](double px, double py, glm::dvec2& hit) {
        glm::dvec3 v = pixelRay(basis, width, height, px, py);
        if (!(cam.eye.z > 0 && v.z < 0)) return false;
        double t = -cam.eye.z / v.z;
        hit = glm::dvec2(cam.eye + t * v);
        return std::isfinite(hit.x) && std::isfinite(hit.y);
    };
    std::vector<double> out(size_t(width) * height, 0.0);
    auto rows = [&](int first, int step) {
        std::uniform_real_distribution<double> jitter(0.0, 1.0);
        const int n = opt.samplesPerAxis;
        std::vector<size_t> near;
        for (int y = first; y < height; y += step) {
            std::mt19937 rng(opt.seed * 7919u + unsigned(y)); // same samples whatever the thread count
            for (int x = 0; x < width; ++x) {
                // Candidates: segments whose box meets the box of the pixel's corner hits.
                Box pix{glm::dvec2(std::numeric_limits<double>::infinity()), glm::dvec2(-std::numeric_limits<double>::infinity())};
                bool anyMiss = false;
                for (int c = 0; c < 4; ++c) {
                    glm::dvec2 h;
                    if (!ground(x + (c & 1), y + (c >> 1), h)) anyMiss = true;
                    else pix.lo = glm::min(pix.lo, h), pix.hi = glm::max(pix.hi, h);
                }
                near.clear();
                for (size_t i = 0; i < segs.size(); ++i)
                    if (anyMiss || (boxes[i].lo.x <= pix.hi.x && boxes[i].hi.x >= pix.lo.x &&
                                    boxes[i].lo.y <= pix.hi.y && boxes[i].hi.y >= pix.lo.y))
                        near.push_back(i);
                if (near.empty()) continue;
                int hits = 0;
                for (int sy = 0; sy < n; ++sy)
                    for (int sx = 0; sx < n; ++sx) {
                        glm::dvec2 h;
                        if (!ground(x + (sx + jitter(rng)) / n, y + (sy + jitter(rng)) / n, h)) continue;
                        for (size_t i : near)
                            if (h.x >= boxes[i].lo.x && h.x <= boxes[i].hi.x && h.y >= boxes[i].lo.y &&
                                h.y <= boxes[i].hi.y && insideStroke(segs[i], scene.markings[segs[i].marking], h)) {
                                ++hits;
                                break;
                            }
                    }
                out[size_t(y) * width + x] = double(hits) / (n * n);
            }
        }
    };
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(rows, int(t), int(threads));
    for (std::thread& t : pool) t.join();
    return out;
}

} // namespace tarmac
