#include "window/window_recording.h"

#include <cstdio>

#include "live/session.h"

namespace tamarin {

void WindowRecording::toggle(PlaybackClock& clock, double wall_seconds, int viewport_width, int viewport_height) {
    if (active()) {
        stop(&clock, wall_seconds);
        return;
    }
    const double start = clock.time(wall_seconds);
    auto started = VideoRecorder::start(m_options, viewport_width, viewport_height, start);
    if (!started) {
        print_diagnostic(started.error());
        m_status = format_diagnostic(started.error());
        return;
    }
    m_recorder = std::move(*started);
    m_target.emplace(m_recorder->width(), m_recorder->height(), FramePrecision::srgb8);
    m_clock_was_running = !clock.paused();
    clock.pause(wall_seconds);
    clock.scrub(start, wall_seconds);
    m_status = m_recorder->progress();
    std::fprintf(stderr, "tamarin: recording %s at %d/%d fps, %dx%d, from %.3f s\n", m_options.file.string().c_str(),
                 m_options.rate.numerator, m_options.rate.denominator, m_recorder->width(), m_recorder->height(), start);
}

void WindowRecording::record_frame(TechniqueRenderer& technique, PlaybackClock& clock, double wall_seconds) {
    if (!active()) return;
    const double time = m_recorder->next_time();
    const auto index = static_cast<std::uint32_t>(m_recorder->frames());
    auto image = std::make_shared<Image>();
    Status rendered = technique.render({index, time, index == 0 ? 0.0 : m_recorder->delta()}, *m_target);
    if (rendered) m_target->read_into(*image);
    if (rendered) rendered = m_recorder->add(std::move(image));
    if (!rendered) {
        print_diagnostic(rendered.error());
        m_status = "recording stopped: " + format_diagnostic(rendered.error());
        m_recorder.reset();  // discarded: never a partial file under the name
        m_target.reset();
        if (m_clock_was_running) clock.resume(wall_seconds);
        return;
    }
    clock.scrub(m_recorder->next_time(), wall_seconds);
    m_status = m_recorder->progress();
    if (m_recorder->complete()) stop(&clock, wall_seconds);
}

void WindowRecording::stop(PlaybackClock* clock, double wall_seconds) {
    if (!active()) return;
    auto finished = m_recorder->finish();
    if (finished) {
        char text[300];
        std::snprintf(text, sizeof text, "recorded %lld frames (%.2f s) to %s", static_cast<long long>(*finished),
                      static_cast<double>(*finished) * m_options.rate.seconds_per_frame(),
                      m_options.file.string().c_str());
        m_status = text;
        std::fprintf(stderr, "tamarin: %s\n", text);
    } else {
        print_diagnostic(finished.error());
        m_status = "recording failed: " + format_diagnostic(finished.error());
    }
    m_recorder.reset();
    m_target.reset();
    if (clock && m_clock_was_running) clock->resume(wall_seconds);
}

}  // namespace tamarin
