#include "window/playback_clock.h"

#include <algorithm>

namespace tamarin {

void PlaybackClock::pause(double wall_seconds) {
    if (m_paused) return;
    m_frozen = time(wall_seconds);
    m_paused = true;
}

void PlaybackClock::resume(double wall_seconds) {
    if (!m_paused) return;
    m_offset = wall_seconds - m_frozen;
    m_paused = false;
}

void PlaybackClock::step(double wall_seconds) {
    pause(wall_seconds);
    m_frozen += k_step_seconds;
}

void PlaybackClock::scrub(double seconds, double wall_seconds) {
    seconds = std::max(0.0, seconds);
    if (m_paused) m_frozen = seconds;
    else m_offset = wall_seconds - seconds;
}

}  // namespace tamarin
