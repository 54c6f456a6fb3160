#include "app/frame_output_flags.h"

#include <map>

namespace tamarin {

void add_frame_output_options(CLI::App& replay, FrameOutputOptions& output) {
    auto* video = replay.add_option("--video", output.video,
                                    "Write each technique's frames as a video instead of images: .mp4 (H.264), .webm "
                                    "(VP9), .mkv (H.264; FFV1 with --lossless), .gif, .png (animated); with several "
                                    "techniques, FILE-<technique>.EXT each");
    replay.add_option("--stream", output.stream, "With --out -: the stream's layout, y4m (default), raw (RGBA) or png")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, StreamFormat>{{"y4m", StreamFormat::y4m}, {"raw", StreamFormat::raw},
                                                {"png", StreamFormat::png}},
            CLI::ignore_case)
            .description(""))
        ->type_name("y4m|raw|png");
    replay.add_option("--codec", output.codec, "With --video: an FFmpeg encoder by name (default: the container's)")
        ->needs(video);
    replay.add_option("--fps", output.fps,
                      "Frames per second: frame N is rendered at N/FPS seconds and videos play at this rate "
                      "(default 1 / [replay] time_step)")
        ->check(CLI::Range(0.001, 1000.0));
    replay.add_option("--quality", output.quality, "With --video: 1 (smallest) .. 100 (best), default 75")
        ->check(CLI::Range(1, 100))
        ->needs(video);
    replay.add_flag("--lossless", output.lossless,
                    "With --video: a codec that decodes to exactly the rendered pixels (FFV1 in .mkv, x264 RGB in "
                    ".mp4, VP9 lossless in .webm; .png always is)")
        ->needs(video);
    auto* range = replay.add_option("--range", output.range,
                                    "Only these frames: FIRST..END by number (\"30..90\") or time (\"0.5s..1.5s\"), "
                                    "END excluded");
    if (auto* frames = replay.get_option_no_throw("--frames")) range->excludes(frames);
}

void add_recording_options(CLI::App& run, RecordingOptions& recording) {
    run.add_option("--record", recording.file,
                   "Video the record key (V) writes: .mp4, .webm, .mkv, .gif, .png (default "
                   "<screenshots folder>/recording.mp4)");
    run.add_option("--record-fps", recording.rate.numerator, "Frames per second of a recording (default 30)")
        ->check(CLI::Range(1, 240));
    run.add_option("--record-seconds", recording.seconds,
                   "Stop a recording by itself after this many seconds of playback time (default: at V again)")
        ->check(CLI::Range(0.01, 86400.0));
}

}  // namespace tamarin
