// PNG and JPEG without OpenImageIO (inside image/ only): the encoder every PNG output goes
// through (the PNG container written here around one libdeflate stream), and the decoders for
// PNG and JPEG textures and golden images (libpng and libjpeg).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"

namespace tamarin::detail {

// The whole file in memory: IHDR, sRGB (gAMA 1.0 for linear 8-bit images), IDAT, IEND, and no
// time or text chunks, so the same image and level always give the same bytes. u8 images of 1 to
// 4 channels are written as they are (grey, grey+alpha, RGB, RGBA, straight alpha); f32 images
// are encoded to 8-bit sRGB first (alpha clamped, not encoded).
// `compression_level` k_png_fast (replay's default) or 0..9, fastest to smallest as zlib's.
// k_png_fast: the sub filter and fast_deflate.h's run-length + Huffman stream, several times
// faster than level 1 for files a little larger. 0 stores unfiltered (libdeflate level 0), 1 is
// the fastest LZ77 (sub filter, libdeflate level 2), 2..9 choose each row's filter adaptively
// and are libdeflate's levels 2..9 (its 10–12, far slower for a few per cent, are not offered).
Expected<std::vector<std::uint8_t>> encode_png(const Image& image, int compression_level);

// What a file's first bytes say it is; `unknown` goes to OpenImageIO.
enum class FileSignature { png, jpeg, unknown };
FileSignature file_signature(const std::filesystem::path& file);

// PNG and JPEG decoding with load_image's rules (image.h): 8-bit stays u8 (linear when a PNG's
// gAMA says 1.0), 16-bit becomes f32 linear, palettes and tRNS become RGB(A), limits are checked
// before any pixel is read, and a corrupt or truncated file is an error whose message starts
// "corrupt or unsupported image: ". Errors carry no file name; load_image adds it.
// `encoding`, when given, overrides what the file says about its integer data (load_image).
Expected<Image> decode_png(const std::filesystem::path& file, const ImageLimits& limits,
                           std::optional<ColorEncoding> encoding = std::nullopt);
Expected<Image> decode_jpeg(const std::filesystem::path& file, const ImageLimits& limits);

// The limit checks shared by every decoder; an empty string when the size is within them.
std::string check_limits(std::int64_t width, std::int64_t height, const ImageLimits& limits);

}  // namespace tamarin::detail
