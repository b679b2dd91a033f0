#include "scene/image_io.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "scene/atomic_file.h"
#include "scene/scene.h"

namespace tarmac {

namespace {

struct FileCloser {
    void operator()(FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<FILE, FileCloser>;

[[noreturn]] void pngError(png_structp png, png_const_charp msg) {
    auto* what = static_cast<std::string*>(png_get_error_ptr(png));
    *what = msg;
    png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp back to the setjmp of the function that called it,
// skipping every frame in between: the functions that call setjmp below hold only
// trivially destructible locals, and the buffers they fill are allocated by their callers.

struct PngWrite {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngWrite() { png_destroy_write_struct(&png, &info); }
};

struct PngRead {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngRead() { png_destroy_read_struct(&png, &info, nullptr); }
};

bool writeRows(png_structp png, png_infop info, FILE* f, const PngImage& img, unsigned char* row, png_text* text,
               int textCount) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, f);
    if (textCount > 0) png_set_text(png, info, text, textCount);
    png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), img.bitDepth,
                 img.channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (img.bitDepth == 8 && img.channels == 4) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    if (img.bitDepth == 16) png_set_swap(png); // our samples are little-endian in memory
    size_t rowSamples = size_t(img.width) * img.channels;
    for (int y = 0; y < img.height; ++y) {
        const uint16_t* src = img.samples.data() + size_t(y) * rowSamples;
        if (img.bitDepth == 8)
            for (size_t i = 0; i < rowSamples; ++i) row[i] = static_cast<unsigned char>(src[i]);
        else
            std::memcpy(row, src, rowSamples * 2);
        png_write_row(png, row);
    }
    png_write_end(png, info);
    return true;
}

bool encode(FILE* f, const PngImage& img, std::string& err) {
    PngWrite w;
    w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, pngError, pngWarning);
    w.info = w.png ? png_create_info_struct(w.png) : nullptr;
    if (!w.info) {
        err = "out of memory";
        return false;
    }
    std::vector<unsigned char> row(size_t(img.width) * img.channels * (img.bitDepth / 8));
    std::vector<png_text> text(img.text.size());
    for (size_t i = 0; i < text.size(); ++i) {
        text[i].compression = PNG_TEXT_COMPRESSION_NONE;
        text[i].key = const_cast<char*>(img.text[i].first.c_str());
        text[i].text = const_cast<char*>(img.text[i].second.c_str());
    }
    return writeRows(w.png, w.info, f, img, row.data(), text.data(), int(text.size()));
}

// What the decoded image will be, from the header, once the expansions are set up.
struct PngLayout {
    int width = 0, height = 0, channels = 0;
    bool sixteen = false;
    size_t rowBytes = 0;
};

bool readHeader(png_structp png, png_infop info, FILE* f, PngLayout& layout) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, f);
    png_read_info(png, info);
    layout.sixteen = png_get_bit_depth(png, info) == 16;
    png_set_expand(png);
    if (layout.sixteen) png_set_swap(png);
    png_read_update_info(png, info);
    layout.width = int(png_get_image_width(png, info));
    layout.height = int(png_get_image_height(png, info));
    layout.channels = png_get_channels(png, info);
    layout.rowBytes = png_get_rowbytes(png, info);
    return true;
}

bool readRows(png_structp png, const PngLayout& layout, unsigned char* row, uint16_t* samples) {
    if (setjmp(png_jmpbuf(png))) return false;
    size_t rowSamples = size_t(layout.width) * layout.channels;
    for (int y = 0; y < layout.height; ++y) {
        png_read_row(png, row, nullptr);
        uint16_t* dst = samples + size_t(y) * rowSamples;
        if (layout.sixteen)
            std::memcpy(dst, row, rowSamples * 2);
        else
            for (size_t i = 0; i < rowSamples; ++i) dst[i] = row[i];
    }
    return true;
}

bool decode(FILE* f, PngImage& img, std::string& err) {
    PngRead r;
    r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, pngError, pngWarning);
    r.info = r.png ? png_create_info_struct(r.png) : nullptr;
    if (!r.info) {
        err = "out of memory";
        return false;
    }
    PngLayout layout;
    if (!readHeader(r.png, r.info, f, layout)) return false;
    png_textp text = nullptr;
    int count = png_get_text(r.png, r.info, &text, nullptr);
    for (int i = 0; i < count; ++i)
        if (text[i].key && text[i].text) img.text.emplace_back(text[i].key, text[i].text);
    img.width = layout.width;
    img.height = layout.height;
    img.channels = layout.channels;
    img.bitDepth = layout.sixteen ? 16 : 8;
    std::vector<unsigned char> row(layout.rowBytes);
    img.samples.resize(size_t(img.width) * img.channels * img.height);
    return readRows(r.png, layout, row.data(), img.samples.data());
}

} // namespace

std::string pngText(const PngImage& image, const std::string& key) {
    for (const auto& [k, v] : image.text)
        if (k == key) return v;
    return "";
}

void writePng(const std::string& path, const PngImage& img) {
    writeFileAtomically(path, [&](FILE* f, std::string& err) { return encode(f, img, err); });
}

PngImage readPng(const std::string& path) {
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) throw InputError(path + ": cannot open: " + std::strerror(errno));
    PngImage img;
    std::string err;
    if (!decode(f.get(), img, err)) throw InputError(path + ": not a readable PNG: " + err);
    return img;
}

std::vector<double> coverageOf(const std::vector<uint16_t>& samples) {
    std::vector<double> out(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) out[i] = samples[i] / 65535.0;
    return out;
}

} // namespace tarmac
