#include "compare/image_compare.h"

#include <algorithm>
#include <cstdlib>

#include "scene/scene.h"

namespace tarmac {

namespace {

const char* kRendererKey = "tarmac:renderer"; // "DEVICE / DRIVER INFO"
const char* kSoftwareKey = "Software";        // PNG's registered keyword: "tarmac 0.2.0"

bool isCoverage(const PngImage& img) { return img.channels == 1 && img.bitDepth == 16; }

// 8-bit steps per sample step: 16-bit images compare on their own scale.
double stepScale(const PngImage& img) { return img.bitDepth == 16 ? 255.0 / 65535.0 : 1.0; }

std::string describe(const PngImage& img) {
    return std::to_string(img.width) + "x" + std::to_string(img.height) + " " +
           (isCoverage(img) ? "16-bit coverage" : std::to_string(img.channels) + "-channel " + std::to_string(img.bitDepth) + "-bit");
}

} // namespace

ImageComparison compareImages(const PngImage& e, const PngImage& a, const CompareGate& gate) {
    if (e.width != a.width || e.height != a.height || e.channels != a.channels || e.bitDepth != a.bitDepth)
        throw InputError("the images differ in size or format: expected " + describe(e) + ", actual " + describe(a));
    ImageComparison c;
    c.width = e.width, c.height = e.height;
    c.coverage = isCoverage(e);
    // Colour compares its colour channels (alpha is the frame's, always opaque).
    const int channels = e.channels >= 3 ? 3 : e.channels;
    const double scale = stepScale(e);
    const size_t pixels = size_t(e.width) * e.height;
    for (size_t i = 0; i < pixels; ++i) {
        int delta = 0;
        for (int k = 0; k < channels; ++k)
            delta = std::max(delta, std::abs(int(e.samples[i * e.channels + k]) - int(a.samples[i * a.channels + k])));
        double steps = delta * scale;
        int x = int(i % size_t(e.width)), y = int(i / size_t(e.width));
        if (steps > c.worst) c.worst = steps, c.worstX = x, c.worstY = y;
        if (steps > gate.tolerance + 1e-9) {
            if (c.differing++ == 0) c.boxX0 = c.boxX1 = x, c.boxY0 = c.boxY1 = y;
            c.boxX0 = std::min(c.boxX0, x), c.boxX1 = std::max(c.boxX1, x);
            c.boxY0 = std::min(c.boxY0, y), c.boxY1 = std::max(c.boxY1, y);
        }
    }
    c.fraction = pixels ? double(c.differing) / double(pixels) : 0.0;
    c.pass = c.fraction <= gate.maxFraction;
    return c;
}

PngImage diffImage(const PngImage& e, const PngImage& a, const CompareGate& gate) {
    compareImages(e, a, gate); // the same checks of size and format
    PngImage d{e.width, e.height, 4, 8, {}, {}};
    const size_t pixels = size_t(e.width) * e.height;
    const int channels = e.channels >= 3 ? 3 : e.channels;
    const double scale = stepScale(e);
    d.samples.reserve(pixels * 4);
    for (size_t i = 0; i < pixels; ++i) {
        double grey = 0;
        int delta = 0;
        for (int k = 0; k < channels; ++k) {
            grey += e.samples[i * e.channels + k] * scale;
            delta = std::max(delta, std::abs(int(e.samples[i * e.channels + k]) - int(a.samples[i * a.channels + k])));
        }
        double steps = delta * scale;
        uint16_t dim = uint16_t(std::min(255.0, 0.35 * grey / channels)); // the expected image, dimmed
        uint16_t red = steps > gate.tolerance + 1e-9 ? 255 : uint16_t(std::min(255.0, dim + 16 * steps));
        d.samples.insert(d.samples.end(), {red, dim, dim, 255});
    }
    return d;
}

std::string rendererOf(const PngImage& image) {
    std::string device = pngText(image, kRendererKey), software = pngText(image, kSoftwareKey);
    if (device.empty()) return "";
    return software.empty() ? device : software + " on " + device;
}

void stampRenderer(PngImage& image, const std::string& tarmacVersion, const std::string& device) {
    image.text.emplace_back(kSoftwareKey, "tarmac " + tarmacVersion);
    image.text.emplace_back(kRendererKey, device);
}

} // namespace tarmac
