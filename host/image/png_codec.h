// PNG through libpng directly (inside image/ only): the encoder every PNG output goes through.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace tamarin::detail {

// The whole file in memory: IHDR, sRGB (gAMA 1.0 for linear 8-bit images), IDAT, IEND, and no
// time or text chunks, so the same image and level always give the same bytes. u8 images of 1 to
// 4 channels are written as they are (grey, grey+alpha, RGB, RGBA, straight alpha); f32 images
// are encoded to 8-bit sRGB first (alpha clamped, not encoded).
// `compression_level` is zlib's, 0..9: 0 stores, 1 (replay's default) is the fastest that
// compresses, 9 the smallest. At level 6, as before, deflate was 84 % of a replay's CPU, for
// files a quarter smaller (120 animated 512² frames: 3.3 MB against 4.3 MB at level 1).
Expected<std::vector<std::uint8_t>> encode_png(const Image& image, int compression_level);

}  // namespace tamarin::detail
