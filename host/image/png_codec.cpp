// Decoding through libpng, which reports errors by longjmp: every libpng call happens inside one
// function whose locals are trivially destructible, so the jump skips no destructor. Encoding
// writes the PNG container itself around one libdeflate stream (libpng is not involved).
#include "image/png_codec.h"

#include "image/fast_deflate.h"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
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

// [SECTION] The encoder: the PNG container written here, DEFLATE by libdeflate. libpng would
// filter and deflate row by row through zlib and checksum separately; one filter pass and one
// whole-buffer libdeflate call were 1.7× faster at level 1 on textured 256² goldens (0.73 against
// 1.27 ms a frame, files 7 % smaller), and libdeflate's adler32 and crc32 are vectorised.

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    const std::uint8_t bytes[4] = {static_cast<std::uint8_t>(v >> 24), static_cast<std::uint8_t>(v >> 16),
                                   static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
    out.insert(out.end(), bytes, bytes + 4);
}

// Appends one chunk: length, type, data, and the CRC-32 of type and data.
void put_chunk(std::vector<std::uint8_t>& out, const char (&type)[5], const std::uint8_t* data, std::size_t size) {
    put_u32(out, static_cast<std::uint32_t>(size));
    const std::size_t type_at = out.size();
    out.insert(out.end(), type, type + 4);
    if (size) out.insert(out.end(), data, data + size);
    put_u32(out, libdeflate_crc32(0, out.data() + type_at, size + 4));
}

void put_chunk(std::vector<std::uint8_t>& out, const char (&type)[5], std::initializer_list<std::uint32_t> words) {
    std::vector<std::uint8_t> data;
    for (std::uint32_t w : words) put_u32(data, w);
    put_chunk(out, type, data.data(), data.size());
}

std::uint8_t paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

enum Filter : std::uint8_t { k_none, k_sub, k_up, k_average, k_paeth };

// One filtered row (without its filter byte). `above` is null for the first row (zeros).
void filter_row(Filter filter, const std::uint8_t* __restrict row, const std::uint8_t* __restrict above, std::size_t size,
                std::size_t bpp, std::uint8_t* __restrict out) {  // restrict: lets the compiler vectorise
    switch (filter) {
        case k_none: std::memcpy(out, row, size); return;
        case k_sub: {
            for (std::size_t x = 0; x < bpp && x < size; ++x) out[x] = row[x];
            // 16 bytes at a time: the compiler kept this loop scalar (a byte a cycle), and it was
            // most of the fast encoder's time.
            using Bytes = std::uint8_t __attribute__((vector_size(16)));
            std::size_t x = bpp;
            for (; x + 16 <= size; x += 16) {
                Bytes here, left;
                std::memcpy(&here, row + x, 16);
                std::memcpy(&left, row + x - bpp, 16);
                const Bytes difference = here - left;
                std::memcpy(out + x, &difference, 16);
            }
            for (; x < size; ++x) out[x] = static_cast<std::uint8_t>(row[x] - row[x - bpp]);
            return;
        }
        case k_up:
            for (std::size_t x = 0; x < size; ++x) out[x] = static_cast<std::uint8_t>(row[x] - (above ? above[x] : 0));
            return;
        case k_average:
            for (std::size_t x = 0; x < size; ++x) {
                const int a = x >= bpp ? row[x - bpp] : 0, b = above ? above[x] : 0;
                out[x] = static_cast<std::uint8_t>(row[x] - ((a + b) >> 1));
            }
            return;
        case k_paeth:
            for (std::size_t x = 0; x < size; ++x) {
                const int a = x >= bpp ? row[x - bpp] : 0, b = above ? above[x] : 0;
                const int c = above && x >= bpp ? above[x - bpp] : 0;
                out[x] = static_cast<std::uint8_t>(row[x] - paeth(a, b, c));
            }
            return;
    }
}

// The sum of the filtered bytes as signed values: the PNG specification's heuristic for choosing
// a row's filter (smallest wins), as libpng's adaptive choice.
std::uint64_t filter_cost(const std::uint8_t* filtered, std::size_t size) {
    std::uint64_t sum = 0;
    for (std::size_t x = 0; x < size; ++x) sum += static_cast<std::uint64_t>(std::abs(static_cast<std::int8_t>(filtered[x])));
    return sum;
}

struct CompressorFree {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// libdeflate's level for ours: the same number, except that our fastest, 1, is its 2. Its level 1
// (another match finder) was the slowest of 1–4 on rendered frames with flat areas, which the
// sub filter turns into long runs of zeros (120 animated 512² spheres, best of 5: 2.34 against
// 1.33 ms a frame, files the same size), and only 15 % faster on textured 256² goldens.
int libdeflate_level(int level) { return level == 1 ? 2 : level; }

// One compressor per thread and level, kept: allocating one costs more than a small frame's
// compression (its hash tables are hundreds of KiB, and fresh pages fault in).
libdeflate_compressor* compressor_for(int level) {
    thread_local std::unique_ptr<libdeflate_compressor, CompressorFree> compressor;
    thread_local int compressor_level = -1;
    if (!compressor || compressor_level != level) {
        compressor.reset(libdeflate_alloc_compressor(level));
        compressor_level = compressor ? level : -1;
    }
    return compressor.get();
}

// Compressed into per-thread scratch, then copied: the file is a few per cent of the bound,
// and a fresh bound-sized buffer per frame would be mapped and faulted in every time.
// Not zero-filled (a vector would be): only the pages written count against RSS.
thread_local std::unique_ptr<std::uint8_t[]> t_compressed;
thread_local std::size_t t_compressed_capacity = 0;
thread_local std::vector<std::uint8_t> t_filtered;  // the libdeflate path's filtered rows

std::uint8_t* compressed_scratch(std::size_t bound) {
    if (t_compressed_capacity < bound) {
        t_compressed.reset(new std::uint8_t[bound]);
        t_compressed_capacity = bound;
    }
    return t_compressed.get();
}

void release_huge_scratch() {  // a rare huge image's scratch is not kept
    const std::size_t k_kept_scratch = std::size_t{64} << 20;
    if (t_compressed_capacity > k_kept_scratch) t_compressed.reset(), t_compressed_capacity = 0;
    if (t_filtered.capacity() > k_kept_scratch) std::vector<std::uint8_t>().swap(t_filtered);
}

constexpr std::size_t k_max_chunk = 0x7FFFFFFF;  // a PNG chunk's length is 31 bits
Diagnostic too_large() { return Diagnostic::error("cannot encode PNG: image too large for one IDAT chunk"); }

struct Stream {
    const std::uint8_t* data;
    std::size_t size;
};

// Levels 0..9: the filtered rows, each behind its filter byte, then one libdeflate call. None at
// level 0 (stored as is), sub alone at level 1 (2.2–2.8 ms against 3.4–17 ms for the adaptive
// choice on two 256² goldens, for files 4–5 % larger), and the adaptive choice among all five
// above it (whoever asks for a higher level wants size).
Expected<Stream> zlib_stream(const std::uint8_t* pixels, std::size_t stride, std::size_t height, std::size_t bpp,
                             int level) {
    t_filtered.resize((stride + 1) * height);
    std::vector<std::uint8_t> candidate(level >= 2 ? stride : 0);
    for (std::size_t y = 0; y < height; ++y) {
        const std::uint8_t* row = pixels + stride * y;
        const std::uint8_t* above = y ? row - stride : nullptr;
        std::uint8_t* out = t_filtered.data() + (stride + 1) * y;
        if (level < 2) {
            const Filter filter = level == 0 ? k_none : k_sub;
            out[0] = filter;
            filter_row(filter, row, above, stride, bpp, out + 1);
            continue;
        }
        std::uint64_t best = UINT64_MAX;
        for (Filter filter : {k_none, k_sub, k_up, k_average, k_paeth}) {
            filter_row(filter, row, above, stride, bpp, candidate.data());
            if (const std::uint64_t cost = filter_cost(candidate.data(), stride); cost < best) {
                best = cost;
                out[0] = filter;
                std::memcpy(out + 1, candidate.data(), stride);
            }
        }
    }
    libdeflate_compressor* compressor = compressor_for(libdeflate_level(level));
    if (!compressor) return Diagnostic::error("cannot encode PNG: out of memory");
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor, t_filtered.size());
    if (bound > k_max_chunk) return too_large();
    std::uint8_t* compressed = compressed_scratch(bound);
    const std::size_t size = libdeflate_zlib_compress(compressor, t_filtered.data(), t_filtered.size(), compressed, bound);
    if (size == 0) return Diagnostic::error("cannot encode PNG: compression failed");
    return Stream{compressed, size};
}

// k_png_fast: the sub filter on every row, each row filtered into a small buffer just before
// fast_deflate reads it (no filtered image is written: that pass was a fifth of the time).
Expected<Stream> fast_zlib_stream(const std::uint8_t* pixels, std::size_t stride, std::size_t height,
                                  std::size_t bpp) {
    struct Rows {
        const std::uint8_t* pixels;
        std::size_t stride, bpp;
    } rows{pixels, stride, bpp};
    RowSource source;
    source.context = &rows;
    source.row = [](const void* context, std::size_t y, std::uint8_t* scratch) -> const std::uint8_t* {
        const auto& r = *static_cast<const Rows*>(context);
        scratch[0] = k_sub;
        filter_row(k_sub, r.pixels + r.stride * y, nullptr, r.stride, r.bpp, scratch + 1);
        return scratch;
    };
    source.row_size = stride + 1;
    source.size = (stride + 1) * height;
    if (fast_zlib_bound(source.size) > k_max_chunk) return too_large();
    std::uint8_t* compressed = compressed_scratch(fast_zlib_bound(source.size));
    return Stream{compressed, fast_zlib_compress(source, compressed)};
}

}  // namespace

Expected<std::vector<std::uint8_t>> encode_png(const Image& image, int compression_level) {
    if (image.empty() || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != image.byte_size())
        return Diagnostic::error("cannot encode PNG: invalid image");
    const bool fast = compression_level == k_png_fast;
    if (!fast && (compression_level < 0 || compression_level > 9))
        return Diagnostic::error("cannot encode PNG: compression level " +
                                 std::to_string(compression_level) + " is not fast or 0..9");
    std::vector<std::uint8_t> converted;
    if (image.type == PixelType::f32) converted = to_srgb8(image);
    const std::uint8_t* pixels = converted.empty() ? image.pixels.data() : converted.data();
    const std::size_t bpp = static_cast<std::size_t>(image.channels);
    const std::size_t stride = static_cast<std::size_t>(image.width) * bpp;
    const auto height = static_cast<std::size_t>(image.height);

    auto stream = fast ? fast_zlib_stream(pixels, stride, height, bpp)
                       : zlib_stream(pixels, stride, height, bpp, compression_level);
    if (!stream) return stream.error();
    const auto [compressed, compressed_size] = *stream;

    std::vector<std::uint8_t> out;
    out.reserve(160 + compressed_size);
    static constexpr std::uint8_t k_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    out.insert(out.end(), k_signature, k_signature + 8);
    static constexpr std::uint8_t k_color_type[5] = {0, 0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
    std::vector<std::uint8_t> header;
    put_u32(header, static_cast<std::uint32_t>(image.width));
    put_u32(header, static_cast<std::uint32_t>(image.height));
    header.insert(header.end(), {8, k_color_type[image.channels], 0, 0, 0});  // 8 bits, deflate, no interlace
    put_chunk(out, "IHDR", header.data(), header.size());
    const bool linear = image.type == PixelType::u8 && image.encoding == ColorEncoding::linear;
    if (linear) {
        put_chunk(out, "gAMA", {100000});  // gamma 1.0
    } else {
        // What libpng's png_set_sRGB_gAMA_and_cHRM writes, for readers that ignore sRGB.
        put_chunk(out, "gAMA", {45455});
        const std::uint8_t perceptual = 0;
        put_chunk(out, "sRGB", &perceptual, 1);
        put_chunk(out, "cHRM", {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000});
    }
    put_chunk(out, "IDAT", compressed, compressed_size);
    put_chunk(out, "IEND", nullptr, 0);
    release_huge_scratch();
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

// libpng allocates and clears the length a text chunk claims before it reads a byte of it: a
// 272-byte file claiming a 2 GB tEXt chunk cost 2 GB and 5 s to refuse (found by fuzz_image),
// and png_set_chunk_malloc_max does not bound it in Debian's 1.6.39. So every chunk's length
// is checked here against what the file has left; only the 8-byte chunk headers are read.
// An empty string when every chunk fits.
std::string check_chunk_lengths(std::FILE* fp) {
    if (std::fseek(fp, 0, SEEK_END) != 0) return "cannot read the file";
    const long size = std::ftell(fp);
    if (size < 0) return "cannot read the file";
    const auto file_size = static_cast<std::uint64_t>(size);
    std::uint64_t offset = 8;  // past the signature
    while (offset + 8 <= file_size) {
        unsigned char head[8];
        if (std::fseek(fp, static_cast<long>(offset), SEEK_SET) != 0 || std::fread(head, 1, 8, fp) != 8)
            return "cannot read the file";
        const std::uint64_t length = png_get_uint_32(head);
        const std::uint64_t left = file_size - offset - 8;  // the chunk's data and its 4-byte CRC
        std::string type(reinterpret_cast<const char*>(head + 4), 4);
        for (char& c : type)
            if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
        if (length + 4 > left)
            return "truncated file: chunk " + type + " at byte " + std::to_string(offset) + " claims " +
                   std::to_string(length) + " bytes, and the file has " + std::to_string(left) + " left";
        if (type == "IEND") break;
        offset += 12 + length;
    }
    std::rewind(fp);
    return {};
}

}  // namespace

Expected<Image> decode_png(const std::filesystem::path& file, const ImageLimits& limits,
                           std::optional<ColorEncoding> encoding) {
    auto fail = [](const std::string& message) {
        return Diagnostic::error("corrupt or unsupported image: " + message);
    };
    std::unique_ptr<std::FILE, FileCloser> fp(std::fopen(file.c_str(), "rb"));
    if (!fp) return Diagnostic::error("cannot open image: cannot read the file");
    if (const std::string problem = check_chunk_lengths(fp.get()); !problem.empty()) return fail(problem);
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
