// PNG files. Writes go to a temporary file beside the target and are renamed into place,
// so a failed or interrupted run never leaves a half-written image.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tarmac {

struct PngImage {
    int width = 0, height = 0, channels = 0, bitDepth = 0; // bitDepth 8 or 16
    std::vector<uint16_t> samples; // row-major, interleaved channels, at bitDepth's range
    // tEXt chunks (keyword, text), written before the pixels: who made the image.
    std::vector<std::pair<std::string, std::string>> text;
};

// The text chunk's value for `key`, or "" when the image has none.
std::string pngText(const PngImage& image, const std::string& key);

// 8-bit sRGB RGBA (channels = 4) or 16-bit greyscale (channels = 1). Throws InputError
// naming the file when it cannot be written.
void writePng(const std::string& path, const PngImage& image);
PngImage readPng(const std::string& path); // throws InputError

// Linear coverage in [0, 1] from 16-bit samples (`render --coverage`'s greyscale), one per
// pixel, row-major: what every comparison with the CPU reference reads.
std::vector<double> coverageOf(const std::vector<uint16_t>& samples);
inline std::vector<double> coverageOf(const PngImage& image) { return coverageOf(image.samples); }

} // namespace tarmac
