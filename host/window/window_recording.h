// The window's recording (`tamarin run`, key V or the panel's record button): while it runs,
// every loop of the window renders the next frame at its own time, start + n / rate on the
// playback clock (held there, so the viewport shows what is recorded), into a target of its
// own at the viewport's size, and queues it for the encoder (video/video_recorder.h). However
// slow the machine, no frame is dropped: the clock waits for the recording, not the reverse.
// It stops at V again, after --record-seconds, or when the window closes, and the file is
// finished and renamed into place; the clock then runs on from the recorded time.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "render/frame_target.h"
#include "render/technique_renderer.h"
#include "video/video_recorder.h"
#include "window/playback_clock.h"

namespace tamarin {

class WindowRecording {
public:
    explicit WindowRecording(RecordingOptions options) : m_options(std::move(options)) {}
    ~WindowRecording() { stop(); }

    bool active() const { return m_recorder != nullptr; }
    // Starts (at the viewport's size, from the clock's time) or stops.
    void toggle(PlaybackClock& clock, double wall_seconds, int viewport_width, int viewport_height);
    // While active: renders and queues the next frame of `technique`, then holds the clock at
    // the next frame's time. Stops by itself once the fixed duration is recorded.
    void record_frame(TechniqueRenderer& technique, PlaybackClock& clock, double wall_seconds);
    // Finishes the file; the clock runs on (when it ran before) from where the recording ended.
    void stop(PlaybackClock* clock = nullptr, double wall_seconds = 0.0);
    // For the status line: the progress, else how the last recording ended ("" before any).
    const std::string& status() const { return m_status; }

private:
    RecordingOptions m_options;
    std::unique_ptr<VideoRecorder> m_recorder;
    std::optional<FrameTarget> m_target;
    bool m_clock_was_running = false;
    std::string m_status;
};

}  // namespace tamarin
