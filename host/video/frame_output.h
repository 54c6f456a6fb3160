// Where replay's frames go and which frames those are, as the command line says: numbered image
// files (the default), one video per technique (--video), or one stream on stdout (--out -);
// the rate (--fps), and a frame or time range (--range).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/expected.h"
#include "video/video_file.h"

namespace tamarin {

// The layouts of `--out -`, in frame_stream.h.
enum class StreamFormat { y4m, raw, png };

struct FrameOutputOptions {
    std::optional<std::filesystem::path> video;  // --video FILE
    StreamFormat stream = StreamFormat::y4m;     // --stream, with --out -
    std::string codec;                           // --codec
    std::optional<double> fps;                   // --fps (else 1 / [replay] time_step)
    int quality = 75;                            // --quality 1..100
    bool lossless = false;                       // --lossless
    std::string range;                           // --range "A..B", frames or seconds ("1.5s..3s")
};

// `--out -`: the frames go to stdout.
inline bool is_stdout(const std::filesystem::path& out) { return out == "-"; }

// The frames one replay renders: numbers [first, end) at first·step, (first+1)·step …, and the rate
// a video or stream of them plays at.
struct FrameTimes {
    int first = 0;
    int end = 1;
    double step = 1.0 / 60.0;  // seconds between frames
    FrameRate rate;
    bool step_is_rate = false;  // --fps: times are frame × den / num, exactly where it can be
    int count() const { return end - first; }
    double time(int frame) const {
        return step_is_rate ? static_cast<double>(frame) * rate.denominator / rate.numerator : frame * step;
    }
};

// From the options and the workspace's [replay] frames and time_step; `frames` is --frames when
// given. A range past frame 100000, reversed or empty, or a rate outside (0, 1000] is an error.
Expected<FrameTimes> frame_times(const FrameOutputOptions& options, std::optional<int> frames, int workspace_frames,
                                 double workspace_time_step);

// `fps` as a fraction: whole rates over 1, 29.97 and the like as NTSC's /1001, others over 1000.
FrameRate rate_from_fps(double fps);

}  // namespace tamarin
