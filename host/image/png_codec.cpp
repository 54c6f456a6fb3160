// libpng reports errors by longjmp; every libpng call happens inside one function whose locals
// are trivially destructible, so the jump skips no destructor.
#include "image/png_codec.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <string>

namespace tamarin::detail {
namespace {

struct PngError {
    char message[256] = {};
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
    auto* error = static_cast<PngError*>(png_get_error_ptr(png));
    std::snprintf(error->message, sizeof error->message, "%s", message);
    png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // warnings are not errors; libpng's go to stderr

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + length);
}

void no_flush(png_structp) {}

int color_type(int channels) {
    switch (channels) {
        case 1: return PNG_COLOR_TYPE_GRAY;
        case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
        case 3: return PNG_COLOR_TYPE_RGB;
        default: return PNG_COLOR_TYPE_RGBA;
    }
}

// 8-bit sRGB bytes of an f32 linear image; alpha is coverage and only clamped.
std::vector<std::uint8_t> to_srgb8(const Image& image) {
    const auto* src = reinterpret_cast<const float*>(image.pixels.data());
    const std::size_t n = image.pixels.size() / sizeof(float);
    const bool has_alpha = image.channels == 2 || image.channels == 4;
    std::vector<std::uint8_t> bytes(n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool alpha = has_alpha && static_cast<int>(i % image.channels) == image.channels - 1;
        float v = alpha ? std::clamp(src[i], 0.0f, 1.0f) : linear_to_srgb(src[i]);
        if (std::isnan(v)) v = 0.0f;
        bytes[i] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
    return bytes;
}

// Returns false with `error` filled when libpng failed. `rows` points at every row.
bool write_png(std::vector<std::uint8_t>& out, png_bytep* rows, int width, int height, int channels,
               bool linear, int level, PngError& error) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
    if (!png) {
        std::snprintf(error.message, sizeof error.message, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        if (!info) std::snprintf(error.message, sizeof error.message, "out of memory");
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, &out, append_bytes, no_flush);
    png_set_compression_level(png, level);
    // At level 1 the sub predictor alone: on two 256² goldens (best of 15) 2.2–2.8 ms for files
    // 4–5 % larger than libpng's adaptive choice among all five filters (3.4–17 ms). Whoever asks
    // for a higher level wants size, and gets the adaptive choice (which can lose on tiny, flat
    // frames: 48² frames of a cube were 3 % larger at level 9); level 0 stores unfiltered.
    png_set_filter(png, PNG_FILTER_TYPE_BASE,
                   level == 0 ? PNG_FILTER_NONE : level == 1 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 color_type(channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
                 PNG_FILTER_TYPE_BASE);
    if (linear)
        png_set_gAMA(png, info, 1.0);
    else
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

Expected<std::vector<std::uint8_t>> encode_png(const Image& image, int compression_level) {
    if (image.empty() || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != image.byte_size())
        return Diagnostic::error("cannot encode PNG: invalid image");
    if (compression_level < 0 || compression_level > 9)
        return Diagnostic::error("cannot encode PNG: compression level " +
                                 std::to_string(compression_level) + " is not in 0..9");
    std::vector<std::uint8_t> converted;
    if (image.type == PixelType::f32) converted = to_srgb8(image);
    const std::uint8_t* pixels = converted.empty() ? image.pixels.data() : converted.data();
    const std::size_t stride = static_cast<std::size_t>(image.width) * image.channels;
    std::vector<png_bytep> rows(image.height);
    for (int y = 0; y < image.height; ++y)
        rows[y] = const_cast<png_bytep>(pixels + stride * y);  // libpng's API is not const

    std::vector<std::uint8_t> out;
    out.reserve(image.width * image.height * image.channels / 2 + 1024);
    PngError error;
    const bool linear = image.type == PixelType::u8 && image.encoding == ColorEncoding::linear;
    if (!write_png(out, rows.data(), image.width, image.height, image.channels, linear,
                   compression_level, error))
        return Diagnostic::error(std::string("cannot encode PNG: ") + error.message);
    return out;
}

}  // namespace tamarin::detail
