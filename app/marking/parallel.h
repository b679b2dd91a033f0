// Work split over a few threads in contiguous chunks, for preprocessing: each chunk
// writes its own output and the caller joins them in chunk order, so the result does not
// depend on the thread count.
#pragma once
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace tarmac {

// `requested` threads, or (0) the machine's, at most 8.
inline unsigned threadCount(unsigned requested) {
    unsigned n = requested ? requested : std::thread::hardware_concurrency();
    return std::clamp(n, 1u, 8u);
}

// Calls fn(chunk, begin, end) for `chunks` contiguous ranges covering [0, n), chunk 0 on
// the calling thread. Below `minPerChunk` items a chunk is not worth a thread, so fewer
// chunks are used; the number used is returned (the chunks past it are not called).
template <class Fn>
size_t parallelChunks(size_t n, unsigned threads, size_t minPerChunk, Fn&& fn) {
    size_t chunks = std::max<size_t>(1, std::min<size_t>(threads, n / std::max<size_t>(1, minPerChunk)));
    auto range = [&](size_t c) { return std::pair<size_t, size_t>(n * c / chunks, n * (c + 1) / chunks); };
    std::vector<std::thread> pool;
    for (size_t c = 1; c < chunks; ++c)
        pool.emplace_back([&, c] {
            auto [b, e] = range(c);
            fn(c, b, e);
        });
    auto [b, e] = range(0);
    fn(size_t(0), b, e);
    for (std::thread& t : pool) t.join();
    return chunks;
}

} // namespace tarmac
