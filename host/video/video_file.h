// Video files: what a caller asks for (container by the file's extension, codec, rate, quality,
// lossless), the encoder that writes one, and the decoder the tests read them back with. Only
// video/ knows FFmpeg, and only its MODULE (tamarin_video_ffmpeg.so, video_module.h) includes it:
// these functions load the module on first use, so a command that writes no video never maps
// libavcodec and its ~100 dependencies.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "image/image.h"

namespace tamarin {

// A frame rate as a fraction (30000/1001 stays exact).
struct FrameRate {
    int numerator = 60;
    int denominator = 1;
    double seconds_per_frame() const { return static_cast<double>(denominator) / numerator; }
};

struct VideoSettings {
    std::filesystem::path file;  // .mp4, .webm, .mkv, .gif or .png (APNG); the container is by extension
    std::string codec;           // "" = the container's default (lossless: its lossless codec)
    int width = 0, height = 0;
    FrameRate rate;
    int quality = 75;            // 1..100, worst to best (the codec's CRF or equivalent)
    bool lossless = false;       // decodes to exactly the frames given (RGB kept, no 4:2:0)
    bool alpha = false;          // keep the frames' alpha where the codec can (FFV1, APNG)
};

// One open video: frames go in one at a time, in order, each as long as 1 / rate. Written to a
// hidden temporary beside `file` (core/atomic_file.h) and renamed over it only by finish(), so an
// interrupted recording leaves the previous file or none under that name, never a partial one.
// Destroying an unfinished encoder removes its temporary.
class VideoEncoder {
public:
    virtual ~VideoEncoder() = default;
    // An 8-bit image of settings' size, 3 or 4 channels, rows top to bottom.
    virtual Status write(const Image& frame) = 0;
    // Drains the codec, writes the trailer, closes and renames into place.
    virtual Status finish() = 0;
    virtual std::int64_t frames_written() const = 0;
};

// Everything that can be refused before a frame is rendered: an unknown container, a codec the
// installed libraries lack or that the container cannot hold (the message lists what is
// available), a size the codec refuses (odd sides for 4:2:0), --lossless where the container
// has no lossless codec, a folder that cannot be written. Opens nothing under `file` itself.
Status check_video_settings(const VideoSettings& settings);

// Opens the encoder and the temporary output. Errors name the file.
Expected<std::unique_ptr<VideoEncoder>> open_video_encoder(const VideoSettings& settings);

// A decoded video: its frames as 8-bit sRGB images (RGBA when the stream has alpha, else RGB).
struct DecodedVideo {
    std::string codec;        // "h264", "ffv1" …
    std::string pixel_format; // as coded, "yuv420p", "bgra" …
    FrameRate rate;
    std::vector<Image> frames;
};

// Reads a video this host could have written (the containers above, the local file only; no
// playlist or concat formats, no other protocol). At most `max_frames` frames are kept.
Expected<DecodedVideo> decode_video(const std::filesystem::path& file, int max_frames = 100000);

// The extensions --video accepts, for messages.
inline constexpr const char* k_video_extensions = ".mp4, .webm, .mkv, .gif, .png (animated)";

}  // namespace tamarin
