#include "video/video_recorder.h"

#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "video/frame_stream.h"

namespace tamarin {

VideoRecorder::VideoRecorder(RecordingOptions options, int width, int height, double start_time)
    : m_options(std::move(options)), m_width(width), m_height(height), m_start(start_time) {
    if (m_options.seconds > 0)
        m_target_frames = std::llround(m_options.seconds * m_options.rate.numerator / m_options.rate.denominator);
    m_write = [this](const Image& image) -> Status {
        if (image.type == PixelType::u8 && image.channels == 3) return m_encoder->write(image);
        return m_encoder->write(to_srgb8(image, 3));
    };
}

VideoRecorder::~VideoRecorder() { (void)m_queue.drain(); }

Expected<std::unique_ptr<VideoRecorder>> VideoRecorder::start(const RecordingOptions& options, int width, int height,
                                                             double start_time) {
    width -= width % 2;
    height -= height % 2;
    if (width < 2 || height < 2)
        return Diagnostic::error(options.file.string(), 0, 0, "the viewport is too small to record");
    VideoSettings settings;
    settings.file = options.file;
    settings.width = width;
    settings.height = height;
    settings.rate = options.rate;
    const auto folder = options.file.parent_path();
    if (auto checked = check_video_settings(settings); !checked) return checked.error();
    remove_stale_temporaries(folder.empty() ? std::filesystem::path(".") : folder);
    auto encoder = open_video_encoder(settings);
    if (!encoder) return encoder.error();
    std::unique_ptr<VideoRecorder> recorder(new VideoRecorder(options, width, height, start_time));
    recorder->m_encoder = std::move(*encoder);
    return recorder;
}

Status VideoRecorder::add(std::shared_ptr<const Image> frame) {
    if (!frame || frame->width != m_width || frame->height != m_height)
        return Diagnostic::error(m_options.file.string(), 0, 0, "a recorded frame has the wrong size");
    if (auto queued = m_queue.push(std::move(frame), &m_write); !queued) return queued;
    ++m_frames;
    return ok_status();
}

Expected<std::int64_t> VideoRecorder::finish() {
    Status finished = m_queue.run_drained([&] { return m_encoder->finish(); });
    if (!finished) return finished.error();
    return m_frames;
}

std::string VideoRecorder::progress() const {
    char text[300];
    const double seconds = static_cast<double>(m_frames) * m_options.rate.seconds_per_frame();
    if (m_target_frames > 0)
        std::snprintf(text, sizeof text, "recording %s: %lld frames, %.2f s of %.2f s",
                      m_options.file.filename().string().c_str(), static_cast<long long>(m_frames), seconds,
                      m_options.seconds);
    else
        std::snprintf(text, sizeof text, "recording %s: %lld frames, %.2f s (V stops)",
                      m_options.file.filename().string().c_str(), static_cast<long long>(m_frames), seconds);
    return text;
}

}  // namespace tamarin
