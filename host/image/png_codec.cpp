// libpng reports errors by longjmp; every libpng call happens inside one function per direction
// whose locals are trivially destructible, so the jump skips no destructor.
#include "image/png_codec.h"

#include <png.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <memory>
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

FileSignature file_signature(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    unsigned char signature[8] = {};
    in.read(reinterpret_cast<char*>(signature), sizeof signature);
    if (in.gcount() == 8 && png_sig_cmp(signature, 0, 8) == 0) return FileSignature::png;
    if (in.gcount() >= 3 && signature[0] == 0xFF && signature[1] == 0xD8 && signature[2] == 0xFF)
        return FileSignature::jpeg;
    return FileSignature::unknown;
}

std::string check_limits(std::int64_t width, std::int64_t height, const ImageLimits& limits) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width <= 0 || height <= 0) return "corrupt or unsupported image: empty image (" + size + ")";
    if (width > limits.max_dimension || height > limits.max_dimension)
        return "image is " + size + ", larger than the limit of " +
               std::to_string(limits.max_dimension) + " pixels per side";
    const auto pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    if (pixels > limits.max_pixels)
        return "image is " + size + " (" + std::to_string(pixels) + " pixels), more than the limit of " +
               std::to_string(limits.max_pixels) + " pixels";
    return {};
}

namespace {

// What the header says, read before any pixel.
struct PngHeader {
    png_uint_32 width = 0, height = 0;
    int channels = 0;     // after the expansions below
    int bit_depth = 0;    // 8 or 16 after them
    bool linear = false;  // gAMA 1.0 and no sRGB chunk
};

enum class PngStep { header, pixels };

// Reads the header (step header) or, with `header` known and `rows` allocated, the pixels.
// libpng's errors jump back here, which is why this function owns no C++ object.
bool read_png(std::FILE* fp, PngHeader& header, png_bytep* rows, PngError& error) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
    if (!png) {
        std::snprintf(error.message, sizeof error.message, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        if (!info) std::snprintf(error.message, sizeof error.message, "out of memory");
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    // Huge headers are refused by our own limits first; libpng's defaults stay as a backstop.
    png_init_io(png, fp);
    png_read_info(png, info);
    const int type = png_get_color_type(png, info);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (png_get_bit_depth(png, info) == 16 && std::endian::native == std::endian::little)
        png_set_swap(png);  // PNG stores big-endian; we read native uint16
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    header.width = png_get_image_width(png, info);
    header.height = png_get_image_height(png, info);
    header.channels = png_get_channels(png, info);
    header.bit_depth = png_get_bit_depth(png, info);
    double gamma = 0.0;
    header.linear = !png_get_valid(png, info, PNG_INFO_sRGB) && png_get_gAMA(png, info, &gamma) &&
                    gamma > 0.99 && gamma < 1.01;
    if (rows) {
        png_read_image(png, rows);
        png_read_end(png, nullptr);
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

Expected<Image> decode_png(const std::filesystem::path& file, const ImageLimits& limits,
                           std::optional<ColorEncoding> encoding) {
    auto fail = [](const std::string& message) {
        return Diagnostic::error("corrupt or unsupported image: " + message);
    };
    std::unique_ptr<std::FILE, FileCloser> fp(std::fopen(file.c_str(), "rb"));
    if (!fp) return Diagnostic::error("cannot open image: cannot read the file");
    PngHeader header;
    PngError error;
    if (!read_png(fp.get(), header, nullptr, error)) return fail(error.message);
    if (const std::string problem = check_limits(header.width, header.height, limits); !problem.empty())
        return Diagnostic::error(problem);

    const bool wide = header.bit_depth == 16;
    const int channels = std::min(header.channels, 4);
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(header.width) * header.height *
                                  header.channels * (wide ? 2 : 1));
    const std::size_t stride = raw.size() / header.height;
    std::vector<png_bytep> rows(header.height);
    for (png_uint_32 y = 0; y < header.height; ++y) rows[y] = raw.data() + stride * y;
    std::rewind(fp.get());
    if (!read_png(fp.get(), header, rows.data(), error)) return fail(error.message);
    if (encoding) header.linear = *encoding == ColorEncoding::linear;  // the workspace knows better

    const auto w = static_cast<int>(header.width), h = static_cast<int>(header.height);
    if (!wide) {
        Image image = make_image(w, h, channels, PixelType::u8,
                                 header.linear ? ColorEncoding::linear : ColorEncoding::srgb);
        image.pixels = std::move(raw);  // channels ≤ 4 always holds for 8-bit PNG
        return image;
    }
    // 16-bit integers hold sRGB-encoded colour like 8-bit ones unless gAMA says linear; alpha
    // (the last channel of grey+alpha and RGBA) is coverage and never decoded.
    Image image = make_image(w, h, channels, PixelType::f32, ColorEncoding::linear);
    const auto* src = reinterpret_cast<const std::uint16_t*>(raw.data());
    auto* dst = reinterpret_cast<float*>(image.pixels.data());
    const bool has_alpha = channels == 2 || channels == 4;
    for (std::size_t i = 0, n = image.pixels.size() / sizeof(float); i < n; ++i) {
        const float v = src[i] / 65535.0f;
        const bool alpha = has_alpha && static_cast<int>(i % channels) == channels - 1;
        dst[i] = alpha || header.linear ? v : srgb_to_linear(v);
    }
    return image;
}

}  // namespace tamarin::detail
