// The one symbol tamarin_video_ffmpeg.so exports (everything else is hidden).
#include "video/ffmpeg_common.h"
#include "video/video_module.h"

extern "C" __attribute__((visibility("default"))) const tamarin::detail::VideoApi* tamarin_video_ffmpeg_api() {
    using namespace tamarin::detail;
    // FFmpeg's own log (x264's settings, libvpx's version) is not Tamarin's to print; its
    // errors come back as return codes, which the messages here explain.
    av_log_set_level(AV_LOG_ERROR);
    static const VideoApi api = {
        .struct_size = sizeof(VideoApi),
        .image_size = sizeof(tamarin::Image),
        .settings_size = sizeof(tamarin::VideoSettings),
        .diagnostic_size = sizeof(tamarin::Diagnostic),
        .check_settings = ffmpeg_check_settings,
        .open_encoder = ffmpeg_open_encoder,
        .decode = ffmpeg_decode,
    };
    return &api;
}
