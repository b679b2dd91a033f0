// The screenshot gate: two images of one size and format compared pixel by pixel. A
// pixel differs when any channel is off by more than the tolerance (in 8-bit steps; a
// 16-bit coverage image on its own scale, one step being 1/255 of full scale); the images
// match when at most maxFraction of their pixels differ. What `tarmac compare` and the
// suite's golden tests both use: one gate.
#pragma once
#include <string>

#include "scene/image_io.h"

namespace tarmac {

struct CompareGate {
    int tolerance = 2;           // 8-bit steps per channel
    double maxFraction = 0.002;  // of the pixels
};

struct ImageComparison {
    int width = 0, height = 0;
    bool coverage = false;  // 16-bit greyscale coverage (else 8-bit colour)
    size_t differing = 0;   // pixels beyond the tolerance
    double fraction = 0;    // of all pixels
    double worst = 0;       // the largest channel delta, in 8-bit steps (coverage: 1/255 of full scale)
    int worstX = -1, worstY = -1; // where it is (-1: the images are identical)
    int boxX0 = 0, boxY0 = 0, boxX1 = -1, boxY1 = -1; // the differing pixels' bounding box
    bool pass = true;
};

// Throws InputError naming the two images when their sizes or formats differ.
ImageComparison compareImages(const PngImage& expected, const PngImage& actual, const CompareGate& gate);

// Where and how much: the expected image dimmed to grey, with each pixel's delta in red
// (amplified 16 times) and the differing pixels at full red; 8-bit RGBA.
PngImage diffImage(const PngImage& expected, const PngImage& actual, const CompareGate& gate);

// The renderer that made an image, from the text chunks `render` writes ("" if none).
std::string rendererOf(const PngImage& image);
// The text chunks `render` writes: tarmac's version and the device and driver.
void stampRenderer(PngImage& image, const std::string& tarmacVersion, const std::string& device);

} // namespace tarmac
