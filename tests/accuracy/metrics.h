// The figures of issue 8: per distance band (the pixel centre's ground hit, measured
// from the eye) the mean and 99th percentile of |tarmac - reference| over the pixels
// that either image covers, and the ink ratio (sum tarmac / sum reference); and flicker,
// the mean frame-to-frame change of tarmac's images over the reference's own.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "camera/camera.h"

namespace tarmac::accuracy {

struct Band {
    const char* name;
    double near, far; // metres from the eye
};
// 2-10 m, 10-100 m, 100 m-1 km, 1-10 km.
const std::vector<Band>& bands();

struct BandFigures {
    size_t pixels = 0; // pixels in the band that either image covers
    double meanError = 0, p99Error = 0, maxError = 0;
    double inkTarmac = 0, inkReference = 0;
    double ink() const { return inkReference > 0 ? inkTarmac / inkReference : (inkTarmac > 0 ? INFINITY : 1.0); }
};

// Collects per-pixel errors frame by frame, then reduces them per band.
class BandErrors {
public:
    BandErrors();
    void add(const Camera& cam, int width, int height, const std::vector<double>& tarmac,
             const std::vector<double>& reference);
    std::vector<BandFigures> figures() const; // one per bands() entry
private:
    std::vector<std::vector<double>> errors_;
    std::vector<double> inkT_, inkR_;
};

// Colour against the reference's layers (issue 17): per pixel the largest difference of
// the linear premultiplied red, green, blue and alpha, over the pixels either image
// covers. Alpha counts: composited over any ground, an error of alpha shows as much as
// one of colour (a black border's excess has almost no colour, only alpha).
struct ColourFigures {
    size_t pixels = 0;
    double meanError = 0, p99Error = 0, maxError = 0;
};
ColourFigures colourError(const std::vector<glm::dvec4>& tarmac, const std::vector<glm::dvec4>& reference);

// Distance from the eye to the ground hit of the pixel centre's ray; negative for sky.
double centreDistance(const CameraBasis& b, const Camera& cam, int width, int height, int x, int y);

// Mean over consecutive pairs and all pixels of |frame[k+1] - frame[k]|.
double meanFrameChange(const std::vector<std::vector<double>>& frames);

// Flicker of a slow move. `change` is the mean absolute frame-to-frame change (issue 8's
// measure); the reference's, averaged over two independently seeded runs, still carries
// their sampling noise, which only ever adds to it (so `ratio` can read low where the
// true change is tiny: far away). `rms` is the root-mean-square change; the reference's
// is estimated from the product of the two runs' changes, whose expectation is the true
// squared change whatever the noise (unbiased; 0 when the estimate is not positive).
struct Flicker {
    double tarmacChange = 0, referenceChange = 0;
    double tarmacRms = 0, referenceRms = 0;
    // The reference's own sampling noise per pixel (RMS of one run's error, from the two
    // runs' difference): a change below it is not resolved.
    double referenceNoise = 0;
    double ratio() const { return referenceChange > 0 ? tarmacChange / referenceChange : INFINITY; }
    double rmsRatio() const { return referenceRms > 0 ? tarmacRms / referenceRms : INFINITY; }
};
using Frames = std::vector<std::vector<double>>;
Flicker flicker(const Frames& tarmac, const Frames& referenceA, const Frames& referenceB);

} // namespace tarmac::accuracy
