// Inside tamarin_video_ffmpeg.so: reading a video back into 8-bit RGB(A) frames, with the same
// libraries and colour conversion the encoder used (the tests compare these with the PNGs).
#include <system_error>

#include "video/ffmpeg_common.h"
#include "video/video_module.h"

namespace tamarin::detail {

namespace fs = std::filesystem;

namespace {

// Only the demuxers of the containers the encoder writes: none of them opens another file
// (no HLS playlists, concat lists or image sequences).
constexpr const char* k_format_whitelist = "mov,mp4,m4a,3gp,3g2,mj2,matroska,webm,gif,apng";
constexpr int k_max_side = 16384;

struct InputClose {
    void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};

}  // namespace

Expected<DecodedVideo> ffmpeg_decode(const fs::path& file, int max_frames) {
    const std::string name = file.string();
    auto fail = [&](const std::string& what, int code) {
        return Diagnostic::error(name, 0, 0, what + ": " + av_error_text(code));
    };
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return Diagnostic::error(name, 0, 0, "not a regular file");

    AVDictionary* options = nullptr;
    av_dict_set(&options, "protocol_whitelist", k_protocol_whitelist, 0);
    av_dict_set(&options, "format_whitelist", k_format_whitelist, 0);
    AVFormatContext* raw = nullptr;
    const std::string url = file_url(file);
    const int opened = avformat_open_input(&raw, url.c_str(), nullptr, &options);
    av_dict_free(&options);
    if (opened < 0) return fail("cannot open as a video", opened);
    std::unique_ptr<AVFormatContext, InputClose> input(raw);
    if (const int r = avformat_find_stream_info(input.get(), nullptr); r < 0) return fail("cannot read the streams", r);
    const AVCodec* codec = nullptr;
    const int stream_index = av_find_best_stream(input.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
    if (stream_index < 0 || !codec) return fail("no video stream the installed libavcodec decodes", stream_index);
    AVStream* stream = input->streams[stream_index];

    CodecContextPtr decoder(avcodec_alloc_context3(codec));
    if (!decoder) return fail("out of memory", AVERROR(ENOMEM));
    if (const int r = avcodec_parameters_to_context(decoder.get(), stream->codecpar); r < 0)
        return fail("cannot read the stream's parameters", r);
    if (const int r = avcodec_open2(decoder.get(), codec, nullptr); r < 0) return fail("cannot open the decoder", r);

    DecodedVideo video;
    video.codec = codec->name;
    const AVRational rate = stream->avg_frame_rate.num > 0 ? stream->avg_frame_rate : stream->r_frame_rate;
    video.rate = {rate.num, rate.den > 0 ? rate.den : 1};
    FramePtr frame(av_frame_alloc());
    PacketPtr packet(av_packet_alloc());
    if (!frame || !packet) return fail("out of memory", AVERROR(ENOMEM));
    SwsPtr sws;
    AVPixelFormat sws_source = AV_PIX_FMT_NONE;
    std::optional<Diagnostic> error;

    auto take_frames = [&]() -> bool {
        for (;;) {
            const int r = avcodec_receive_frame(decoder.get(), frame.get());
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return true;
            if (r < 0) {
                error = fail("cannot decode", r);
                return false;
            }
            const auto format = static_cast<AVPixelFormat>(frame->format);
            const AVPixFmtDescriptor* desc = av_pix_fmt_desc_get(format);
            if (!desc || frame->width <= 0 || frame->height <= 0 || frame->width > k_max_side ||
                frame->height > k_max_side) {
                error = Diagnostic::error(name, 0, 0, "a frame of unsupported size or format");
                return false;
            }
            if (video.pixel_format.empty()) video.pixel_format = desc->name;
            // Alpha exactly when coded, except GIF's: its decoder gives BGRA (a palette has a
            // transparent entry), and an alpha that is opaque everywhere is dropped below.
            const bool palette = (desc->flags & AV_PIX_FMT_FLAG_PAL) || codec->id == AV_CODEC_ID_GIF;
            const bool alpha = desc->flags & AV_PIX_FMT_FLAG_ALPHA;
            Image image = make_image(frame->width, frame->height, alpha ? 4 : 3, PixelType::u8, ColorEncoding::srgb);
            const AVPixelFormat target = alpha ? AV_PIX_FMT_RGBA : AV_PIX_FMT_RGB24;
            if (!sws || format != sws_source) {
                const bool rgb = (desc->flags & AV_PIX_FMT_FLAG_RGB) || format == AV_PIX_FMT_PAL8;
                const int flags = rgb ? SWS_POINT | SWS_BITEXACT : SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT;
                sws.reset(sws_getContext(frame->width, frame->height, format, frame->width, frame->height, target,
                                         flags, nullptr, nullptr, nullptr));
                if (!sws) {
                    error = Diagnostic::error(name, 0, 0, std::string("libswscale cannot convert ") + desc->name);
                    return false;
                }
                if (!rgb) set_bt601(sws.get(), false, frame->color_range == AVCOL_RANGE_JPEG);
                sws_source = format;
            }
            std::uint8_t* planes[1] = {image.pixels.data()};
            const int strides[1] = {image.width * image.channels};
            sws_scale(sws.get(), frame->data, frame->linesize, 0, frame->height, planes, strides);
            av_frame_unref(frame.get());
            if (palette && alpha) {
                bool opaque = true;
                for (std::size_t i = 3; i < image.pixels.size() && opaque; i += 4) opaque = image.pixels[i] == 255;
                if (opaque) {
                    Image rgb = make_image(image.width, image.height, 3, PixelType::u8, ColorEncoding::srgb);
                    for (std::size_t p = 0, n = std::size_t(image.width) * image.height; p < n; ++p)
                        for (int c = 0; c < 3; ++c) rgb.pixels[p * 3 + c] = image.pixels[p * 4 + c];
                    image = std::move(rgb);
                }
            }
            if (static_cast<int>(video.frames.size()) < max_frames) video.frames.push_back(std::move(image));
        }
    };

    while (!error) {
        const int r = av_read_frame(input.get(), packet.get());
        if (r == AVERROR_EOF) break;
        if (r < 0) return fail("cannot read", r);
        if (packet->stream_index == stream_index) {
            const int sent = avcodec_send_packet(decoder.get(), packet.get());
            av_packet_unref(packet.get());
            if (sent < 0) return fail("cannot decode", sent);
            if (!take_frames()) break;
        } else {
            av_packet_unref(packet.get());
        }
    }
    if (!error && avcodec_send_packet(decoder.get(), nullptr) >= 0) take_frames();
    if (error) return *error;
    return video;
}

}  // namespace tamarin::detail
