// The FFmpeg part of video/, built as its own MODULE library (tamarin_video_ffmpeg.so) and
// loaded with dlopen on first use (video_file.h's functions): libavcodec, libavformat and
// libswscale bring about a hundred shared libraries (x264, libvpx, dav1d …) that no command
// without --video or a recording should pay for at start-up.
//
// The module is built with the host, from the same sources and compiler, so the table passes
// C++ types; the sizes in it check that both sides agree.
#pragma once

#include <cstdint>

#include "video/video_file.h"

namespace tamarin::detail {

struct VideoApi {
    std::uint32_t struct_size;      // sizeof(VideoApi)
    std::uint32_t image_size;       // sizeof(Image)
    std::uint32_t settings_size;    // sizeof(VideoSettings)
    std::uint32_t diagnostic_size;  // sizeof(Diagnostic)
    Status (*check_settings)(const VideoSettings& settings);
    Expected<std::unique_ptr<VideoEncoder>> (*open_encoder)(const VideoSettings& settings);
    Expected<DecodedVideo> (*decode)(const std::filesystem::path& file, int max_frames);
};

// In the module (ffmpeg_encoder.cpp, ffmpeg_decoder.cpp).
Status ffmpeg_check_settings(const VideoSettings& settings);
Expected<std::unique_ptr<VideoEncoder>> ffmpeg_open_encoder(const VideoSettings& settings);
Expected<DecodedVideo> ffmpeg_decode(const std::filesystem::path& file, int max_frames);

// The module's file name, and the one symbol it exports.
inline constexpr const char* k_video_module_name = "tamarin_video_ffmpeg.so";
inline constexpr const char* k_video_module_entry = "tamarin_video_ffmpeg_api";

// Loads the module once (thread-safe), as oiio_api() does.
Expected<const VideoApi*> video_api();

}  // namespace tamarin::detail
