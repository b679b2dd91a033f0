// apt.dat line types (the codes on chain nodes, below 100) as tarmac marking styles with
// painted dimensions. Codes and names are X-Plane's (apt.dat 1100/1200 specification,
// "Line types"); dimensions are FAA AC 150/5340-1M's where the FAA has the marking, and
// say where they come from otherwise.
#pragma once
#include <glm/glm.hpp>
#include <vector>

namespace tarmac {

// One stroke of a line type, placed along the chain: `offset` metres to the left of the
// direction of travel (node order), `lines` parallel copies `spacing` apart.
struct LineStroke {
    double offset = 0;
    double width = 0.1524;
    double dashOn = 0, dashOff = 0;
    int lines = 1;
    double spacing = 0;
    glm::vec4 color{1, 1, 1, 1};
    bool border = false; // the black under-stroke of a bordered line type
};

struct LineStyle {
    const char* name = "";
    std::vector<LineStroke> strokes; // painted in order: a black border first
};

// The style of line type `code`, or nullptr when tarmac does not know it. Codes 51-64,
// 70-75, 80-82 and 90-92 are the black-bordered versions of code - 50: the same strokes
// over a black stroke 6 in wider on each side (FAA AC 150/5340-1M: a black outline
// of 6 in on light pavement), solid, covering all of them.
const LineStyle* lineStyle(int code);

} // namespace tarmac
