#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "bench/progress.h"
#include "bench/report.h"
#include "bench/run.h"
#include "cli/command_setup.h"
#include "cli/commands.h"
#include "airport/default_airport.h"
#include "api/bridge.h"
#include "gpu/session.h"

namespace tarmac {

namespace {

const char* kBenchHelp = R"(usage: tarmac bench [SCENE] [options]

Speed against error. Renders SCENE (the built-in default airport when omitted; glTF, or
an apt.dat file with --airport) at the touchdown view, the approach at 8 km, 3 km, 1 km
and 300 m, the taxi path and the view from above, with every method on the same device
and frames:
  seed    the published method as written (binary tests, chord-only cell lists)
  tarmac  the production pass
  brute   tarmac's evaluation of every segment for every pixel (no grid)
  bitmap  the markings baked into a mipmapped texture, trilinear, 16x anisotropic
  empty   a full-screen pass writing a constant: the floor
On the built-in airport, whose pavement is filled regions, seed, bitmap and empty run on
the same airport with its pavement as ground triangles (their passes paint no fills),
and tarmac once more on it ("tarmac triangles"); the targets line compares the frame
(ground + marking pass) with fills against that one.
For each: the marking pass's GPU time (timestamp queries: 2 warm-up frames for every
method, then the median and quartiles of the repeats, the methods interleaved frame by
frame so the machine's load falls on all alike; brute force at most 3 timed frames, each
takes seconds), the ground pass's, the coverage error against the
CPU reference (mean and p99 of |error| over covered pixels, ink ratio), segments
evaluated per pixel (brute force: all of them), GPU memory and preprocessing time (the preparation alone). Then scaling runs: synthetic
scenes of 5 m segments from 100 to 1,000,000 at a fixed area (1 km^2) and a fixed
density (10,000 per km^2) at 320x180, each with the prepared scene's own CPU memory
beside its GPU memory, and image sizes. Writes a table to stdout, bench.csv,
scaling.csv and the plots speed_error.png, scaling_segments.png, scaling_size.png
(drawn by gnuplot) into --out-dir.

  --airport ICAO     the airport to open from an apt.dat SCENE
  --size WxH         the views' image size (default 1280x720)
  --error-size WxH   the error pass's image size (default 320x180)
  --repeats N        timed frames per measurement, after 2 warm-up frames (default 9)
  --methods LIST     comma-separated subset of seed,tarmac,brute,bitmap,empty (default all)
  --texels LIST      the bitmap's texel sizes in metres (default 0.1,0.2,0.5; 0.05 needs
                     about 1.7 GiB)
  --segments LIST    the scaling runs' segment counts (default 100,1000,10000,100000,1000000)
  --no-scaling       only the views
  --out-dir DIR      where the CSV files and plots go (default bench-results)
  --quick            a run of under a minute, to check the instrument, not to quote:
                     160x90 views and error pass, 3 repeats, texel 0.5, scaling at
                     100 and 1000 segments at 160x90 (brute force at 100 only)
  --cell-size M, --filter-margin M, --no-cell-split, --no-overlap-shares
                     the grid's options, as for render

Figures, not tests: the machine's load moves the times; compare within one run.
Exit codes: 0 success, 2 bad input or usage, 1 internal failure.
)";

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) items.push_back(item);
    return items;
}

} // namespace

int runBench(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kBenchHelp), 0;
    OptionSpec spec{{"--airport", "--size", "--error-size", "--repeats", "--methods", "--texels", "--segments",
                     "--out-dir", "--cell-size", "--filter-margin"},
                    {"--quick", "--no-scaling", "--no-cell-split", "--no-overlap-shares"}};
    ParsedArgs p = parseArgs(args, spec);
    bool quick = p.has("--quick");
    BenchOptions o;
    o.grid = prepareOptions(p);
    o.grid.cellSize = 0; // the synthetic squares span 100 m to 10 km: each its own size
    if (quick) {
        o.frames = {{160, 90}, 1, 3};
        o.errorSize = {160, 90};
        o.texels = {0.5};
        o.segmentCounts = {100, 1000};
        o.bruteUpTo = 100; // a brute-force frame of 1000 segments takes 1.5 s at 160x90
        o.imageSizes = {{160, 90}, {320, 180}};
        o.scalingFrames = {{160, 90}, 1, 3};
    } else {
        o.segmentCounts = {100, 1000, 10000, 100000, 1000000};
        o.imageSizes = {{320, 180}, {640, 360}, {1280, 720}, {1920, 1080}};
    }
    auto toExtent = [](glm::uvec2 s) { return VkExtent2D{s.x, s.y}; };
    if (auto v = p.value("--size")) o.frames.size = toExtent(parseSize("--size", *v));
    if (auto v = p.value("--error-size")) o.errorSize = toExtent(parseSize("--error-size", *v));
    if (auto v = p.value("--repeats")) o.frames.repeats = parseCount("--repeats", *v, 1, 1000);
    if (auto v = p.value("--methods")) {
        o.methods.clear();
        for (const std::string& name : splitList(*v)) {
            auto m = parseMarkingMethod(name);
            if (!m) throw InputError("bench: --methods: unknown method '" + name + "' (seed, tarmac, brute, bitmap, empty)");
            o.methods.push_back(*m);
        }
        if (o.methods.empty()) throw InputError("bench: --methods: name at least one method");
    }
    if (auto v = p.value("--texels")) {
        o.texels.clear();
        for (const std::string& t : splitList(*v)) {
            double metres = parseNumber("--texels", t);
            if (!(metres >= 0.01 && metres <= 100)) throw InputError("bench: --texels: each must be 0.01 to 100 m");
            o.texels.push_back(metres);
        }
        if (o.texels.empty()) throw InputError("bench: --texels: give at least one size");
    }
    if (auto v = p.value("--segments")) {
        o.segmentCounts.clear();
        for (const std::string& n : splitList(*v)) o.segmentCounts.push_back(size_t(parseCount("--segments", n, 10, 4000000)));
    }
    if (p.has("--no-scaling")) o.segmentCounts.clear(), o.imageSizes.clear();
    std::string outDir = p.value("--out-dir").value_or("bench-results");
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (!std::filesystem::is_directory(outDir)) throw InputError(outDir + ": cannot create the output directory");

    Scene loaded = loadScene(p);
    // The methods it compares paint on the plane z = 0; only tarmac's drapes on terrain.
    if (hasTerrain(loaded)) throw InputError(loaded.source + ": bench compares methods on flat ground; this scene has terrain");
    ReadyScene scene = prepareScene(wrapScene(std::move(loaded)), prepareOptions(p));
    // The built-in airport's pavement is filled regions; as triangles it is the frame
    // before 0.3, which the fills are measured against (an apt.dat or glTF scene has no
    // such twin: its regions are all there is).
    std::optional<ReadyScene> triangles;
    if (p.positional.empty()) {
        AirportSpec airport;
        airport.pavementAsTriangles = true;
        triangles = prepareScene(wrapScene(defaultAirport(airport)), prepareOptions(p));
        o.triangles = &*triangles;
    }
    Session session;
    auto start = std::chrono::steady_clock::now();
    BenchResults results = runBench(session.dev, scene, o, [&](int done, int total, const std::string& what) {
        printProgress(done, total, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), what);
    });
    int code = session.finish(0);
    if (code != 0) return code; // figures from a run with validation errors are not reported
    printTable(stdout, results);
    printTargets(stdout, results);
    std::printf("\n%s: %zu segments; bench took %.0f s\n", preparedOf(scene).scene.source.c_str(), scene.segmentCount(),
                results.seconds);
    for (const std::string& f : writeCsv(outDir, results)) std::printf("written: %s\n", f.c_str());
    for (const std::string& f : writePlots(outDir, results)) std::printf("written: %s\n", f.c_str());
    return 0;
}

} // namespace tarmac
