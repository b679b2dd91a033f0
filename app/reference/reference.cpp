// The reference's driver: plan each pixel's footprint, sample it stratified and jittered,
// and count the samples that land in any stroke (the union), or composite the markings
// that hold each sample (the layers). Rows are shared between
// threads on demand; each pixel draws its jitter from its own seed, so the image does
// not depend on the thread count.
#include "reference/reference.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "reference/fill.h"
#include "reference/footprint.h"
#include "reference/stroke_box.h"

namespace tarmac {

namespace {

// splitmix64: a fast, well-mixed stream; the reference needs billions of jitters.
struct Jitter {
    uint64_t state;
    double next() {
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    }
};

// The filled regions near one footprint: those whose boundary may cross it (tested per
// sample) and those that hold all of it (no boundary near, its centre inside).
struct NearFills {
    std::vector<const FillTester*> partial;
    std::vector<const FillTester*> whole;
    bool any() const { return !partial.empty() || !whole.empty(); }
};

// Samples every pixel whose footprint can meet a stroke or a filled region, handing each
// ground hit to a fresh `Shade` (with the strokes near the footprint, in marking order, and
// the regions), and stores what it says per pixel, weighted by the sampled part of the
// pixel square. A footprint that only whole regions hold is not sampled: Shade::only says.
template <class Shade>
void samplePixels(const std::vector<CurveSegment>& segs, const Scene& scene, const Camera& cam, int width, int height,
                  const ReferenceOptions& opt, ReferenceStats* stats, const Shade& prototype,
                  std::vector<typename Shade::Value>& out) {
    auto start = std::chrono::steady_clock::now();
    std::vector<StrokeTester> strokes;
    GroundBox all{glm::dvec2(std::numeric_limits<double>::infinity()), glm::dvec2(-std::numeric_limits<double>::infinity())};
    // Marking order, so that a layered shade meets a marking's segments one after another.
    std::vector<size_t> order(segs.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return segs[a].marking < segs[b].marking; });
    for (size_t i : order) {
        strokes.emplace_back(segs[i], scene.markings[segs[i].marking]);
        all.lo = glm::min(all.lo, strokes.back().box.lo), all.hi = glm::max(all.hi, strokes.back().box.hi);
    }
    std::vector<FillTester> fills;
    for (uint32_t r = 0; r < scene.regions.size(); ++r) {
        fills.emplace_back(scene.regions[r], r);
        all.lo = glm::min(all.lo, fills.back().box.lo), all.hi = glm::max(all.hi, fills.back().box.hi);
    }
    // Over terrain the rays meet its triangles or its function (and what stands on it), else z = 0.
    std::optional<RaySurface> surface;
    if (hasTerrain(scene)) surface.emplace(scene, opt.ground);
    FootprintPlanner planner(cam, width, height, all, opt, surface ? &*surface : nullptr);
    ScreenRect bounds = planner.screenBounds();
    out.assign(size_t(width) * height, typename Shade::Value{});
    std::atomic<int> nextRow{int(bounds.y0)};
    std::mutex statsLock;
    ReferenceStats total;
    auto worker = [&] {
        ReferenceStats mine;
        std::vector<const StrokeTester*> near;
        NearFills nearFills;
        for (int y; (y = nextRow++) < int(bounds.y1);) {
            for (int x = int(bounds.x0); x < int(bounds.x1); ++x) {
                PixelFootprint f = planner.pixel(x, y);
                if (f.empty) continue;
                near.clear();
                for (const StrokeTester& t : strokes)
                    if (t.box.meets(f.ground)) near.push_back(&t);
                nearFills.partial.clear();
                nearFills.whole.clear();
                for (const FillTester& t : fills)
                    if (t.boundaryMeets(f.ground)) nearFills.partial.push_back(&t);
                    else if (t.contains(0.5 * (f.ground.lo + f.ground.hi))) nearFills.whole.push_back(&t);
                if (near.empty() && !nearFills.any()) continue;
                double w = f.rect.x1 - f.rect.x0, h = f.rect.y1 - f.rect.y0;
                if (near.empty() && nearFills.partial.empty()) {
                    out[size_t(y) * width + x] = prototype.only(nearFills.whole) * (w * h);
                    continue;
                }
                ++mine.sampledPixels;
                mine.maxAcross = std::max(mine.maxAcross, f.across);
                mine.maxAlong = std::max(mine.maxAlong, f.along);
                Jitter rng{(uint64_t(opt.seed) << 40) ^ (uint64_t(y) << 20) ^ uint64_t(x)};
                rng.next();
                Shade shade = prototype;
                for (int sy = 0; sy < f.along; ++sy)
                    for (int sx = 0; sx < f.across; ++sx) {
                        double px = f.rect.x0 + w * (sx + rng.next()) / f.across;
                        double py = f.rect.y0 + h * (sy + rng.next()) / f.along;
                        glm::dvec2 p;
                        if (planner.ground(px, py, p)) shade.sample(p, near, nearFills);
                    }
                mine.samples += (long long)f.across * f.along;
                // The rest of the pixel square sees no stroke: its rays miss the scene's box.
                out[size_t(y) * width + x] = shade.mean(double(f.across) * f.along) * (w * h);
            }
        }
        std::lock_guard<std::mutex> lock(statsLock);
        total.samples += mine.samples;
        total.sampledPixels += mine.sampledPixels;
        total.maxAcross = std::max(total.maxAcross, mine.maxAcross);
        total.maxAlong = std::max(total.maxAlong, mine.maxAlong);
    };
    int threads = opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    // A worker's exception (the surface's trace refusing a ray) ends its rows and reaches
    // the caller once every worker has stopped, instead of terminating the process.
    std::exception_ptr failure;
    auto guarded = [&] {
        try {
            worker();
        } catch (...) {
            std::lock_guard<std::mutex> lock(statsLock);
            if (!failure) failure = std::current_exception();
            nextRow = int(bounds.y1); // the others stop at their next row
        }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(guarded);
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stats) *stats = total;
}

// The union: a sample counts once, in the first stroke that holds it.
struct UnionShade {
    using Value = double;
    long long hits = 0;
    void sample(glm::dvec2 p, const std::vector<const StrokeTester*>& near, const NearFills&) {
        for (const StrokeTester* t : near)
            if (t->contains(p)) {
                ++hits;
                return;
            }
    }
    double mean(double samples) const { return double(hits) / samples; }
    double only(const std::vector<const FillTester*>&) const { return 0; } // the markings' union only
};

// Layers: the filled regions that hold the sample, in file order, each over the ones
// before it, then each marking that holds it over them (premultiplied, "over"), once
// however many of its segments hold it; the markings' union coverage beside it, and the
// number of regions that hold it.
struct LayerShade {
    struct Value {
        glm::dvec4 premultiplied{0};
        double coverage = 0, summed = 0, regions = 0;
        Value operator*(double k) const { return {premultiplied * k, coverage * k, summed * k, regions * k}; }
    };
    Value sum;
    static glm::dvec4 over(glm::dvec4 under, glm::vec4 colour) {
        double a = glm::clamp(double(colour.w), 0.0, 1.0);
        return glm::dvec4(glm::dvec3(colour) * a, a) + (1.0 - a) * under;
    }
    // Regions in file order: the whole ones and those holding p, merged by index.
    static glm::dvec4 fillsAt(glm::dvec2 p, const NearFills& fills, double& held) {
        glm::dvec4 c(0);
        size_t w = 0, q = 0;
        while (w < fills.whole.size() || q < fills.partial.size()) {
            bool takeWhole = q == fills.partial.size() ||
                             (w < fills.whole.size() && fills.whole[w]->index < fills.partial[q]->index);
            const FillTester* t = takeWhole ? fills.whole[w++] : fills.partial[q++];
            if (takeWhole || t->contains(p)) c = over(c, t->region->color), held += 1;
        }
        return c;
    }
    Value only(const std::vector<const FillTester*>& whole) const {
        Value v;
        for (const FillTester* t : whole) v.premultiplied = over(v.premultiplied, t->region->color), v.regions += 1;
        return v;
    }
    void sample(glm::dvec2 p, const std::vector<const StrokeTester*>& near, const NearFills& fills) {
        double held = 0;
        glm::dvec4 c = fillsAt(p, fills, held);
        sum.regions += held;
        bool marked = false;
        uint32_t last = UINT32_MAX;
        for (const StrokeTester* t : near) {
            if (t->segment->marking == last || !t->contains(p)) continue;
            last = t->segment->marking;
            marked = true;
            if (t->style->rim.w <= 0) sum.summed += 1;
            c = over(c, t->style->color);
        }
        sum.premultiplied += c;
        if (marked) sum.coverage += 1;
    }
    Value mean(double samples) const { return sum * (1.0 / samples); }
};

} // namespace

std::vector<double> referenceCoverage(const std::vector<CurveSegment>& segs, const Scene& scene, const Camera& cam,
                                      int width, int height, const ReferenceOptions& opt, ReferenceStats* stats) {
    std::vector<double> out;
    samplePixels(segs, scene, cam, width, height, opt, stats, UnionShade{}, out);
    return out;
}

ReferenceLayers referenceLayers(const std::vector<CurveSegment>& segs, const Scene& scene, const Camera& cam, int width,
                                int height, const ReferenceOptions& opt, ReferenceStats* stats) {
    std::vector<LayerShade::Value> values;
    samplePixels(segs, scene, cam, width, height, opt, stats, LayerShade{}, values);
    ReferenceLayers out;
    out.coverage.reserve(values.size());
    out.premultiplied.reserve(values.size());
    out.summed.reserve(values.size());
    out.regions.reserve(values.size());
    for (const LayerShade::Value& v : values) {
        out.regions.push_back(v.regions);
        out.coverage.push_back(v.coverage);
        out.premultiplied.push_back(v.premultiplied);
        out.summed.push_back(v.summed);
    }
    return out;
}

} // namespace tarmac
