// A stroke font for runway designators: each glyph is a few centre-line polylines in a
// 20 x 60 ft box (FAA AC 150/5340-1 numerals), drawn with a 5 ft stroke. Curved strokes
// are smoothed by the renderer from their few points.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace tarmac {

struct GlyphStroke {
    std::vector<glm::dvec2> points; // feet, x to the right, y up, inside the glyph box
    bool closed = false;
    bool smooth = false;
};

constexpr double kGlyphWidthFt = 20, kGlyphHeightFt = 60, kGlyphStrokeFt = 5;

// Digits 0-9 and the letters L, C and R; throws std::out_of_range for anything else.
const std::vector<GlyphStroke>& glyph(char c);

} // namespace tarmac
