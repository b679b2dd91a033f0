// Times prepareScene on issue 10's synthetic scenes (or the built-in airport) and prints
// the median of each phase over a few runs, the process's peak memory, and a hash of
// everything the GPU gets (segments, markings, levels, cell table, lists): the same hash
// before and after a change to preprocessing means the same output.
//
//   tarmac_prepare_timing SEGMENTS [SIDE=1000] [RUNS=3]     synthetic scene
//   tarmac_prepare_timing airport [RUNS=3]                   the built-in airport
//   tarmac_prepare_timing apt FILE.dat [RUNS=3]              import and prepare every airport
//                                                            of the file (wall and CPU time)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "airport/apt_dat.h"
#include "airport/apt_scene.h"
#include "airport/builtin_scene.h"
#include "airport/synthetic_scene.h"
#include "bench/measure.h"
#include "marking/prepared_scene.h"
#include "scene_fixtures.h"

using namespace tarmac;

namespace {

struct Fnv {
    uint64_t h = 1469598103934665603ull;
    template <class T> void add(const std::vector<T>& v) {
        const unsigned char* b = reinterpret_cast<const unsigned char*>(v.data());
        for (size_t i = 0; i < v.size() * sizeof(T); ++i) h = (h ^ b[i]) * 1099511628211ull;
        uint64_t n = v.size();
        for (int i = 0; i < 8; ++i) h = (h ^ ((n >> (8 * i)) & 0xFF)) * 1099511628211ull;
    }
};

std::string vmHwm() {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    char line[256];
    std::string out = "?";
    while (f && std::fgets(line, sizeof line, f))
        if (std::strncmp(line, "VmHWM:", 6) == 0) out = std::string(line + 6), out.erase(0, out.find_first_not_of(" \t")), out.pop_back();
    if (f) std::fclose(f);
    return out;
}


// CPU seconds of the whole process, every thread (preparation runs on several).
double processCpu() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// Every airport of an apt.dat file imported and prepared, RUNS times: the medians.
int timeAptFile(const std::string& path, int runs) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::string> codes = aptDatAirports(in, path);
    std::vector<double> wall, import, cpu;
    size_t segments = 0;
    for (int r = 0; r < runs; ++r) {
        using Clock = std::chrono::steady_clock;
        double cpu0 = processCpu(), importS = 0;
        auto start = Clock::now();
        segments = 0;
        for (const std::string& code : codes) {
            auto t0 = Clock::now();
            Scene scene = importAptDat(path, code).scene;
            importS += std::chrono::duration<double>(Clock::now() - t0).count();
            segments += prepareScene(std::move(scene)).segments.size();
        }
        wall.push_back(std::chrono::duration<double>(Clock::now() - start).count());
        import.push_back(importS);
        cpu.push_back(processCpu() - cpu0);
    }
    std::printf("%s: %zu airports, %zu segments, %d runs\n", path.c_str(), codes.size(), segments, runs);
    std::printf("import + prepare (median): wall %.3f s (import %.3f s), CPU of all threads %.3f s\n", median(wall),
                median(import), median(cpu));
    std::printf("peak memory (VmHWM) %s\n", vmHwm().c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) return std::fprintf(stderr, "usage: %s SEGMENTS|airport|apt FILE [SIDE] [RUNS]\n", argv[0]), 2;
    if (std::string(argv[1]) == "apt") {
        if (argc < 3) return std::fprintf(stderr, "usage: %s apt FILE.dat [RUNS]\n", argv[0]), 2;
        return timeAptFile(argv[2], argc > 3 ? std::stoi(argv[3]) : 3);
    }
    bool airport = std::string(argv[1]) == "airport";
    int arg = 2;
    size_t n = airport ? 0 : std::stoul(argv[1]);
    double side = !airport && argc > arg ? std::stod(argv[arg++]) : 1000.0;
    int runs = argc > arg ? std::stoi(argv[arg]) : 3;
    Scene scene = airport ? builtinScene() : syntheticScene(n, side);
    std::vector<std::string> order;
    std::map<std::string, std::vector<double>> times;
    std::vector<double> totals;
    uint64_t hash = 0;
    size_t segments = 0, levels = 0, entries = 0;
    for (int r = 0; r < runs; ++r) {
        PreparedScene p = prepareScene(scene);
        totals.push_back(p.prepareMs);
        for (const PhaseTime& t : p.phases) {
            if (!times.count(t.name)) order.push_back(t.name);
            times[t.name].push_back(t.ms);
        }
        Fnv f;
        f.add(p.gpuSegments), f.add(p.gpuMarkings), f.add(p.gpuLevels), f.add(p.grid.table), f.add(p.grid.lists);
        f.add(p.grid.tableOffsets);
        if (r > 0 && f.h != hash) std::printf("OUTPUT DIFFERS BETWEEN RUNS\n");
        hash = f.h;
        segments = p.segments.size(), levels = p.grid.levels.size(), entries = p.grid.lists.size();
    }
    std::printf("%s: %zu segments, %zu levels, %zu list words, %d runs\n", airport ? "airport" : "synthetic", segments,
                levels, entries, runs);
    for (const std::string& name : order) std::printf("  %-34s %10.2f ms\n", name.c_str(), median(times[name]));
    std::printf("total (median) %.2f ms, min %.2f ms\n", median(totals), *std::min_element(totals.begin(), totals.end()));
    std::printf("peak memory (VmHWM) %s\n", vmHwm().c_str());
    std::printf("output hash %016llx\n", (unsigned long long)hash);
    return 0;
}
