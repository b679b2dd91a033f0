#include "marking/stand_ins.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "layout.h"
#include "marking/parallel.h"

namespace tarmac {

namespace {

// Fractions of the level's margin.
constexpr double kChainTolerance = 1.0 / 16; // the curve's distance from a merged piece
constexpr double kCompactSize = 0.5;         // markings whose extent is below this become boxes
// Levels whose margin is below this keep every segment: they serve footprints of a few
// metres, where the paint itself is still resolved.
constexpr double kMinReducedMargin = 8.0;
constexpr int kArcSamples = 8;
constexpr size_t kMaxMergedSegments = 256;

glm::dvec2 perp(glm::dvec2 v) { return {-v.y, v.x}; }

static_assert(kHullVertices == 2 * kArcSamples + 1, "arc samples are every second hull vertex");

// Sample q of kArcSamples of scene segment k (from the shared samples when given).
glm::dvec2 sampleOf(const std::vector<CurveSegment>& segs, const CurveSamples* cs, size_t k, int q) {
    return cs ? cs->hulls->of(k)[2 * q] : curvePoint(segs[k], segs[k].halfLength * (-1.0 + 2.0 * q / kArcSamples));
}

template <class Sample> double arcFrom(Sample&& sample) {
    double len = 0;
    glm::dvec2 prev = sample(0);
    for (int i = 1; i <= kArcSamples; ++i) {
        glm::dvec2 q = sample(i);
        len += glm::length(q - prev);
        prev = q;
    }
    return len;
}

double arcLength(const CurveSegment& s) {
    return arcFrom([&](int i) { return i == 0 ? curvePoint(s, -s.halfLength) : curvePoint(s, s.halfLength * (-1.0 + 2.0 * i / kArcSamples)); });
}

double arcOf(const std::vector<CurveSegment>& segs, const CurveSamples* cs, size_t k) {
    return cs ? cs->arc[k] : arcLength(segs[k]);
}

// The longest run segs[i, j) (j > i) whose curve stays within tol of the chord from
// segs[i].p1 to segs[j-1].p2, by a sleeve: each curve sample q at distance d from the start
// confines the chord's direction to within asin(tol / d) of q's, so one pass suffices.
size_t mergeableEnd(const std::vector<CurveSegment>& segs, const CurveSamples* cs, size_t i, size_t end, double tol) {
    glm::dvec2 a = segs[i].p1, base = segs[i].dir;
    auto angleOf = [&](glm::dvec2 v) { return std::atan2(base.x * v.y - base.y * v.x, glm::dot(base, v)); };
    double lo = -0.5 * M_PI, hi = 0.5 * M_PI;
    size_t best = i + 1;
    for (size_t k = i; k < end && k - i < kMaxMergedSegments; ++k) {
        for (int q = 1; q <= kArcSamples; ++q) {
            glm::dvec2 v = sampleOf(segs, cs, k, q) - a;
            double d = glm::length(v);
            if (d <= tol) continue;
            double phi = angleOf(v), spread = std::asin(tol / d);
            lo = std::max(lo, phi - spread);
            hi = std::min(hi, phi + spread);
            if (lo > hi) break; // the sleeve only narrows: no later sample can reopen it
        }
        if (lo > hi) break;
        glm::dvec2 b = segs[k].p2 - a;
        double phi = angleOf(b);
        if (glm::length(b) > tol && phi >= lo && phi <= hi) best = k + 1;
    }
    return best;
}

// The run [first, end) of one marking as fewer straight pieces, or empty when no two
// segments merge. A segment that merges with none stays as it is, curve and all.
// copyOf: per piece, LevelSegments::copyOf.
std::vector<CurveSegment> mergeChain(const std::vector<CurveSegment>& segs, const CurveSamples* cs, size_t first,
                                     size_t end, double tol, bool closed, std::vector<uint32_t>& copyOf) {
    std::vector<CurveSegment> pieces;
    copyOf.clear();
    bool merged = false;
    for (size_t i = first; i < end;) {
        size_t j = mergeableEnd(segs, cs, i, end, tol);
        if (j == i + 1) {
            pieces.push_back(segs[i]);
            copyOf.push_back(uint32_t(i));
            pieces.back().flags &= ~gpu::kSegSharpJoin; // setJoinCut below decides again
            i = j;
            continue;
        }
        merged = true;
        glm::dvec2 a = segs[i].p1, b = segs[j - 1].p2;
        double arc = 0, shown = 0;
        for (size_t k = i; k < j; ++k) arc += arcOf(segs, cs, k), shown += arcOf(segs, cs, k) * segs[k].farShare;
        glm::dvec2 dir = glm::normalize(b - a);
        CurveSegment p = makeSegment(a, dir, b, dir);
        // Keeps the ink; the sleeve bounds how much shorter the chord can be.
        double widen = std::min(arc / (2 * p.halfLength), 2.0);
        p.halfWidth = segs[i].halfWidth * widen;
        p.reach = segs[i].reach - segs[i].halfWidth + p.halfWidth;
        p.arcStart = segs[i].arcStart;
        p.marking = segs[i].marking;
        p.farShare = arc > 0 ? shown / arc : 1.0;
        p.flags = (segs[i].flags & (gpu::kSegButtStart | gpu::kSegRoundStart)) |
                  (segs[j - 1].flags & (gpu::kSegButtEnd | gpu::kSegRoundEnd));  // setJoinCut adds sharpness
        pieces.push_back(p);
        copyOf.push_back(LevelSegments::kNotACopy);
        i = j;
    }
    if (!merged) return {};
    for (size_t k = 0; k + 1 < pieces.size(); ++k) setJoinCut(pieces[k], pieces[k + 1]);
    if (closed && pieces.size() > 1) setJoinCut(pieces.back(), pieces.front());
    return pieces;
}

MarkingSummary summariseMarking(const Scene& scene, const std::vector<CurveSegment>& segs, const CurveSamples* cs,
                                size_t first, size_t end) {
    MarkingSummary r;
    r.compact.first = first, r.compact.end = end;
    for (size_t k = first; k < end; ++k) {
        r.lo = glm::min(r.lo, glm::min(segs[k].p1, segs[k].p2) - segs[k].reach - segs[k].halfLength);
        r.hi = glm::max(r.hi, glm::max(segs[k].p1, segs[k].p2) + segs[k].reach + segs[k].halfLength);
    }
    const Marking& m = scene.markings[segs[first].marking];
    Compact& c0 = r.compact;
    for (size_t k = first; k < end; ++k) {
        double ink = segmentInk(segs[k], &m, arcOf(segs, cs, k));
        double a = std::atan2(segs[k].dir.y, segs[k].dir.x);
        c0.ink += ink;
        c0.centroid += ink * segs[k].mid;
        c0.doubledAngle += ink * glm::dvec2(std::cos(2 * a), std::sin(2 * a));
    }
    return r;
}

std::vector<MarkingSummary> summariseMarkings(const Scene& scene, const std::vector<CurveSegment>& segs,
                                              const CurveSamples* cs, unsigned threads) {
    std::vector<size_t> starts; // each marking's first segment
    for (size_t first = 0; first < segs.size(); ++first)
        if (first == 0 || segs[first].marking != segs[first - 1].marking) starts.push_back(first);
    starts.push_back(segs.size());
    std::vector<MarkingSummary> out(starts.size() - 1);
    parallelChunks(out.size(), threadCount(threads), 256, [&](size_t, size_t begin, size_t end) {
        for (size_t r = begin; r < end; ++r) out[r] = summariseMarking(scene, segs, cs, starts[r], starts[r + 1]);
    });
    return out;
}

} // namespace

double segmentInk(const CurveSegment& s, const Marking* m) { return segmentInk(s, m, arcLength(s)); }
double strokeInk(const CurveSegment& s, const Marking* m) { return strokeInk(s, m, arcLength(s)); }

double strokeInk(const CurveSegment& s, const Marking* m, double arc) {
    double duty = m && m->dashOn > 0 ? m->dashOn / (m->dashOn + m->dashOff) : 1.0;
    return arc * 2 * s.halfWidth * (m ? m->lines : 1) * duty * s.density;
}

double segmentInk(const CurveSegment& s, const Marking* m, double arc) { return strokeInk(s, m, arc) * s.farShare; }

glm::dvec2 CurveSamples::point(const std::vector<CurveSegment>& segs, size_t k, int q) const {
    return sampleOf(segs, this, k, q);
}

CurveSamples curveSamples(const Scene& scene, const std::vector<CurveSegment>& segs, const HullTable& hulls,
                          unsigned threads) {
    CurveSamples cs;
    cs.hulls = &hulls;
    cs.arc.resize(segs.size());
    parallelChunks(segs.size(), threadCount(threads), 4096, [&](size_t, size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) cs.arc[k] = arcFrom([&](int q) { return hulls.of(k)[2 * q]; });
    });
    cs.markings = summariseMarkings(scene, segs, &cs, threads);
    return cs;
}

namespace {

// One bucket's compact markings as a box along their mean direction (paint left to the
// caller), its density their ink over its area.
CurveSegment compactBox(const std::vector<CurveSegment>& segs, const CurveSamples* cs, const std::vector<Compact>& members) {
    double ink = 0;
    glm::dvec2 doubled(0);
    for (const Compact& c : members) ink += c.ink, doubled += c.doubledAngle;
    double angle = 0.5 * std::atan2(doubled.y, doubled.x);
    glm::dvec2 u(std::cos(angle), std::sin(angle)), v = perp(u);
    glm::dvec2 lo(1e300), hi(-1e300); // in (u, v)
    for (const Compact& c : members)
        for (size_t k = c.first; k < c.end; ++k)
            for (int q = 0; q <= kArcSamples; ++q) {
                glm::dvec2 p = sampleOf(segs, cs, k, q);
                glm::dvec2 uv(glm::dot(p, u), glm::dot(p, v));
                lo = glm::min(lo, uv - segs[k].reach);
                hi = glm::max(hi, uv + segs[k].reach);
            }
    glm::dvec2 half = glm::max(0.5 * (hi - lo), glm::dvec2(1e-3));
    glm::dvec2 centre = 0.5 * (lo.x + hi.x) * u + 0.5 * (lo.y + hi.y) * v;
    CurveSegment box = makeSegment(centre - half.x * u, u, centre + half.x * u, u);
    box.halfWidth = box.reach = half.y;
    box.flags = gpu::kSegButtStart | gpu::kSegButtEnd;
    box.density = std::min(1.0, ink / (4 * half.x * half.y));
    return box;
}

} // namespace

LevelSegments levelSegments(const Scene& scene, const std::vector<CurveSegment>& segs, double margin,
                            const CurveSamples* cs, unsigned threads) {
    LevelSegments out;
    if (margin < kMinReducedMargin) {
        for (uint32_t i = 0; i < segs.size(); ++i) out.kept.push_back(i);
        return out;
    }
    // Buckets of compact markings: colour and margin-sized cell of their centroid.
    using BucketKey = std::tuple<float, float, float, float, float, float, float, float, int64_t, int64_t>;
    using Buckets = std::map<BucketKey, std::vector<Compact>>;
    // Each marking's extent and compact form do not depend on the margin: from the
    // samples, measured once for every level.
    std::vector<MarkingSummary> local;
    if (!cs || cs->markings.empty()) local = summariseMarkings(scene, segs, cs, threads);
    const std::vector<MarkingSummary>& markings = local.empty() ? cs->markings : local;
    // Markings in contiguous chunks, joined in order: the same as one pass over them all.
    struct Part {
        std::vector<uint32_t> kept;
        std::vector<CurveSegment> standIns;
        std::vector<uint32_t> copyOf;
        Buckets buckets;
    };
    std::vector<Part> parts(threadCount(threads));
    size_t used = parallelChunks(markings.size(), threadCount(threads), 512, [&](size_t c, size_t mBegin, size_t mEnd) {
        Part& part = parts[c];
        for (size_t r = mBegin; r < mEnd; ++r) {
            const MarkingSummary& summary = markings[r];
            size_t first = summary.compact.first, end = summary.compact.end;
            const Marking& m = scene.markings[segs[first].marking];
            if (glm::length(summary.hi - summary.lo) < kCompactSize * margin) {
                Compact c0 = summary.compact;
                if (c0.ink > 0) {
                    c0.centroid /= c0.ink;
                    glm::dvec2 cell = glm::floor(c0.centroid / margin);
                    part.buckets[{m.color.x, m.color.y, m.color.z, m.color.w, m.rim.x, m.rim.y, m.rim.z, m.rim.w,
                                  int64_t(cell.x), int64_t(cell.y)}]
                        .push_back(c0);
                }
            } else {
                std::vector<uint32_t> copyOf;
                std::vector<CurveSegment> pieces = mergeChain(segs, cs, first, end, kChainTolerance * margin, m.closed, copyOf);
                if (pieces.empty())
                    for (size_t k = first; k < end; ++k) part.kept.push_back(uint32_t(k));
                else
                    part.standIns.insert(part.standIns.end(), pieces.begin(), pieces.end()),
                        part.copyOf.insert(part.copyOf.end(), copyOf.begin(), copyOf.end());
            }
        }
    });
    Buckets buckets = std::move(parts[0].buckets);
    out.kept = std::move(parts[0].kept);
    out.standIns = std::move(parts[0].standIns);
    out.copyOf = std::move(parts[0].copyOf);
    for (size_t c = 1; c < used; ++c) {
        out.kept.insert(out.kept.end(), parts[c].kept.begin(), parts[c].kept.end());
        out.standIns.insert(out.standIns.end(), parts[c].standIns.begin(), parts[c].standIns.end());
        out.copyOf.insert(out.copyOf.end(), parts[c].copyOf.begin(), parts[c].copyOf.end());
        for (auto& [key, members] : parts[c].buckets) {
            std::vector<Compact>& into = buckets[key];
            into.insert(into.end(), members.begin(), members.end());
        }
    }
    // The boxes on all threads, their paints in bucket order.
    std::vector<const Buckets::value_type*> order;
    for (const auto& entry : buckets) order.push_back(&entry);
    std::vector<CurveSegment> boxes(order.size());
    parallelChunks(order.size(), threadCount(threads), 256, [&](size_t, size_t begin, size_t end) {
        for (size_t b = begin; b < end; ++b) boxes[b] = compactBox(segs, cs, order[b]->second);
    });
    for (size_t b = 0; b < order.size(); ++b) {
        const BucketKey& key = order[b]->first;
        Paint colour{{std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key)},
                     {std::get<4>(key), std::get<5>(key), std::get<6>(key), std::get<7>(key)}};
        auto paint = std::find(out.paints.begin(), out.paints.end(), colour);
        if (paint == out.paints.end()) out.paints.push_back(colour), paint = out.paints.end() - 1;
        boxes[b].marking = uint32_t(scene.markings.size() + size_t(paint - out.paints.begin()));
        out.standIns.push_back(boxes[b]);
        out.copyOf.push_back(LevelSegments::kNotACopy);
    }
    return out;
}

} // namespace tarmac
