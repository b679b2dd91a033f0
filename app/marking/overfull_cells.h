// The overfull-cell fallback of the grid pyramid: cells listing more than kMaxListed
// segments are drawn as their mean ink (boxes per colour), which bounds a pixel's work
// however many strokes pile up in one place. Also the ink measure it rests on, which the
// pyramid's coarsest list uses too.
#pragma once
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "marking/grid_pyramid.h"

namespace tarmac {

// Beyond this many segments in one cell, the cell is drawn as its mean ink.
constexpr uint32_t kMaxListed = 128;

// A polyline's chords' total length and box: most strokes a cell lists lie outside it,
// which the box tells without reading the polyline.
struct Outline {
    double length = std::numeric_limits<double>::quiet_NaN(); // NaN: not measured yet
    glm::dvec2 lo{0}, hi{0};
};

// Hull vertices computed already for the stand-ins [first, first + vertices.size()) of
// p.standIns: their polylines are those points, so need not be evaluated again.
struct KnownPolylines {
    size_t first = 0;
    std::vector<const glm::dvec2*> vertices;
};

// The curves as 16 chords each, their outlines and ink: the scene segments' hull vertices
// (the same points), stand-ins' computed by prepare, which readies the ids a measure will
// read so that the measures can run on several threads.
struct Polylines {
    const HullTable* hulls = nullptr;
    size_t sceneCount = 0;
    const std::vector<double>* sceneArcs = nullptr; // the scene segments' arc lengths
    static constexpr uint32_t kNone = UINT32_MAX;
    std::vector<Outline> sceneOutlines; // per scene segment, once prepared
    const KnownPolylines* known = nullptr;
    std::vector<uint32_t> row;                  // per stand-in (id - sceneCount): its row below, or kNone
    std::vector<const glm::dvec2*> rowPoints;   // per prepared stand-in: its kHullVertices points
    std::vector<std::vector<glm::dvec2>> owned; // those not known, a block per prepare
    std::vector<Outline> outlines;              // per prepared stand-in
    std::vector<double> inks;
    // Readies the ids flagged in `used` (by global id) not ready yet.
    void prepare(const Scene& scene, const GridPyramid& p, const std::vector<char>& used, unsigned threads);
    std::span<const glm::dvec2> of(uint32_t id) const;
    const Outline& outline(uint32_t id) const;
    double ink(uint32_t id, const CurveSegment& s, const Scene& scene) const;
};

// Per colour: ink (square metres) and the extent it lies in.
struct Ink {
    Paint colour;
    double amount = 0;
    glm::dvec2 lo{1e300}, hi{-1e300};
};
using InkByColour = std::vector<Ink>;

// Per colour, the ink of the listed strokes inside the box [lo, hi] (length clipped to
// it, dashes by their duty cycle, stand-ins by their density) and the part of the box it
// lies in. The stand-ins listed must be prepared in `lines`.
InkByColour inkInBox(std::span<const uint32_t> list, glm::dvec2 lo, glm::dvec2 hi, const Scene& scene,
                     const std::vector<CurveSegment>& segs, const GridPyramid& p, const Polylines& lines);

// A box over [lo, hi] of one paint with `ink` square metres of strokes in it.
CurveSegment inkBox(glm::dvec2 lo, glm::dvec2 hi, uint32_t paint, double ink);

// The paint (marking id) of a colour for boxes, shared by all boxes of that colour.
uint32_t paintFor(GridPyramid& p, const Scene& scene, const Paint& colour);

// Replaces each list of g longer than kMaxListed by boxes of the mean ink of the cells a
// slice looked up there can reach; appends the boxes to p.standIns.
void replaceOverfullCells(Grid& g, const Scene& scene, const std::vector<CurveSegment>& segs, GridPyramid& p,
                          const HullTable& hulls, const std::vector<double>& arcs, unsigned threads,
                          const KnownPolylines* known = nullptr);

} // namespace tarmac
