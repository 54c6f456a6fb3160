#include "video/frame_output.h"

#include <cmath>
#include <regex>
#include <utility>

namespace tamarin {

namespace {

constexpr int k_most_frames = 100000;

}  // namespace

FrameRate rate_from_fps(double fps) {
    // 29.97 and 59.94 are how NTSC's 30000/1001 and 60000/1001 are written (to 1e-4).
    for (auto [denominator, tolerance] : {std::pair{1, 1e-9}, std::pair{1001, 2e-4}, std::pair{1000, 1e-9}}) {
        const double numerator = std::round(fps * denominator);
        if (numerator >= 1 && std::abs(numerator / denominator - fps) <= tolerance * fps)
            return {static_cast<int>(numerator), denominator};
    }
    return {std::max(1, static_cast<int>(std::lround(fps * 1000))), 1000};
}

Expected<FrameTimes> frame_times(const FrameOutputOptions& options, std::optional<int> frames, int workspace_frames,
                                 double workspace_time_step) {
    FrameTimes times;
    const double fps = options.fps.value_or(workspace_time_step > 0 ? 1.0 / workspace_time_step : 60.0);
    if (!(fps > 0 && fps <= 1000))
        return Diagnostic::error("--fps: expected a rate in (0, 1000] frames per second, got " + std::to_string(fps));
    times.rate = rate_from_fps(fps);
    // Frame times follow the rate exactly (30000/1001 included), so a video plays at the speed
    // its frames were rendered for.
    times.step = options.fps ? times.rate.seconds_per_frame() : workspace_time_step;
    times.step_is_rate = options.fps.has_value();
    times.first = 0;
    times.end = frames.value_or(workspace_frames);
    if (options.range.empty()) return times;

    // "A..B": frame numbers, or seconds when both end in s; B is excluded.
    static const std::regex frames_re(R"(\s*(\d+)\s*\.\.\s*(\d+)\s*)");
    static const std::regex seconds_re(R"(\s*(\d+(?:\.\d*)?)s\s*\.\.\s*(\d+(?:\.\d*)?)s\s*)");
    std::smatch m;
    const std::string expected = "--range: expected FIRST..END in frames (\"30..90\") or seconds (\"0.5s..1.5s\"), "
                                 "END excluded, got '" + options.range + "'";
    double first = 0, end = 0;
    if (std::regex_match(options.range, m, frames_re)) {
        if (m[1].length() > 6 || m[2].length() > 6) return Diagnostic::error(expected);
        first = std::stod(m[1]);
        end = std::stod(m[2]);
    } else if (std::regex_match(options.range, m, seconds_re)) {
        if (m[1].length() > 12 || m[2].length() > 12) return Diagnostic::error(expected);
        // The frames whose time lies in [A, B): frame f shows f·step.
        const double epsilon = 1e-9;
        first = std::ceil(std::stod(m[1]) / times.step - epsilon);
        end = std::ceil(std::stod(m[2]) / times.step - epsilon);
    } else {
        return Diagnostic::error(expected);
    }
    if (end > k_most_frames)
        return Diagnostic::error("--range '" + options.range + "' ends past frame " + std::to_string(k_most_frames));
    if (end <= first)
        return Diagnostic::error("--range '" + options.range + "' holds no frame (END is excluded and must come after FIRST)");
    times.first = static_cast<int>(first);
    times.end = static_cast<int>(end);
    return times;
}

}  // namespace tamarin
