// `tarmac bench --quick`: the instrument works. Its figures are not checked for speed
// (a loaded machine moves them), only for being complete and sane.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "scene/image_io.h"
#include "test_support.h"

using namespace tarmac;

namespace {

// Rows of a CSV file with a header, quoted fields allowed (no quotes inside them).
std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    auto split = [](const std::string& l) {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (char c : l) {
            if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) fields.emplace_back();
            else fields.back() += c;
        }
        return fields;
    };
    if (std::getline(in, line)) header = split(line);
    while (std::getline(in, line)) {
        std::vector<std::string> f = split(line);
        EXPECT_EQ(f.size(), header.size()) << path << ": " << line;
        std::map<std::string, std::string> row;
        for (size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
        rows.push_back(row);
    }
    return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
    auto it = row.find(column);
    if (it == row.end() || it->second.empty()) return NAN;
    return std::stod(it->second);
}

// tarmac's figures per view at --quick's 160x90 bound at about twice what they measured
// (lavapipe, Mesa 22.3.6, 2026-12-17; ink off by at least 0.5%), so a regression of a few
// times fails: {ink tolerance, mean error}, today's figures beside them.
struct ViewBound {
    double ink, mean;
};
const std::map<std::string, ViewBound> kTarmacBounds = {
    {"touchdown", {0.005, 0.0036}},     // ink 1.0004, mean 0.00178
    {"approach 8 km", {0.20, 0.0017}},  // ink 1.120 (1.7x: coarse stand-ins at 160x90), mean 0.00082
    {"approach 3 km", {0.053, 0.0010}}, // ink 1.026, mean 0.00050
    {"approach 1 km", {0.012, 0.0012}}, // ink 1.0057, mean 0.00057
    {"approach 300 m", {0.005, 0.0026}}, // ink 1.0015, mean 0.00128
    {"taxi", {0.005, 0.0036}},          // ink 1.0007, mean 0.00177
    {"top", {0.008, 0.0024}},           // ink 1.0039, mean 0.00118
};

} // namespace

TEST(Bench, QuickRunIsCompleteAndSane) {
    std::string dir = test::outputDir("bench-quick");
    test::RunResult r = test::runTarmac({"bench", "--quick", "--out-dir", dir}, "timeout 600");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    test::expectValidated(r);
    for (const char* part : {"targets:", "tarmac", "x empty", "faster than brute", "frame with fills", "written: "})
        EXPECT_NE(r.out.find(part), std::string::npos) << part << " missing from:\n" << r.out;

    auto runs = readCsv(dir + "/bench.csv");
    // The built-in airport's pavement is filled regions; "tarmac triangles" is the same
    // scene with it as ground triangles (as before 0.3), which the fills are timed against.
    const std::set<std::string> methods = {"seed", "tarmac", "brute", "bitmap", "empty", "tarmac triangles"};
    std::map<std::string, std::set<std::string>> methodsPerView;
    std::map<std::string, std::map<std::string, double>> timePerView;
    for (const auto& row : runs) {
        std::string view = row.at("view"), method = row.at("method");
        methodsPerView[view].insert(method);
        timePerView[view][method] = number(row, "marking_median_ms");
        for (const char* c : {"marking_median_ms", "error_mean", "error_p99", "ink", "gpu_bytes", "preprocess_ms"})
            EXPECT_TRUE(std::isfinite(number(row, c))) << view << " " << method << " " << c;
        EXPECT_GT(number(row, "gpu_bytes"), 0);
        if (method == "seed" || method == "tarmac") EXPECT_TRUE(std::isfinite(number(row, "segments_mean")));
        // tarmac paints about the reference's ink, empty none. (Brute force lacks the
        // stand-ins' prefiltering: 1.38 at 8 km; the seed's binary samples miss thin lines
        // altogether far away.)
        if (method == "tarmac") {
            ASSERT_TRUE(kTarmacBounds.count(view)) << view;
            const ViewBound& b = kTarmacBounds.at(view);
            EXPECT_NEAR(number(row, "ink"), 1.0, b.ink) << view << ": about twice today's figure";
            EXPECT_LE(number(row, "error_mean"), b.mean) << view << ": about twice today's figure";
        }
        if (method == "empty") EXPECT_EQ(number(row, "ink"), 0.0) << view;
    }
    // The bench's claim, per view: tarmac's mean error far below the seed's (70-127x at the
    // full bench's sizes; 5x is the bound here, at 160x90). Not against the bitmap: at this
    // size its coarse texture beats tarmac 8 km out (0.00063 against 0.00082, measured).
    std::map<std::string, std::map<std::string, double>> errorPerView;
    for (const auto& row : runs) errorPerView[row.at("view")][row.at("method")] = number(row, "error_mean");
    for (const auto& [view, e] : errorPerView) {
        EXPECT_LT(5 * e.at("tarmac"), e.at("seed")) << view;
        // The markings' coverage does not depend on what lies under them: identical on six
        // views, 0.3% apart at the taxi view at 160x90 (not explained yet: `render
        // --coverage` of that path is identical for the two scenes).
        EXPECT_NEAR(e.at("tarmac"), e.at("tarmac triangles"), 0.01 * e.at("tarmac triangles")) << view;
    }
    EXPECT_EQ(methodsPerView.size(), 7u) << "touchdown, four approach views, taxi, top";
    for (const auto& [view, present] : methodsPerView) {
        EXPECT_EQ(present, methods) << view;
        // Times are figures, not assertions (a loaded machine reorders them): only that each
        // is a positive time.
        for (const auto& [method, ms] : timePerView[view]) EXPECT_GT(ms, 0.0) << view << " " << method;
    }

    auto scaling = readCsv(dir + "/scaling.csv");
    std::set<std::string> series;
    for (const auto& row : scaling) {
        series.insert(row.at("series"));
        EXPECT_TRUE(std::isfinite(number(row, "marking_median_ms")));
        EXPECT_GT(number(row, "segments"), 0);
    }
    EXPECT_EQ(series, (std::set<std::string>{"fixed area", "fixed density", "image size"}));

    for (const char* plot : {"speed_error.png", "scaling_segments.png", "scaling_size.png"}) {
        PngImage png = readPng(dir + "/" + plot);
        EXPECT_GT(png.width, 500) << plot;
        EXPECT_FALSE(std::filesystem::exists(dir + "/" + plot + ".tmp")) << plot;
    }
}

TEST(Bench, BadInputIsOneLineWithExit2) {
    for (std::vector<std::string> args : {std::vector<std::string>{"bench", "--methods", "fast"},
                                          {"bench", "--texels", "0"},
                                          {"bench", "--size", "0x5"},
                                          {"bench", "--frobnicate"}}) {
        test::RunResult r = test::runTarmac(args);
        EXPECT_EQ(r.exitCode, 2) << args[1];
        EXPECT_EQ(test::messageLines(r.err).size(), 1u) << r.err;
    }
    test::RunResult help = test::runTarmac({"bench", "--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("--quick"), std::string::npos);
}
