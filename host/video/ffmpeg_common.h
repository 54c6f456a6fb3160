// Inside tamarin_video_ffmpeg.so only: the FFmpeg objects as move-only owners, and the few
// helpers the encoder and the decoder share.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <filesystem>
#include <memory>
#include <string>

#include "core/expected.h"

namespace tamarin::detail {

struct CodecContextFree { void operator()(AVCodecContext* c) const { avcodec_free_context(&c); } };
struct FrameFree { void operator()(AVFrame* f) const { av_frame_free(&f); } };
struct PacketFree { void operator()(AVPacket* p) const { av_packet_free(&p); } };
struct SwsFree { void operator()(SwsContext* s) const { sws_freeContext(s); } };
struct DictionaryFree { void operator()(AVDictionary* d) const { av_dict_free(&d); } };
using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextFree>;
using FramePtr = std::unique_ptr<AVFrame, FrameFree>;
using PacketPtr = std::unique_ptr<AVPacket, PacketFree>;
using SwsPtr = std::unique_ptr<SwsContext, SwsFree>;

// "Invalid argument" for AVERROR(EINVAL) …
inline std::string av_error_text(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

// The URL FFmpeg is given for a local file: "file:" so that a name with a colon is never read as
// another protocol; with k_protocol_whitelist FFmpeg opens nothing else.
inline std::string file_url(const std::filesystem::path& file) { return "file:" + file.string(); }
inline constexpr const char* k_protocol_whitelist = "file";

// libswscale's RGB <-> YUV: BT.601 coefficients, YUV in limited (MPEG) range, RGB full range, as
// the colour tags the encoder writes say, so any player converts back the same way.
inline void set_bt601(SwsContext* sws, bool rgb_to_yuv, bool yuv_full_range) {
    const int* coefficients = sws_getCoefficients(SWS_CS_ITU601);
    const int src_range = rgb_to_yuv ? 1 : (yuv_full_range ? 1 : 0);
    const int dst_range = rgb_to_yuv ? (yuv_full_range ? 1 : 0) : 1;
    sws_setColorspaceDetails(sws, coefficients, src_range, coefficients, dst_range, 0, 1 << 16, 1 << 16);
}

}  // namespace tamarin::detail
