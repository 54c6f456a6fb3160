// The time the window's techniques see: the wall clock since start, which the artist can
// pause, step a frame at a time while paused, and scrub to any moment. No clock is read here:
// callers pass the wall-clock seconds, so tests drive it exactly.
#pragma once

namespace tamarin {

class PlaybackClock {
public:
    static constexpr double k_step_seconds = 1.0 / 60.0;

    double time(double wall_seconds) const { return m_paused ? m_frozen : wall_seconds - m_offset; }
    bool paused() const { return m_paused; }
    void pause(double wall_seconds);
    void resume(double wall_seconds);  // goes on from the paused moment, without a jump
    // Forward by one frame; pauses first when running.
    void step(double wall_seconds);
    // To `seconds` (≥ 0); running clocks go on from there.
    void scrub(double seconds, double wall_seconds);

private:
    bool m_paused = false;
    double m_frozen = 0.0;  // the time while paused
    double m_offset = 0.0;  // wall − time while running
};

}  // namespace tamarin
