// `--out -`: frames as one byte stream on stdout, for `| ffmpeg …` and other programs. Every
// frame of every technique replayed, in order (techniques in the workspace's order, frames
// ascending), all of the same size:
//
//   y4m  YUV4MPEG2 (what ffmpeg, x264 and mpv read from a pipe without flags): one header line
//        "YUV4MPEG2 W<w> H<h> F<num>:<den> Ip A1:1 C444\n", then per frame "FRAME\n" and three
//        full-size planes Y, Cb, Cr of w·h bytes each: BT.601, limited range (Y 16..235, C 16..240),
//        from the sRGB-encoded pixels. Alpha is dropped.
//   raw  w·h·4 bytes a frame, no header and nothing between frames: rows top to bottom, each pixel
//        R, G, B, A as 8-bit sRGB-encoded values (A = 255 unless [replay] alpha = true). Size and
//        rate are the replay's: `ffmpeg -f rawvideo -pix_fmt rgba -s WxH -r FPS -i -`.
//   png  one complete PNG file after another (what `ffmpeg -f png_pipe -i -` reads); each is
//        what replay would have written to frame_NNNN.png.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"
#include "video/frame_output.h"

namespace tamarin {

// An 8-bit sRGB copy with `channels` (3 or 4) channels: f32 linear is encoded as PNG output does,
// a missing alpha is 255, a dropped one is gone.
Image to_srgb8(const Image& image, int channels);

// The stream's bytes: the header (Y4M only; empty otherwise) and one frame's.
std::vector<std::uint8_t> stream_header(StreamFormat format, int width, int height, FrameRate rate);
Expected<std::vector<std::uint8_t>> stream_frame(StreamFormat format, const Image& image, int png_compression);

// BT.601 limited-range YUV of one sRGB pixel, and back (the inverse, clamped): what the y4m
// stream holds, for its readers in the tests.
void rgb_to_ycbcr(const std::uint8_t rgb[3], std::uint8_t ycbcr[3]);
void ycbcr_to_rgb(const std::uint8_t ycbcr[3], std::uint8_t rgb[3]);

// Makes stdout the stream's alone: returns a new descriptor for what stdout was, and points
// descriptor 1 at stderr so that whatever else prints to stdout from here on (paths, summaries,
// a plugin's printf) goes to stderr. Refuses a terminal (binary frames would garble it).
Expected<int> take_stdout_for_stream();

// Writes all of `bytes` to `fd`; errors say what the reader did ("stdout closed by the reader").
Status write_all(int fd, const std::vector<std::uint8_t>& bytes);

}  // namespace tamarin
