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

// libpng reports errors by longjmp; keep the C++ objects out of the frame it jumps over.
bool encode(FILE* f, const PngImage& img, std::string& err) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        err = "out of memory";
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), img.bitDepth,
                 img.channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (img.bitDepth == 8 && img.channels == 4) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    if (img.bitDepth == 16) png_set_swap(png); // our samples are little-endian in memory
    size_t rowSamples = size_t(img.width) * img.channels;
    std::vector<unsigned char> row(rowSamples * (img.bitDepth / 8));
    for (int y = 0; y < img.height; ++y) {
        const uint16_t* src = img.samples.data() + size_t(y) * rowSamples;
        if (img.bitDepth == 8)
            for (size_t i = 0; i < rowSamples; ++i) row[i] = static_cast<unsigned char>(src[i]);
        else
            std::memcpy(row.data(), src, rowSamples * 2);
        png_write_row(png, row.data());
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

bool decode(FILE* f, PngImage& img, std::string& err) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        err = "out of memory";
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    bool sixteen = png_get_bit_depth(png, info) == 16;
    png_set_expand(png);
    if (sixteen) png_set_swap(png);
    png_read_update_info(png, info);
    img.width = int(png_get_image_width(png, info));
    img.height = int(png_get_image_height(png, info));
    img.channels = png_get_channels(png, info);
    img.bitDepth = sixteen ? 16 : 8;
    size_t rowBytes = png_get_rowbytes(png, info);
    std::vector<unsigned char> row(rowBytes);
    size_t rowSamples = size_t(img.width) * img.channels;
    img.samples.resize(rowSamples * img.height);
    for (int y = 0; y < img.height; ++y) {
        png_read_row(png, row.data(), nullptr);
        uint16_t* dst = img.samples.data() + size_t(y) * rowSamples;
        if (img.bitDepth == 16)
            std::memcpy(dst, row.data(), rowSamples * 2);
        else
            for (size_t i = 0; i < rowSamples; ++i) dst[i] = row[i];
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

} // namespace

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

} // namespace tarmac
