// `tarmac compare`: screenshot regression as users run it, with the suite's own gate.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "cli/command_setup.h"
#include "cli/commands.h"
#include "compare/image_compare.h"
#include "scene/atomic_file.h"

namespace tarmac {

namespace fs = std::filesystem;

namespace {

const char* kCompareHelp = R"(usage: tarmac compare EXPECTED ACTUAL [--tolerance N] [--max-fraction F]
                      [--diff OUT.png|DIR] [--report FILE.json]

Compares two PNG images, or two folders of PNG images matched by name (a rendered camera
path against its committed goldens): colour images and 16-bit coverage images alike. A
pixel differs when any colour channel is off by more than N 8-bit steps (coverage: N/255
of full scale); an image matches when at most F of its pixels differ.

  --tolerance N     per-channel delta a pixel may have and still match (default 2)
  --max-fraction F  fraction of pixels that may differ (default 0.002)
  --diff PATH       where and how much, for each image with differing pixels: the
                    amplified delta in red over a dimmed copy of the expected image
                    (with folders, PATH is a folder and the diffs keep the images' names)
  --report FILE     every figure of every image as JSON

Each image gets one line on stdout: whether it matches, the fraction of differing
pixels, the largest delta and where it is, the box the differing pixels lie in. When the
two images were rendered by different drivers (the text chunks `tarmac render` writes),
a warning says so: a different lavapipe may legitimately move pixels.

Exit codes: 0 every image within the gate, 1 any image beyond it, 2 bad input (a missing
or unreadable file, different sizes or formats, a folder with an image the other lacks).
)";

struct Pair {
    std::string name, expected, actual;
};

std::vector<std::string> pngsIn(const std::string& dir) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (e.is_regular_file() && ext == ".png") names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<Pair> pairs(const std::string& expected, const std::string& actual) {
    for (const std::string& p : {expected, actual})
        if (!fs::exists(p)) throw InputError(p + ": no such file or folder");
    bool dirE = fs::is_directory(expected), dirA = fs::is_directory(actual);
    if (dirE != dirA) throw InputError(std::string(dirE ? expected : actual) + ": is a folder, and " +
                                       (dirE ? actual : expected) + " is not: compare two files or two folders");
    if (!dirE) return {{fs::path(actual).filename().string(), expected, actual}};
    std::vector<std::string> e = pngsIn(expected), a = pngsIn(actual);
    std::set<std::string> inE(e.begin(), e.end()), inA(a.begin(), a.end());
    std::vector<std::string> problems;
    for (const std::string& n : e)
        if (!inA.count(n)) problems.push_back((fs::path(actual) / n).string() + ": missing (" + n + " is in " + expected + ")");
    for (const std::string& n : a)
        if (!inE.count(n)) problems.push_back((fs::path(expected) / n).string() + ": missing (" + n + " is in " + actual + ")");
    if (!problems.empty()) {
        for (size_t i = 0; i + 1 < problems.size(); ++i) std::fprintf(stderr, "tarmac: %s\n", problems[i].c_str());
        throw InputError(problems.back());
    }
    if (e.empty()) throw InputError(expected + ": holds no PNG images");
    std::vector<Pair> out;
    for (const std::string& n : e) out.push_back({n, (fs::path(expected) / n).string(), (fs::path(actual) / n).string()});
    return out;
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\', out += c;
        else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else out += c;
    }
    return out + "\"";
}

struct Result {
    Pair pair;
    ImageComparison c;
    std::string expectedRenderer, actualRenderer;
};

std::string report(const CompareGate& gate, const std::vector<Result>& results) {
    std::string s = "{\n  \"tolerance\": " + std::to_string(gate.tolerance) + ",\n  \"max_fraction\": ";
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.9g", gate.maxFraction);
    s += buf;
    s += ",\n  \"images\": [";
    for (size_t i = 0; i < results.size(); ++i) {
        const Result& r = results[i];
        const ImageComparison& c = r.c;
        std::snprintf(buf, sizeof buf,
                      "%s\n    {\"name\": %s, \"width\": %d, \"height\": %d, \"format\": \"%s\", \"differing_pixels\": %zu, "
                      "\"fraction\": %.9g, \"largest_delta\": %.6g, \"largest_at\": [%d, %d], ",
                      i ? "," : "", jsonString(r.pair.name).c_str(), c.width, c.height, c.coverage ? "coverage16" : "colour8",
                      c.differing, c.fraction, c.worst, c.worstX, c.worstY);
        s += buf;
        if (c.differing) std::snprintf(buf, sizeof buf, "\"box\": [%d, %d, %d, %d], ", c.boxX0, c.boxY0, c.boxX1, c.boxY1);
        else std::snprintf(buf, sizeof buf, "\"box\": null, ");
        s += buf;
        s += "\"pass\": " + std::string(c.pass ? "true" : "false") + ", \"expected\": " + jsonString(r.pair.expected) +
             ", \"actual\": " + jsonString(r.pair.actual) + ", \"expected_renderer\": " + jsonString(r.expectedRenderer) +
             ", \"actual_renderer\": " + jsonString(r.actualRenderer) + "}";
    }
    return s + "\n  ]\n}\n";
}

} // namespace

int runCompare(const std::vector<std::string>& args) {
    if (wantsHelp(args)) return std::printf("%s", kCompareHelp), 0;
    ParsedArgs p = parseArgs(args, {{"--tolerance", "--max-fraction", "--diff", "--report"}, {}});
    if (p.positional.size() != 2)
        throw InputError("compare: expected EXPECTED and ACTUAL, got " + std::to_string(p.positional.size()) +
                         " paths (see --help)");
    CompareGate gate;
    if (auto v = p.value("--tolerance")) gate.tolerance = parseCount("--tolerance", *v, 0, 255);
    if (auto v = p.value("--max-fraction")) {
        gate.maxFraction = parseNumber("--max-fraction", *v);
        if (!(gate.maxFraction >= 0 && gate.maxFraction <= 1)) throw InputError("--max-fraction: must be 0 to 1, got " + *v);
    }
    const std::string& expected = p.positional[0];
    const std::string& actual = p.positional[1];
    std::vector<Pair> todo = pairs(expected, actual);
    const bool folders = fs::is_directory(expected);
    auto diffPath = p.value("--diff");
    if (diffPath && folders) {
        std::error_code ec;
        fs::create_directories(*diffPath, ec);
        if (!fs::is_directory(*diffPath)) throw InputError(*diffPath + ": cannot create the diff folder");
    }
    // Every image is read and checked before anything is written.
    std::vector<Result> results;
    std::vector<std::pair<PngImage, PngImage>> images;
    for (const Pair& pr : todo) {
        PngImage e = readPng(pr.expected), a = readPng(pr.actual);
        Result r{pr, {}, rendererOf(e), rendererOf(a)};
        try {
            r.c = compareImages(e, a, gate);
        } catch (const InputError& err) {
            throw InputError(pr.actual + ": " + err.what() + " (against " + pr.expected + ")");
        }
        results.push_back(r);
        images.emplace_back(std::move(e), std::move(a));
    }
    int beyond = 0;
    for (size_t i = 0; i < results.size(); ++i) {
        const Result& r = results[i];
        const ImageComparison& c = r.c;
        if (!r.expectedRenderer.empty() && !r.actualRenderer.empty() && r.expectedRenderer != r.actualRenderer)
            std::fprintf(stderr, "tarmac: warning: %s: rendered by '%s', its expected image by '%s': a different driver "
                         "may legitimately move pixels\n", r.pair.name.c_str(), r.actualRenderer.c_str(),
                         r.expectedRenderer.c_str());
        const char* unit = c.coverage ? "/255 of full scale" : "";
        if (c.differing == 0)
            std::printf("%s: matches (no pixel beyond %d; largest delta %.3g%s)\n", r.pair.name.c_str(), gate.tolerance,
                        c.worst, unit);
        else
            std::printf("%s: %s: %.4f%% of pixels (%zu) beyond %d, largest delta %.3g%s at (%d, %d), in (%d, %d)-(%d, %d)\n",
                        r.pair.name.c_str(), c.pass ? "matches" : "DIFFERS", 100 * c.fraction, c.differing, gate.tolerance,
                        c.worst, unit, c.worstX, c.worstY, c.boxX0, c.boxY0, c.boxX1, c.boxY1);
        beyond += !c.pass;
        if (diffPath && c.differing > 0) {
            std::string out = folders ? (fs::path(*diffPath) / r.pair.name).string() : *diffPath;
            writePng(out, diffImage(images[i].first, images[i].second, gate)); // whole or not at all
        }
    }
    if (auto rep = p.value("--report")) {
        std::string text = report(gate, results);
        writeFileAtomically(*rep, [&](FILE* f, std::string& err) {
            if (std::fwrite(text.data(), 1, text.size(), f) == text.size()) return true;
            err = "short write";
            return false;
        });
    }
    if (results.size() > 1)
        std::printf("%zu images: %zu match, %d differ\n", results.size(), results.size() - size_t(beyond), beyond);
    return beyond ? 1 : 0;
}

} // namespace tarmac
