// The reference's driver: plan each pixel's footprint, sample it stratified and jittered,
// and count the samples that land in any stroke (the union). Rows are shared between
// threads on demand; each pixel draws its jitter from its own seed, so the image does
// not depend on the thread count.
#include "reference/reference.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <thread>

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

} // namespace

std::vector<double> referenceCoverage(const std::vector<CurveSegment>& segs, const Scene& scene, const Camera& cam,
                                      int width, int height, const ReferenceOptions& opt, ReferenceStats* stats) {
    auto start = std::chrono::steady_clock::now();
    std::vector<StrokeTester> strokes;
    GroundBox all{glm::dvec2(std::numeric_limits<double>::infinity()), glm::dvec2(-std::numeric_limits<double>::infinity())};
    for (const CurveSegment& s : segs) {
        strokes.emplace_back(s, scene.markings[s.marking]);
        all.lo = glm::min(all.lo, strokes.back().box.lo), all.hi = glm::max(all.hi, strokes.back().box.hi);
    }
    FootprintPlanner planner(cam, width, height, all, opt);
    ScreenRect bounds = planner.screenBounds();
    std::vector<double> out(size_t(width) * height, 0.0);
    std::atomic<int> nextRow{int(bounds.y0)};
    std::mutex statsLock;
    ReferenceStats total;
    auto worker = [&] {
        ReferenceStats mine;
        std::vector<size_t> near;
        for (int y; (y = nextRow++) < int(bounds.y1);) {
            for (int x = int(bounds.x0); x < int(bounds.x1); ++x) {
                PixelFootprint f = planner.pixel(x, y);
                if (f.empty) continue;
                near.clear();
                for (size_t i = 0; i < segs.size(); ++i)
                    if (strokes[i].box.meets(f.ground)) near.push_back(i);
                if (near.empty()) continue;
                ++mine.sampledPixels;
                mine.maxAcross = std::max(mine.maxAcross, f.across);
                mine.maxAlong = std::max(mine.maxAlong, f.along);
                Jitter rng{(uint64_t(opt.seed) << 40) ^ (uint64_t(y) << 20) ^ uint64_t(x)};
                rng.next();
                long long hits = 0;
                double w = f.rect.x1 - f.rect.x0, h = f.rect.y1 - f.rect.y0;
                for (int sy = 0; sy < f.along; ++sy)
                    for (int sx = 0; sx < f.across; ++sx) {
                        double px = f.rect.x0 + w * (sx + rng.next()) / f.across;
                        double py = f.rect.y0 + h * (sy + rng.next()) / f.along;
                        glm::dvec2 p;
                        if (!planner.ground(px, py, p)) continue;
                        for (size_t i : near)
                            if (strokes[i].contains(p)) {
                                ++hits;
                                break;
                            }
                    }
                mine.samples += (long long)f.across * f.along;
                // The rest of the pixel square sees no stroke: its rays miss the scene's box.
                out[size_t(y) * width + x] = double(hits) / (double(f.across) * f.along) * w * h;
            }
        }
        std::lock_guard<std::mutex> lock(statsLock);
        total.samples += mine.samples;
        total.sampledPixels += mine.sampledPixels;
        total.maxAcross = std::max(total.maxAcross, mine.maxAcross);
        total.maxAlong = std::max(total.maxAlong, mine.maxAlong);
    };
    int threads = opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stats) *stats = total;
    return out;
}

} // namespace tarmac
