#include "accuracy/metrics.h"

#include <algorithm>
#include <cmath>

namespace tarmac::accuracy {

const std::vector<Band>& bands() {
    static const std::vector<Band> b = {{"2-10 m", 2, 10}, {"10-100 m", 10, 100}, {"100 m-1 km", 100, 1000},
                                        {"1-10 km", 1000, 10000}};
    return b;
}

double centreDistance(const CameraBasis& b, const Camera& cam, int width, int height, int x, int y) {
    glm::dvec3 v = pixelRay(b, width, height, x + 0.5, y + 0.5);
    if (!(cam.eye.z > 0 && v.z < 0)) return -1;
    return -cam.eye.z / v.z * glm::length(v);
}

BandErrors::BandErrors() : errors_(bands().size()), inkT_(bands().size(), 0), inkR_(bands().size(), 0) {}

void BandErrors::add(const Camera& cam, int width, int height, const std::vector<double>& tarmac,
                     const std::vector<double>& reference) {
    CameraBasis b = cameraBasis(cam);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            size_t i = size_t(y) * width + x;
            double d = centreDistance(b, cam, width, height, x, y);
            for (size_t k = 0; k < bands().size(); ++k) {
                if (!(d >= bands()[k].near && d < bands()[k].far)) continue;
                inkT_[k] += tarmac[i], inkR_[k] += reference[i];
                if (tarmac[i] > 0 || reference[i] > 0) errors_[k].push_back(std::abs(tarmac[i] - reference[i]));
            }
        }
}

std::vector<BandFigures> BandErrors::figures() const {
    std::vector<BandFigures> out(bands().size());
    for (size_t k = 0; k < out.size(); ++k) {
        std::vector<double> e = errors_[k];
        std::sort(e.begin(), e.end());
        BandFigures& f = out[k];
        f.pixels = e.size();
        f.inkTarmac = inkT_[k], f.inkReference = inkR_[k];
        if (e.empty()) continue;
        for (double v : e) f.meanError += v;
        f.meanError /= double(e.size());
        f.p99Error = e[std::min(e.size() - 1, size_t(0.99 * double(e.size())))];
        f.maxError = e.back();
    }
    return out;
}

ColourFigures colourError(const std::vector<glm::dvec4>& tarmac, const std::vector<glm::dvec4>& reference) {
    std::vector<double> e;
    for (size_t i = 0; i < tarmac.size() && i < reference.size(); ++i) {
        if (!(tarmac[i].w > 0 || reference[i].w > 0)) continue;
        glm::dvec4 d = glm::abs(tarmac[i] - reference[i]);
        e.push_back(std::max({d.x, d.y, d.z, d.w}));
    }
    std::sort(e.begin(), e.end());
    ColourFigures f;
    f.pixels = e.size();
    if (e.empty()) return f;
    for (double v : e) f.meanError += v;
    f.meanError /= double(e.size());
    f.p99Error = e[std::min(e.size() - 1, size_t(0.99 * double(e.size())))];
    f.maxError = e.back();
    return f;
}

double meanFrameChange(const std::vector<std::vector<double>>& frames) {
    double sum = 0;
    size_t n = 0;
    for (size_t k = 1; k < frames.size(); ++k)
        for (size_t i = 0; i < frames[k].size(); ++i) sum += std::abs(frames[k][i] - frames[k - 1][i]), ++n;
    return n ? sum / double(n) : 0.0;
}

Flicker flicker(const Frames& tarmac, const Frames& a, const Frames& b) {
    Flicker f;
    f.tarmacChange = meanFrameChange(tarmac);
    f.referenceChange = 0.5 * (meanFrameChange(a) + meanFrameChange(b));
    double squares = 0, products = 0, noise = 0;
    size_t n = 0, m = 0;
    for (size_t k = 0; k < a.size(); ++k)
        for (size_t i = 0; i < a[k].size(); ++i, ++m) noise += 0.5 * (a[k][i] - b[k][i]) * (a[k][i] - b[k][i]);
    if (m) f.referenceNoise = std::sqrt(noise / double(m));
    for (size_t k = 1; k < tarmac.size(); ++k)
        for (size_t i = 0; i < tarmac[k].size(); ++i) {
            double dt = tarmac[k][i] - tarmac[k - 1][i];
            squares += dt * dt;
            products += (a[k][i] - a[k - 1][i]) * (b[k][i] - b[k - 1][i]);
            ++n;
        }
    if (n) f.tarmacRms = std::sqrt(squares / double(n)), f.referenceRms = products > 0 ? std::sqrt(products / double(n)) : 0;
    return f;
}

} // namespace tarmac::accuracy
