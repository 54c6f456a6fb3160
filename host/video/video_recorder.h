// VideoRecorder: the window's recording (tamarin run, key V): frames at a fixed rate taken from
// the playback clock, frame n at start + n / rate whatever the wall clock did, so a slow machine
// records slower than real time but drops nothing. The window renders each frame at
// next_time() and hands it to add(); conversion and encoding run on the recorder's own thread.
// The file appears under its name only when finish() completes (video_file.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "video/frame_queue.h"
#include "video/video_file.h"

namespace tamarin {

struct RecordingOptions {
    std::filesystem::path file;  // .mp4, .webm, .mkv, .gif, .png
    FrameRate rate{30, 1};
    double seconds = 0.0;        // > 0: stops by itself after rate × seconds frames
};

class VideoRecorder {
public:
    // Checks everything (container, codec, size, folder) and opens the file; sides are rounded
    // down to even numbers so that every codec takes them.
    static Expected<std::unique_ptr<VideoRecorder>> start(const RecordingOptions& options, int width, int height,
                                                         double start_time);
    ~VideoRecorder();  // an unfinished recording is discarded (its temporary removed)
    VideoRecorder(const VideoRecorder&) = delete;
    VideoRecorder& operator=(const VideoRecorder&) = delete;

    int width() const { return m_width; }
    int height() const { return m_height; }
    double next_time() const { return m_start + static_cast<double>(m_frames) * m_options.rate.seconds_per_frame(); }
    double delta() const { return m_options.rate.seconds_per_frame(); }
    std::int64_t frames() const { return m_frames; }
    // The fixed duration (RecordingOptions::seconds) is recorded.
    bool complete() const { return m_target_frames > 0 && m_frames >= m_target_frames; }

    // Queues the frame rendered at next_time() (8-bit, width() × height()); errors surface here.
    Status add(std::shared_ptr<const Image> frame);
    // Drains the encoder, writes and renames the file; the frame count.
    Expected<std::int64_t> finish();

    // For the status line: "recording clip.mp4: 45 frames, 1.50 s (of 3.00 s)".
    std::string progress() const;
    const std::filesystem::path& file() const { return m_options.file; }

private:
    VideoRecorder(RecordingOptions options, int width, int height, double start_time);

    RecordingOptions m_options;
    int m_width, m_height;
    double m_start;
    std::int64_t m_frames = 0;
    std::int64_t m_target_frames = 0;
    std::unique_ptr<VideoEncoder> m_encoder;
    OrderedQueue::Consumer m_write;
    OrderedQueue m_queue{4};  // last: its thread uses the members above
};

}  // namespace tamarin
