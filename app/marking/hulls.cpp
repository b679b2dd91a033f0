// Segment hulls (grid.h): the curve as 16 sub-chords and a bound on its distance from
// them. Every segment's hull takes 129 curve evaluations, the largest single cost of
// preprocessing, so they run four at a time in AVX lanes where the processor has them:
// IEEE double arithmetic operation for operation, the same bits as the scalar code.
#include <algorithm>
#include <array>
#include <cmath>

#include "marking/box_distance.h"
#include "marking/grid.h"
#include "marking/parallel.h"
#include "marking/segment_math.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace tarmac {

namespace {

constexpr int kHullPieces = kHullVertices - 1;
constexpr int kSlackSamples = 7; // per sub-chord, between its ends

// Chord parameters (in half lengths) of the vertices and of the slack samples, computed as
// the scalar expressions always were.
struct HullParams {
    std::array<double, kHullVertices> vertex;
    std::array<double, kHullPieces * kSlackSamples> sample;
};
const HullParams& hullParams() {
    static const HullParams params = [] {
        HullParams p;
        for (int i = 0; i <= kHullPieces; ++i) p.vertex[size_t(i)] = -1.0 + 2.0 * i / kHullPieces;
        for (int i = 0; i < kHullPieces; ++i)
            for (int k = 1; k <= kSlackSamples; ++k)
                p.sample[size_t(i * kSlackSamples + k - 1)] = -1.0 + 2.0 * (i + k / 8.0) / kHullPieces;
        return p;
    }();
    return params;
}


// curvePoint, inlined (the same arithmetic, so the same points).
glm::dvec2 hullPoint(const CurveSegment& s, const eval64::TM_Shape& sh, double x) {
    return s.mid + x * s.dir + eval64::tm_curveAt(sh, x).y * glm::dvec2(-s.dir.y, s.dir.x);
}

// The distance from p to the segment ab, squared: the largest of these, square-rooted
// once, is exactly the largest distance (the root is monotone and correctly rounded).
double pointSegmentDistance2(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 ab = b - a;
    double len2 = glm::dot(ab, ab);
    double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    glm::dvec2 d = p - (a + t * ab);
    return glm::dot(d, d);
}

double hullIntoScalar(const CurveSegment& s, glm::dvec2* v) {
    const HullParams& hp = hullParams();
    const eval64::TM_Shape sh{s.halfLength, s.c1, s.s1, s.c2, s.s2};
    for (int i = 0; i <= kHullPieces; ++i) v[i] = hullPoint(s, sh, s.halfLength * hp.vertex[size_t(i)]);
    // The curve is smooth between sample points; measure its deviation from each sub-chord
    // densely and keep a 50% safety factor on top.
    double slack2 = 0;
    for (int j = 0; j < kHullPieces * kSlackSamples; ++j) {
        int i = j / kSlackSamples;
        slack2 = std::max(slack2, pointSegmentDistance2(hullPoint(s, sh, s.halfLength * hp.sample[size_t(j)]), v[i], v[i + 1]));
    }
    return 1.5 * std::sqrt(slack2) + 1e-9 * s.halfLength + 1e-6;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// The same in four AVX lanes (chosen at run time: the build targets plain x86-64). No
// FMA: every product is rounded as in the scalar code. glm's and std's max(x, y) =
// x < y ? y : x and min(x, y) = y < x ? y : x, NaNs and signed zeros included.
#define TM_HULL_AVX 1
#define TM_AVX __attribute__((target("avx")))

TM_AVX inline __m256d maxOf4(__m256d x, __m256d y) { return _mm256_max_pd(y, x); }
TM_AVX inline __m256d minOf4(__m256d x, __m256d y) { return _mm256_min_pd(y, x); }

struct Lanes4 {
    __m256d x, y;
};

// One support circle's offset term of tm_curveAt: -hl q s / max(c + sqrt(c c + q s s), 1e-30).
TM_AVX inline __m256d sideOffset4(double halfLength, double c, double sn, __m256d q) {
    const __m256d cv = _mm256_set1_pd(c), sv = _mm256_set1_pd(sn);
    __m256d d = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(cv, cv), _mm256_mul_pd(_mm256_mul_pd(q, sv), sv)));
    __m256d num = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(-halfLength), q), sv);
    return _mm256_div_pd(num, maxOf4(_mm256_add_pd(cv, d), _mm256_set1_pd(1e-30)));
}

TM_AVX inline Lanes4 hullPoints4(const CurveSegment& s, __m256d param) {
    const __m256d one = _mm256_set1_pd(1.0), hl = _mm256_set1_pd(s.halfLength);
    __m256d x = _mm256_mul_pd(hl, param);
    __m256d u = minOf4(maxOf4(_mm256_div_pd(x, hl), _mm256_set1_pd(-1.0)), one);
    __m256d q = maxOf4(_mm256_mul_pd(_mm256_sub_pd(one, u), _mm256_add_pd(one, u)), _mm256_setzero_pd());
    __m256d y1 = sideOffset4(s.halfLength, s.c1, s.s1, q), y2 = sideOffset4(s.halfLength, s.c2, s.s2, q);
    __m256d t = _mm256_mul_pd(_mm256_add_pd(u, one), _mm256_set1_pd(0.5));
    __m256d y = _mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(one, t), y1), _mm256_mul_pd(t, y2));
    Lanes4 p;
    p.x = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(s.mid.x), _mm256_mul_pd(x, _mm256_set1_pd(s.dir.x))),
                        _mm256_mul_pd(y, _mm256_set1_pd(-s.dir.y)));
    p.y = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(s.mid.y), _mm256_mul_pd(x, _mm256_set1_pd(s.dir.y))),
                        _mm256_mul_pd(y, _mm256_set1_pd(s.dir.x)));
    return p;
}

TM_AVX inline __m256d distance2x4(Lanes4 p, Lanes4 a, Lanes4 b) {
    __m256d abx = _mm256_sub_pd(b.x, a.x), aby = _mm256_sub_pd(b.y, a.y);
    __m256d len2 = _mm256_add_pd(_mm256_mul_pd(abx, abx), _mm256_mul_pd(aby, aby));
    __m256d dot = _mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(p.x, a.x), abx), _mm256_mul_pd(_mm256_sub_pd(p.y, a.y), aby));
    __m256d t = minOf4(maxOf4(_mm256_div_pd(dot, len2), _mm256_setzero_pd()), _mm256_set1_pd(1.0));
    t = _mm256_and_pd(_mm256_cmp_pd(len2, _mm256_setzero_pd(), _CMP_GT_OQ), t);
    __m256d dx = _mm256_sub_pd(p.x, _mm256_add_pd(a.x, _mm256_mul_pd(t, abx)));
    __m256d dy = _mm256_sub_pd(p.y, _mm256_add_pd(a.y, _mm256_mul_pd(t, aby)));
    return _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
}

TM_AVX double hullIntoQuads(const CurveSegment& s, glm::dvec2* v) {
    const HullParams& hp = hullParams();
    const eval64::TM_Shape sh{s.halfLength, s.c1, s.s1, s.c2, s.s2};
    for (int i = 0; i + 3 < kHullVertices; i += 4) {
        Lanes4 p = hullPoints4(s, _mm256_loadu_pd(&hp.vertex[size_t(i)]));
        double xs[4], ys[4];
        _mm256_storeu_pd(xs, p.x), _mm256_storeu_pd(ys, p.y);
        for (int l = 0; l < 4; ++l) v[i + l] = {xs[l], ys[l]};
    }
    v[kHullPieces] = hullPoint(s, sh, s.halfLength * hp.vertex[kHullPieces]);
    __m256d largest = _mm256_setzero_pd();
    constexpr int kSamples = kHullPieces * kSlackSamples;
    static_assert(kSamples % 4 == 0 && kHullPieces % 4 == 0, "samples and vertices go in fours");
    for (int j = 0; j < kSamples; j += 4) {
        int i0 = j / kSlackSamples, i1 = (j + 1) / kSlackSamples, i2 = (j + 2) / kSlackSamples, i3 = (j + 3) / kSlackSamples;
        Lanes4 p = hullPoints4(s, _mm256_loadu_pd(&hp.sample[size_t(j)]));
        Lanes4 a{_mm256_set_pd(v[i3].x, v[i2].x, v[i1].x, v[i0].x), _mm256_set_pd(v[i3].y, v[i2].y, v[i1].y, v[i0].y)};
        Lanes4 b{_mm256_set_pd(v[i3 + 1].x, v[i2 + 1].x, v[i1 + 1].x, v[i0 + 1].x),
                 _mm256_set_pd(v[i3 + 1].y, v[i2 + 1].y, v[i1 + 1].y, v[i0 + 1].y)};
        largest = maxOf4(largest, distance2x4(p, a, b));
    }
    double lanes[4];
    _mm256_storeu_pd(lanes, largest);
    double slack2 = std::max(std::max(lanes[0], lanes[1]), std::max(lanes[2], lanes[3]));
    return 1.5 * std::sqrt(slack2) + 1e-9 * s.halfLength + 1e-6;
}
#endif

double hullInto(const CurveSegment& s, glm::dvec2* v) {
#if defined(TM_HULL_AVX)
    static const bool avx = __builtin_cpu_supports("avx");
    if (avx) return hullIntoQuads(s, v);
#endif
    return hullIntoScalar(s, v);
}

} // namespace

CurveHull curveHull(const CurveSegment& s) {
    CurveHull h;
    h.vertices.resize(kHullVertices);
    h.slack = hullInto(s, h.vertices.data());
    return h;
}

HullTable curveHulls(const std::vector<CurveSegment>& segs, unsigned threads) {
    HullTable t;
    t.vertices.resize(segs.size() * kHullVertices);
    t.slack.resize(segs.size());
    t.deviation.resize(segs.size());
    parallelChunks(segs.size(), threadCount(threads), 1024, [&](size_t, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            glm::dvec2* v = t.vertices.data() + i * kHullVertices;
            t.slack[i] = hullInto(segs[i], v);
            double deviation = 0;
            for (int k = 0; k < kHullVertices; ++k)
                deviation = std::max(deviation, pointSegmentDistance(v[k], v[0], v[kHullVertices - 1]));
            t.deviation[i] = deviation;
        }
    });
    return t;
}

} // namespace tarmac
