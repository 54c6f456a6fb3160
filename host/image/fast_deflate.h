// A zlib stream written at memory speed for filtered PNG rows (inside image/ only): the only
// matches it looks for are runs of one repeated byte (distance 1), which is what a PNG filter
// makes of flat areas, and everything else is a literal. One dynamic Huffman block whose table
// is built from a sample of this input's own symbols (every 8th row), or stored blocks when
// those would be smaller (noise). The idea is the published one of the
// fast PNG encoders (fpng, fpnge, "QOI-speed" PNG); this is our own code.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tamarin::detail {

// The most bytes fast_zlib_compress writes for `size` bytes of input (12 bits a byte and the
// block header; the writer's 8 bytes of slack included).
std::size_t fast_zlib_bound(std::size_t size);

// Input given a row at a time, so that a PNG's rows are filtered into a small buffer the
// compressor reads while it is in cache, not into a whole filtered image first. `size` bytes in
// rows of `row_size` (the last one may be shorter); row(context, y, scratch) returns row y's
// bytes, written into `scratch` (row_size bytes) or found elsewhere. Rows may be asked for more
// than once and in any order.
struct RowSource {
    const void* context = nullptr;
    const std::uint8_t* (*row)(const void* context, std::size_t y, std::uint8_t* scratch) = nullptr;
    std::size_t row_size = 0;
    std::size_t size = 0;
};

// Writes the zlib stream (header, DEFLATE data, Adler-32) of the rows' bytes to `out`, which
// holds fast_zlib_bound(source.size) bytes, and returns its length. Same input, same bytes.
std::size_t fast_zlib_compress(const RowSource& source, std::uint8_t* out);

// The same for bytes in memory. Any size works, including 0.
std::size_t fast_zlib_compress(const std::uint8_t* data, std::size_t size, std::uint8_t* out);

}  // namespace tamarin::detail
