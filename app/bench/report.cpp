#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "layout.h"
#include "scene/atomic_file.h"

namespace tarmac {

namespace {

double mib(size_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

// Bitmap runs differ by texel size; the other methods run once per view.
std::string label(const MethodRun& r) { return r.method == "bitmap" ? r.method + " " + r.setting : r.method; }

const MethodRun* find(const BenchResults& r, const std::string& method, const std::string& view) {
    for (const MethodRun& m : r.runs)
        if (m.method == method && m.view == view) return &m;
    return nullptr;
}

void writeText(const std::string& path, const std::string& text) {
    writeFileAtomically(path, [&](FILE* f, std::string&) { return std::fwrite(text.data(), 1, text.size(), f) == text.size(); });
}

std::string csvField(const std::string& s) { return "\"" + s + "\""; }

} // namespace

void printTable(FILE* out, const BenchResults& r) {
    std::fprintf(out, "device: %s; views at %ux%u, error against the CPU reference at %ux%u\n\n", r.device.c_str(),
                 r.size.width, r.size.height, r.errorSize.width, r.errorSize.height);
    std::fprintf(out, "%-15s %-20s %22s %7s  %7s %6s %6s  %18s %9s %9s\n", "view", "method", "marking ms [q1-q3]",
                 "ground", "mean", "p99", "ink", "segs/px max listed", "GPU MiB", "prep ms");
    // Grouped by view, in the order the views were measured.
    std::vector<std::string> views;
    for (const MethodRun& m : r.runs)
        if (std::find(views.begin(), views.end(), m.view) == views.end()) views.push_back(m.view);
    for (const std::string& v : views) {
        for (const MethodRun& m : r.runs) {
            if (m.view != v) continue;
            char timing[64], segs[32];
            std::snprintf(timing, sizeof timing, "%.2f [%.2f-%.2f]", m.passes.marking.median, m.passes.marking.q1,
                          m.passes.marking.q3);
            if (m.passes.counted) std::snprintf(segs, sizeof segs, "%.2f %u %.1f", m.passes.segmentsMean, m.passes.segmentsMax, m.passes.listedMean);
            else std::snprintf(segs, sizeof segs, "-");
            std::fprintf(out, "%-15s %-20s %22s %7.2f  %7.4f %6.3f %6.3f  %18s %9.2f %9.1f\n", v.c_str(), label(m).c_str(),
                         timing, m.passes.groundMs, m.error.mean, m.error.p99, m.error.ink(), segs, mib(m.gpuBytes),
                         m.preprocessMs);
        }
    }
    if (r.scaling.empty()) return;
    std::fprintf(out, "\n%-14s %-7s %9s %8s %10s %22s %18s %9s %9s %9s\n", "scaling", "method", "segments", "side m",
                 "image", "marking ms [q1-q3]", "segs/px max listed", "GPU MiB", "prep ms", "scene MiB");
    for (const ScalingRun& s : r.scaling) {
        char timing[64], image[32], segs[32];
        std::snprintf(timing, sizeof timing, "%.2f [%.2f-%.2f]", s.passes.marking.median, s.passes.marking.q1,
                      s.passes.marking.q3);
        std::snprintf(image, sizeof image, "%ux%u", s.size.width, s.size.height);
        if (s.passes.counted) std::snprintf(segs, sizeof segs, "%.2f %u %.1f", s.passes.segmentsMean, s.passes.segmentsMax, s.passes.listedMean);
        else std::snprintf(segs, sizeof segs, "-");
        std::fprintf(out, "%-14s %-7s %9zu %8.0f %10s %22s %18s %9.2f %9.1f %9.1f\n", s.series.c_str(), s.method.c_str(),
                     s.segments, s.side, image, timing, segs, mib(s.gpuBytes), s.preprocessMs, s.sceneMiB);
    }
}

void printTargets(FILE* out, const BenchResults& r) {
    for (const std::string& why : r.notRun) std::fprintf(out, "\nnot run: %s\n", why.c_str());
    std::fprintf(out, "\ntargets:\n");
    for (const MethodRun& t : r.runs) {
        if (t.method != "tarmac") continue;
        const MethodRun* e = find(r, "empty", t.view);
        const MethodRun* s = find(r, "seed", t.view);
        if (e && e->passes.marking.median > 0)
            std::fprintf(out, "  %-15s tarmac %.1fx empty (target 2x)", t.view.c_str(),
                         t.passes.marking.median / e->passes.marking.median);
        else std::fprintf(out, "  %-15s", t.view.c_str());
        if (s && t.error.mean > 0)
            std::fprintf(out, "; seed %.2fx tarmac's time, %.1fx its mean error", s->passes.marking.median /
                         std::max(1e-9, t.passes.marking.median), s->error.mean / t.error.mean);
        // The bitmaps at no more memory than tarmac's: their error over tarmac's.
        for (const MethodRun& b : r.runs)
            if (b.method == "bitmap" && b.view == t.view && t.error.mean > 0)
                std::fprintf(out, "; bitmap %s (%.0f MiB vs %.1f) %.1fx error", b.setting.c_str(), mib(b.gpuBytes),
                             mib(t.gpuBytes), b.error.mean / t.error.mean);
        // The pavement as fills against the same pavement as triangles: the whole frame.
        if (const MethodRun* tri = find(r, "tarmac triangles", t.view)) {
            double fills = t.passes.groundMs + t.passes.marking.median;
            double before = tri->passes.groundMs + tri->passes.marking.median;
            std::fprintf(out, "; frame with fills %.1f ms, with triangles %.1f (ground %.1f): %.2fx (target 1x)", fills,
                         before, tri->passes.groundMs, fills / std::max(1e-9, before));
        }
        std::fprintf(out, "\n");
    }
    for (const char* series : {"fixed area", "fixed density"}) {
        // Brute force against tarmac at the largest count both ran (the target is at 10,000).
        // Issue 10's targets compare 100,000 segments with 1,000 (else the extremes run).
        const ScalingRun *tarmac = nullptr, *brute = nullptr, *smallest = nullptr, *largest = nullptr;
        const ScalingRun *thousand = nullptr, *hundredThousand = nullptr;
        for (const ScalingRun& s : r.scaling) {
            if (s.series != series || s.method != "tarmac") continue;
            if (!smallest) smallest = &s;
            largest = &s;
            if (s.segments == 1000) thousand = &s;
            if (s.segments == 100000) hundredThousand = &s;
            for (const ScalingRun& b : r.scaling)
                if (b.series == s.series && b.method == "brute" && b.segments == s.segments) tarmac = &s, brute = &b;
        }
        if (tarmac && brute && tarmac->passes.marking.median > 0)
            std::fprintf(out, "  %s, %zu segments: tarmac %.0fx faster than brute (target 100x at 10,000)\n", series,
                         tarmac->segments, brute->passes.marking.median / tarmac->passes.marking.median);
        const ScalingRun* prep = hundredThousand ? hundredThousand : largest;
        if (prep && std::string(series) == "fixed area")
            std::fprintf(out, "  %s: preprocessing %zu segments %.0f ms (target 200 ms at 100,000); GPU memory %.0f B per "
                         "segment, cells and stand-ins included (records %zu B)\n",
                         series, prep->segments, prep->preprocessMs, double(prep->gpuBytes) / double(prep->segments),
                         sizeof(gpu::Segment));
        if (thousand && hundredThousand) smallest = thousand, largest = hundredThousand;
        if (smallest && largest && smallest != largest && smallest->passes.marking.median > 0)
            std::fprintf(out, "  %s: marking pass at %zu segments %.2fx that at %zu (target %s)\n", series,
                         largest->segments, largest->passes.marking.median / smallest->passes.marking.median,
                         smallest->segments, std::string(series) == "fixed area" ? "1.5x" : "1.2x");
    }
}

std::vector<std::string> writeCsv(const std::string& dir, const BenchResults& r) {
    std::string bench = "view,method,setting,width,height,marking_median_ms,marking_q1_ms,marking_q3_ms,frames,"
                        "ground_median_ms,error_mean,error_p99,error_max,ink,active_pixels,segments_mean,segments_max,"
                        "listed_mean,gpu_bytes,preprocess_ms,label\n";
    char line[512];
    for (const MethodRun& m : r.runs) {
        std::snprintf(line, sizeof line, "%s,%s,%s,%u,%u,%.4f,%.4f,%.4f,%d,%.4f,%.6f,%.6f,%.6f,%.6f,%zu,%s,%s,%s,%zu,%.3f,%s\n",
                      csvField(m.view).c_str(), m.method.c_str(), csvField(m.setting).c_str(), r.size.width,
                      r.size.height, m.passes.marking.median, m.passes.marking.q1, m.passes.marking.q3,
                      m.passes.marking.frames, m.passes.groundMs, m.error.mean, m.error.p99, m.error.max, m.error.ink(),
                      m.error.active, m.passes.counted ? std::to_string(m.passes.segmentsMean).c_str() : "",
                      m.passes.counted ? std::to_string(m.passes.segmentsMax).c_str() : "",
                      m.passes.counted ? std::to_string(m.passes.listedMean).c_str() : "", m.gpuBytes,
                      m.preprocessMs, csvField(label(m)).c_str());
        bench += line;
    }
    std::string scaling = "series,method,segments,side_m,width,height,pixels,marking_median_ms,marking_q1_ms,"
                          "marking_q3_ms,segments_mean,segments_max,listed_mean,gpu_bytes,preprocess_ms,scene_mib\n";
    for (const ScalingRun& s : r.scaling) {
        std::snprintf(line, sizeof line, "%s,%s,%zu,%.1f,%u,%u,%u,%.4f,%.4f,%.4f,%s,%s,%s,%zu,%.3f,%.3f\n",
                      csvField(s.series).c_str(), s.method.c_str(), s.segments, s.side, s.size.width, s.size.height,
                      s.size.width * s.size.height, s.passes.marking.median, s.passes.marking.q1, s.passes.marking.q3,
                      s.passes.counted ? std::to_string(s.passes.segmentsMean).c_str() : "",
                      s.passes.counted ? std::to_string(s.passes.segmentsMax).c_str() : "",
                      s.passes.counted ? std::to_string(s.passes.listedMean).c_str() : "", s.gpuBytes, s.preprocessMs,
                      s.sceneMiB);
        scaling += line;
    }
    std::string a = dir + "/bench.csv", b = dir + "/scaling.csv";
    writeText(a, bench);
    writeText(b, scaling);
    return {a, b};
}

namespace {

// A gnuplot datablock ($name << EOD): the plot's points, taken from the same figures as
// the CSV files. gnuplot breaks a line at every point a filter drops, so each curve gets
// a block of its own rather than one filtered file.
struct Curve {
    std::string title;
    std::vector<std::pair<double, double>> points;
};

std::string blocks(const std::string& prefix, const std::vector<Curve>& curves) {
    std::string s;
    char row[64];
    for (size_t i = 0; i < curves.size(); ++i) {
        s += "$" + prefix + std::to_string(i) + " << EOD\n";
        for (auto [x, y] : curves[i].points) {
            std::snprintf(row, sizeof row, "%.6g %.6g\n", x, std::max(y, 1e-6)); // log axes: no zeros
            s += row;
        }
        s += "EOD\n";
    }
    return s;
}

std::string plotCommand(const std::string& prefix, const std::vector<Curve>& curves, const std::string& style) {
    std::string s = "plot ";
    for (size_t i = 0; i < curves.size(); ++i)
        s += std::string(i ? ", " : "") + "$" + prefix + std::to_string(i) + " using 1:2 " + style + " pt " +
             std::to_string(5 + int(i) % 10) + " ps 1.3 title '" + curves[i].title + "'";
    return s + "\n";
}

std::vector<Curve> scalingCurves(const BenchResults& r, const std::vector<std::string>& series,
                                 const std::vector<std::string>& methods, double (*x)(const ScalingRun&),
                                 double (*y)(const ScalingRun&)) {
    std::vector<Curve> curves;
    for (const std::string& name : series)
        for (const std::string& method : methods) {
            Curve c{method + (series.size() > 1 ? ", " + name : ""), {}};
            for (const ScalingRun& s : r.scaling)
                if (s.series == name && s.method == method) c.points.push_back({x(s), y(s)});
            if (!c.points.empty()) curves.push_back(c);
        }
    return curves;
}

} // namespace

std::vector<std::string> writePlots(const std::string& dir, const BenchResults& r) {
    // One gnuplot script; each plot goes to a temporary name and is renamed once gnuplot
    // has finished, so a failed run leaves no half-drawn PNG.
    std::string size = std::to_string(r.size.width) + "x" + std::to_string(r.size.height);
    std::vector<Curve> methods;
    for (const MethodRun& m : r.runs) {
        auto it = std::find_if(methods.begin(), methods.end(), [&](const Curve& c) { return c.title == label(m); });
        if (it == methods.end()) it = methods.insert(methods.end(), Curve{label(m), {}});
        it->points.push_back({m.passes.marking.median, m.error.mean});
    }
    std::string script = "set datafile separator whitespace\nset logscale xy\nset grid\n";
    script += blocks("m", methods);
    script += "set terminal pngcairo size 1000,700 font ',10'\nset key outside right\n"
              "set output '" + dir + "/speed_error.png.tmp'\n"
              "set title 'Marking pass time against coverage error: one point per method and view, " + r.device +
              ", views " + size + "'\n"
              "set xlabel 'marking pass GPU time, ms (median)'\nset ylabel 'mean |coverage error| against the CPU reference'\n";
    script += plotCommand("m", methods, "with points");
    std::vector<std::string> plots = {dir + "/speed_error.png"};
    std::vector<Curve> time = scalingCurves(r, {"fixed area", "fixed density"}, {"tarmac", "brute"},
                                            [](const ScalingRun& s) { return double(s.segments); },
                                            [](const ScalingRun& s) { return s.passes.marking.median; });
    if (!time.empty()) {
        std::vector<Curve> prep = scalingCurves(r, {"fixed area", "fixed density"}, {"tarmac"},
                                                [](const ScalingRun& s) { return double(s.segments); },
                                                [](const ScalingRun& s) { return s.preprocessMs; });
        std::vector<Curve> memory = scalingCurves(r, {"fixed area", "fixed density"}, {"tarmac"},
                                                  [](const ScalingRun& s) { return double(s.segments); },
                                                  [](const ScalingRun& s) { return double(s.gpuBytes); });
        script += blocks("t", time) + blocks("p", prep) + blocks("g", memory);
        script += "set terminal pngcairo size 1500,520 font ',10'\nset output '" + dir + "/scaling_segments.png.tmp'\n"
                  "unset title\nset key inside left top\nset xlabel 'segments'\n"
                  "set multiplot layout 1,3 title 'Synthetic scenes of 5 m segments: fixed area 1 km^2, fixed density "
                  "10,000 per km^2 (" + r.device + ")'\n";
        script += "set ylabel 'marking pass GPU time, ms (median)'\n" + plotCommand("t", time, "with linespoints");
        script += "set ylabel 'preprocessing, ms'\n" + plotCommand("p", prep, "with linespoints");
        script += "set ylabel 'GPU memory, bytes'\n" + plotCommand("g", memory, "with linespoints");
        script += "unset multiplot\n";
        plots.push_back(dir + "/scaling_segments.png");
    }
    std::vector<Curve> pixels = scalingCurves(r, {"image size"}, {"tarmac", "empty"},
                                              [](const ScalingRun& s) { return double(s.size.width) * s.size.height; },
                                              [](const ScalingRun& s) { return s.passes.marking.median; });
    if (!pixels.empty()) {
        script += blocks("s", pixels);
        script += "set terminal pngcairo size 1000,700 font ',10'\nset output '" + dir + "/scaling_size.png.tmp'\n"
                  "set key outside right\nset title 'Marking pass time against image size, default view (" + r.device +
                  ")'\nset xlabel 'pixels'\nset ylabel 'marking pass GPU time, ms (median)'\n";
        script += plotCommand("s", pixels, "with linespoints");
        plots.push_back(dir + "/scaling_size.png");
    }
    std::string scriptPath = dir + "/plots.gnuplot";
    writeText(scriptPath, script);
    std::string log = dir + "/gnuplot.log";
    std::string command = "gnuplot '" + scriptPath + "' >'" + log + "' 2>&1";
    if (std::system(command.c_str()) != 0) {
        for (const std::string& p : plots) std::filesystem::remove(p + ".tmp");
        throw std::runtime_error("gnuplot failed (is gnuplot installed?); see " + log);
    }
    for (const std::string& p : plots) std::filesystem::rename(p + ".tmp", p);
    return plots;
}

} // namespace tarmac
