// CPU reference renderer for coverage, in double precision: each pixel is supersampled
// with stratified jittered rays, and each ground hit is tested against every stroke by
// exact (numerically minimised) distance to the curve. It shares only the curve's
// definition with the shader, none of its evaluation, grid or footprint code.
#pragma once
#include <vector>

#include "camera/camera.h"
#include "marking/curve.h"

namespace tarmac {

struct HeightField;

// Far away a pixel's square covers a ground footprint many times longer than wide, and a
// fixed grid of samples would leave strata tens of metres long on dashes and bars. So the
// samples along each screen axis follow the footprint's ground extent along that axis:
// one per `spacing` metres, clamped to [minPerAxis, maxPerAxis], at most maxPerPixel in
// all (the longer axis gives way first). `scale` multiplies the density and all three
// limits per axis: scale 2 is "double the samples" for the convergence check.
struct ReferenceOptions {
    double spacing = 0.375; // metres: 64 across a 24 m footprint (8 km on a 3 degree approach)
    int minPerAxis = 32;    // near field: 32 x 32, so its noise (~0.002 mean) is a tenth of the 0.02 target
    int maxPerAxis = 512;
    int maxPerPixel = 1 << 16;
    double scale = 1;
    unsigned seed = 1;
    int threads = 0; // 0: every hardware thread
    // Over terrain: its surface as a function (reference/surface.h), traced instead of the
    // scene's terrain triangles, which then only guide the rays to it.
    const HeightField* ground = nullptr;
};

// What a run cost, for harnesses and the convergence check to print.
struct ReferenceStats {
    double seconds = 0;
    long long samples = 0;       // rays traced in all
    long long sampledPixels = 0; // pixels whose footprint can meet a stroke
    int maxAcross = 0, maxAlong = 0; // largest per-axis counts used (screen x, screen y)
};

// Coverage in [0, 1], row-major, row 0 at the top.
// `scene` supplies the markings' styles (parallel copies, dashes).
std::vector<double> referenceCoverage(const std::vector<CurveSegment>& segments, const Scene& scene,
                                      const Camera& cam, int width, int height, const ReferenceOptions& opt = {},
                                      ReferenceStats* stats = nullptr);

// The markings alone as METHOD.md composites them, per pixel: each sample takes every
// marking whose strokes hold it, over the ones before in file order (premultiplied linear
// colour, the marking's alpha), and a pixel is the mean of its samples. `coverage` is the
// union's, as referenceCoverage gives it for the same options. `summed` is what the
// pass's far model means: every marking's own coverage added (a core that names its rim
// adds none), so summed / coverage - 1 is what counting overlaps twice costs there.
// Filled regions (Scene::regions) lie under the markings: each sample first takes the
// regions that hold it, in file order, each over the ones before; `regions` is the mean
// number of regions holding a sample (two sharing an edge: 1 all along it).
struct ReferenceLayers {
    std::vector<double> coverage;
    std::vector<double> regions;
    std::vector<glm::dvec4> premultiplied; // linear rgb times alpha, alpha
    std::vector<double> summed;
};
ReferenceLayers referenceLayers(const std::vector<CurveSegment>& segments, const Scene& scene, const Camera& cam,
                                int width, int height, const ReferenceOptions& opt = {},
                                ReferenceStats* stats = nullptr);

// Exact distance from p to the segment's curve (and the chord-frame parameter of the
// nearest point), and whether p lies in the segment's strokes as the style defines them.
// With `within` finite only curve points within that distance are searched: a result
// above `within` then only means "farther than within".
double exactCurveDistance(const CurveSegment& s, glm::dvec2 p, double* nearestX = nullptr, double within = -1);
bool insideStroke(const CurveSegment& s, const Marking& style, glm::dvec2 p);

} // namespace tarmac
