#include "airport/stroke_font.h"

#include <map>
#include <stdexcept>

namespace tarmac {

namespace {

// Centre lines stay half a stroke inside the 20 x 60 ft box.
constexpr double L = 2.5, R = 17.5, B = 2.5, T = 57.5, M = 10;

std::map<char, std::vector<GlyphStroke>> makeFont() {
    std::map<char, std::vector<GlyphStroke>> f;
    f['0'] = {{{{M, T}, {15.3, 54.5}, {R, 45}, {R, 15}, {15.3, 5.5}, {M, B}, {4.7, 5.5}, {L, 15}, {L, 45}, {4.7, 54.5}},
               true, true}};
    f['1'] = {{{{M, B}, {M, T}, {5, 51}}, false, false}};
    f['2'] = {{{{L, 46}, {4.7, 54.5}, {M, T}, {15.3, 54.5}, {R, 46}, {15.8, 37}, {11, 27}}, false, true},
              {{{11, 27}, {L, B}, {R, B}}, false, false}};
    f['3'] = {{{{L, 52}, {M, T}, {R, 49}, {M, 31}}, false, true},
              {{{M, 31}, {R, 18}, {14, 5}, {M, B}, {L, 8}}, false, true}};
    f['4'] = {{{{14, B}, {14, T}, {L, 18}, {R, 18}}, false, false}};
    f['5'] = {{{{R, T}, {L, T}, {L, 33}}, false, false},
              {{{L, 33}, {M, 36}, {R, 25}, {15.5, 7}, {M, B}, {L, 8}}, false, true}};
    f['6'] = {{{{15, T}, {6, 44}, {L, 22}, {M, B}, {R, 14}, {R, 24}, {M, 33}, {L, 26}}, false, true}};
    f['7'] = {{{{L, T}, {R, T}, {7, B}}, false, false}};
    f['8'] = {{{{M, 31}, {16, 38}, {16, 52}, {M, T}, {4, 52}, {4, 38}}, true, true},
              {{{M, 31}, {R, 22}, {R, 9}, {M, B}, {L, 9}, {L, 22}}, true, true}};
    f['9'] = {{{{M, T}, {15.3, 54.5}, {R, 46}, {15.3, 37.5}, {M, 34}, {4.7, 37.5}, {L, 46}, {4.7, 54.5}}, true, true},
              {{{R, 46}, {R, 30}, {16, 14}, {12.5, 4.5}, {7, B}, {L, 5}}, false, true}};
    f['L'] = {{{{L, T}, {L, B}, {R, B}}, false, false}};
    f['C'] = {{{{R, 50}, {M, T}, {L, 45}, {L, 15}, {M, B}, {R, 10}}, false, true}};
    f['R'] = {{{{L, B}, {L, T}, {12, T}, {R, 50}, {R, 38}, {12, 31}, {L, 31}}, false, false},
              {{{10, 31}, {R, B}}, false, false}};
    return f;
}

} // namespace

const std::vector<GlyphStroke>& glyph(char c) {
    static const std::map<char, std::vector<GlyphStroke>> font = makeFont();
    auto it = font.find(c);
    if (it == font.end()) throw std::out_of_range(std::string("no stroke glyph for '") + c + "'");
    return it->second;
}

} // namespace tarmac
