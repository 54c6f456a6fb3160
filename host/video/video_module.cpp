// Finding and loading tamarin_video_ffmpeg.so, and the public functions that forward to it.
#include "video/video_module.h"

#include "core/host_module.h"

namespace tamarin::detail {

// Never closed (open_host_module): libavcodec's encoders keep thread pools and statics.
Expected<const VideoApi*> video_api() {
    return host_module_api<VideoApi>(
        {k_video_module_name, TAMARIN_VIDEO_MODULE_INSTALL_DIR, TAMARIN_VIDEO_MODULE_BUILD_DIR,
         "writes and reads video files through FFmpeg's libraries"},
        k_video_module_entry,
        [](const VideoApi& api) {
            return api.struct_size == sizeof(VideoApi) &&
                   api.image_size == sizeof(Image) &&
                   api.settings_size == sizeof(VideoSettings) &&
                   api.diagnostic_size == sizeof(Diagnostic);
        });
}

}  // namespace tamarin::detail

namespace tamarin {

namespace {

Diagnostic about(const std::filesystem::path& file, Diagnostic error) {
    if (error.file.empty()) error.file = file.string();
    return error;
}

}  // namespace

Status check_video_settings(const VideoSettings& settings) {
    auto api = detail::video_api();
    if (!api) return about(settings.file, api.error());
    return (*api)->check_settings(settings);
}

Expected<std::unique_ptr<VideoEncoder>> open_video_encoder(const VideoSettings& settings) {
    auto api = detail::video_api();
    if (!api) return about(settings.file, api.error());
    return (*api)->open_encoder(settings);
}

Expected<DecodedVideo> decode_video(const std::filesystem::path& file, int max_frames) {
    auto api = detail::video_api();
    if (!api) return about(file, api.error());
    return (*api)->decode(file, max_frames);
}

}  // namespace tamarin
