// Inside tamarin_video_ffmpeg.so: writing a video through libavformat, libavcodec and
// libswscale.
//
//   Containers      the extensions --video accepts, their muxer and default codecs
//   Choosing        codec, pixel format, size and quality checks: every refusal before a frame
//   FfmpegEncoder   the open file: convert, encode, mux; finish() renames into place
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <system_error>

#include "core/atomic_file.h"
#include "video/ffmpeg_common.h"
#include "video/video_module.h"

namespace tamarin::detail {

namespace fs = std::filesystem;

namespace {

// ---- Containers ----------------------------------------------------------------------------

struct Container {
    const char* extension;
    const char* muxer;
    const char* codec;           // the default
    const char* lossless_codec;  // null: no lossless choice (GIF has 256 colours)
};

constexpr std::array k_containers = {
    Container{".mp4", "mp4", "libx264", "libx264rgb"},
    Container{".webm", "webm", "libvpx-vp9", "libvpx-vp9"},
    Container{".mkv", "matroska", "libx264", "ffv1"},
    Container{".gif", "gif", "gif", nullptr},
    Container{".png", "apng", "apng", "apng"},
};

// Codecs that keep every RGB value (in an RGB pixel format); how each is asked to.
enum class LosslessMode { inherent, qp_zero, vpx_lossless };
struct LosslessCodec {
    const char* name;
    LosslessMode mode;
};
constexpr std::array k_lossless_codecs = {
    LosslessCodec{"ffv1", LosslessMode::inherent},        LosslessCodec{"apng", LosslessMode::inherent},
    LosslessCodec{"png", LosslessMode::inherent},         LosslessCodec{"utvideo", LosslessMode::inherent},
    LosslessCodec{"huffyuv", LosslessMode::inherent},     LosslessCodec{"ffvhuff", LosslessMode::inherent},
    LosslessCodec{"qtrle", LosslessMode::inherent},       LosslessCodec{"libx264rgb", LosslessMode::qp_zero},
    LosslessCodec{"libvpx-vp9", LosslessMode::vpx_lossless},
};

std::optional<LosslessMode> lossless_mode(const AVCodec* codec) {
    for (const auto& c : k_lossless_codecs)
        if (std::string_view(codec->name) == c.name) return c.mode;
    return std::nullopt;
}

std::string lower_extension(const fs::path& file) {
    std::string extension = file.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

const Container* find_container(const fs::path& file) {
    const std::string extension = lower_extension(file);
    for (const auto& c : k_containers)
        if (extension == c.extension) return &c;
    return nullptr;
}

// The installed video encoders `format` can hold, for messages: "libx264, libx264rgb, mpeg4 …".
std::string encoders_for(const AVOutputFormat* format) {
    std::string names;
    void* opaque = nullptr;
    while (const AVCodec* codec = av_codec_iterate(&opaque)) {
        if (!av_codec_is_encoder(codec) || codec->type != AVMEDIA_TYPE_VIDEO) continue;
        if (avformat_query_codec(format, codec->id, FF_COMPLIANCE_NORMAL) != 1) continue;
        names += (names.empty() ? "" : ", ") + std::string(codec->name);
    }
    return names.empty() ? "none" : names;
}

std::string lossless_for(const AVOutputFormat* format) {
    std::string names;
    for (const auto& c : k_lossless_codecs) {
        const AVCodec* codec = avcodec_find_encoder_by_name(c.name);
        if (codec && avformat_query_codec(format, codec->id, FF_COMPLIANCE_NORMAL) == 1)
            names += (names.empty() ? "" : ", ") + std::string(c.name);
    }
    return names.empty() ? "none" : names;
}

// ---- Choosing ------------------------------------------------------------------------------

// Everything the settings resolve to, checked: the muxer, the codec and its pixel format.
struct Plan {
    const AVOutputFormat* format = nullptr;
    const AVCodec* codec = nullptr;
    AVPixelFormat pixel_format = AV_PIX_FMT_NONE;
    std::optional<LosslessMode> lossless;  // set when the settings ask for lossless
};

bool offers(const AVCodec* codec, AVPixelFormat wanted) {
    if (!codec->pix_fmts) return false;
    for (const AVPixelFormat* f = codec->pix_fmts; *f != AV_PIX_FMT_NONE; ++f)
        if (*f == wanted) return true;
    return false;
}

// Lossless: an RGB format, with alpha when asked (so every value survives); lossy: 4:2:0 where
// offered (what every player decodes), else the codec's first.
AVPixelFormat choose_pixel_format(const AVCodec* codec, bool lossless, bool alpha) {
    static constexpr AVPixelFormat rgb_alpha[] = {AV_PIX_FMT_RGBA, AV_PIX_FMT_BGRA, AV_PIX_FMT_ARGB, AV_PIX_FMT_ABGR,
                                                  AV_PIX_FMT_GBRAP};
    static constexpr AVPixelFormat rgb[] = {AV_PIX_FMT_RGB24, AV_PIX_FMT_BGR24, AV_PIX_FMT_BGR0, AV_PIX_FMT_RGB0,
                                            AV_PIX_FMT_0RGB, AV_PIX_FMT_0BGR, AV_PIX_FMT_GBRP};
    static constexpr AVPixelFormat lossy[] = {AV_PIX_FMT_YUV420P, AV_PIX_FMT_RGB8, AV_PIX_FMT_RGB24, AV_PIX_FMT_RGBA};
    static constexpr AVPixelFormat lossy_alpha[] = {AV_PIX_FMT_YUVA420P, AV_PIX_FMT_RGBA};
    auto first_offered = [&](auto& list) {
        for (AVPixelFormat f : list)
            if (offers(codec, f)) return f;
        return AV_PIX_FMT_NONE;
    };
    AVPixelFormat chosen = AV_PIX_FMT_NONE;
    if (lossless || lossless_mode(codec) == LosslessMode::inherent) {
        if (alpha) chosen = first_offered(rgb_alpha);
        if (chosen == AV_PIX_FMT_NONE) chosen = first_offered(rgb);
        if (chosen == AV_PIX_FMT_NONE && !lossless) chosen = first_offered(rgb_alpha);
        return chosen;
    }
    if (alpha) chosen = first_offered(lossy_alpha);
    if (chosen == AV_PIX_FMT_NONE) chosen = first_offered(lossy);
    if (chosen == AV_PIX_FMT_NONE && codec->pix_fmts) chosen = codec->pix_fmts[0];
    return chosen;
}

Expected<Plan> make_plan(const VideoSettings& settings) {
    const std::string file = settings.file.string();
    const Container* container = find_container(settings.file);
    if (!container)
        return Diagnostic::error(file, 0, 0,
                                 "unknown video container '" + settings.file.extension().string() +
                                     "': --video writes " + std::string(k_video_extensions));
    Plan plan;
    plan.format = av_guess_format(container->muxer, nullptr, nullptr);
    if (!plan.format)
        return Diagnostic::error(file, 0, 0, std::string("the installed libavformat has no '") + container->muxer +
                                                 "' muxer for " + container->extension);
    const char* codec_name = settings.codec.empty()
                                 ? (settings.lossless ? container->lossless_codec : container->codec)
                                 : settings.codec.c_str();
    if (!codec_name)
        return Diagnostic::error(file, 0, 0, std::string(container->extension) +
                                                 " has no lossless codec (GIF holds 256 colours); lossless "
                                                 "video is written as .mkv (FFV1), .mp4, .webm or .png");
    plan.codec = avcodec_find_encoder_by_name(codec_name);
    if (!plan.codec || plan.codec->type != AVMEDIA_TYPE_VIDEO)
        return Diagnostic::error(file, 0, 0,
                                 "the installed libavcodec (" LIBAVCODEC_IDENT ") has no video encoder '" +
                                     std::string(codec_name) + "'; the encoders " + container->extension +
                                     " can hold here: " + encoders_for(plan.format));
    if (avformat_query_codec(plan.format, plan.codec->id, FF_COMPLIANCE_NORMAL) != 1)
        return Diagnostic::error(file, 0, 0,
                                 std::string(container->extension) + " cannot hold '" + codec_name +
                                     "'; the encoders it can hold here: " + encoders_for(plan.format));
    if (settings.lossless) {
        plan.lossless = lossless_mode(plan.codec);
        if (!plan.lossless)
            return Diagnostic::error(file, 0, 0,
                                     std::string("--lossless: '") + codec_name +
                                         "' has no lossless RGB mode here; the lossless codecs " +
                                         container->extension + " can hold: " + lossless_for(plan.format));
    }
    plan.pixel_format = choose_pixel_format(plan.codec, settings.lossless, settings.alpha);
    if (plan.pixel_format == AV_PIX_FMT_NONE)
        return Diagnostic::error(file, 0, 0, std::string("'") + codec_name +
                                                 "' offers no pixel format for 8-bit RGB frames" +
                                                 (settings.lossless ? " without loss" : ""));
    // 4:2:0 (and 4:2:2) store one chroma sample per 2×2 (2×1) pixels: x264 and most others refuse
    // odd sides, and the others would blur the last row into padding.
    int log2_w = 0, log2_h = 0;
    av_pix_fmt_get_chroma_sub_sample(plan.pixel_format, &log2_w, &log2_h);
    const int mw = 1 << log2_w, mh = 1 << log2_h;
    if (settings.width % mw != 0 || settings.height % mh != 0) {
        char message[400];
        std::snprintf(message, sizeof message,
                      "%dx%d: '%s' codes %s, which needs a width divisible by %d and a height by %d; use --size "
                      "%dx%d, or --lossless",
                      settings.width, settings.height, codec_name, av_get_pix_fmt_name(plan.pixel_format), mw, mh,
                      settings.width / mw * mw + (settings.width % mw ? mw : 0),
                      settings.height / mh * mh + (settings.height % mh ? mh : 0));
        return Diagnostic::error(file, 0, 0, message);
    }
    if (settings.rate.numerator <= 0 || settings.rate.denominator <= 0)
        return Diagnostic::error(file, 0, 0, "the frame rate must be positive");
    // GIF's delays are whole centiseconds: above 50 fps frames would share a time or play slower.
    if (std::string_view(plan.codec->name) == "gif" &&
        settings.rate.numerator > 50 * static_cast<long long>(settings.rate.denominator))
        return Diagnostic::error(file, 0, 0,
                                 "GIF stores delays in hundredths of a second and players clamp short ones: use "
                                 "--fps 50 or less for .gif");
    return plan;
}

// The codec context for `plan`, opened: the last check (the codec's own limits), and what
// frames are encoded with.
Expected<CodecContextPtr> open_codec(const Plan& plan, const VideoSettings& settings) {
    const std::string file = settings.file.string();
    CodecContextPtr context(avcodec_alloc_context3(plan.codec));
    if (!context) return Diagnostic::error(file, 0, 0, "out of memory opening the encoder");
    AVCodecContext& c = *context;
    c.width = settings.width;
    c.height = settings.height;
    c.pix_fmt = plan.pixel_format;
    c.time_base = AVRational{settings.rate.denominator, settings.rate.numerator};
    c.framerate = AVRational{settings.rate.numerator, settings.rate.denominator};
    c.sample_aspect_ratio = AVRational{1, 1};
    c.gop_size = std::max(1, settings.rate.numerator / std::max(1, settings.rate.denominator));  // a key frame a second
    const AVPixFmtDescriptor* pixel = av_pix_fmt_desc_get(plan.pixel_format);
    const bool rgb = pixel && (pixel->flags & AV_PIX_FMT_FLAG_RGB);
    c.color_primaries = AVCOL_PRI_BT709;       // sRGB's primaries
    c.color_trc = AVCOL_TRC_IEC61966_2_1;      // frames are sRGB-encoded
    c.colorspace = rgb ? AVCOL_SPC_RGB : AVCOL_SPC_SMPTE170M;  // BT.601, as set_bt601 converts
    c.color_range = rgb ? AVCOL_RANGE_JPEG : AVCOL_RANGE_MPEG;
    if (plan.format->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

    AVDictionary* raw_options = nullptr;
    const std::string_view name = plan.codec->name;
    const double q = std::clamp(settings.quality, 1, 100);
    auto set = [&](const char* key, const std::string& value) { av_dict_set(&raw_options, key, value.c_str(), 0); };
    if (plan.lossless == LosslessMode::qp_zero) {
        set("qp", "0");
        set("preset", "veryfast");
    } else if (plan.lossless == LosslessMode::vpx_lossless) {
        set("lossless", "1");
        set("deadline", "good");
        set("cpu-used", "5");
        set("row-mt", "1");
    } else if (name == "libx264" || name == "libx264rgb") {
        set("crf", std::to_string(static_cast<int>(std::lround(51.0 - (q - 1) * 50.0 / 99.0))));
        set("preset", "veryfast");
    } else if (name == "libvpx-vp9" || name == "libvpx") {
        set("crf", std::to_string(static_cast<int>(std::lround(63.0 - (q - 1) * 63.0 / 99.0))));
        set("b", "0");
        set("deadline", "good");
        set("cpu-used", "5");
        set("row-mt", "1");
    } else if (name == "ffv1") {
        set("level", "3");
        set("slicecrc", "1");  // a damaged slice is detected on decoding, not shown
    } else if (!lossless_mode(plan.codec) && name != "gif") {
        // Other lossy codecs (mpeg4, mjpeg …): a fixed quantiser from the quality.
        c.flags |= AV_CODEC_FLAG_QSCALE;
        c.global_quality = static_cast<int>(FF_QP2LAMBDA * std::lround(31.0 - (q - 1) * 29.0 / 99.0));
    }
    std::unique_ptr<AVDictionary, DictionaryFree> options(raw_options);
    AVDictionary* opts = options.release();
    const int opened = avcodec_open2(context.get(), plan.codec, &opts);
    av_dict_free(&opts);
    if (opened < 0) {
        char message[300];
        std::snprintf(message, sizeof message, "'%s' refuses %dx%d %s at %d/%d fps: %s", plan.codec->name,
                      settings.width, settings.height, av_get_pix_fmt_name(plan.pixel_format),
                      settings.rate.numerator, settings.rate.denominator, av_error_text(opened).c_str());
        return Diagnostic::error(file, 0, 0, message);
    }
    return context;
}

// The folder can take a new file: made when missing, then a probe written and removed.
Status check_writable(const fs::path& file) {
    std::error_code ec;
    if (fs::is_directory(file, ec))
        return Diagnostic::error(file.string(), 0, 0, "is a folder; --video takes a file name such as out/clip.mp4");
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    fs::create_directories(folder, ec);
    if (ec) return Diagnostic::error(file.string(), 0, 0, "cannot create the folder " + folder.string() + ": " + ec.message());
    const fs::path probe = temporary_path(file, lower_extension(file));
    std::FILE* f = std::fopen(probe.c_str(), "wb");
    if (!f) {
        const std::error_code why(errno, std::generic_category());
        return Diagnostic::error(file.string(), 0, 0, "cannot write in " + folder.string() + ": " + why.message());
    }
    std::fclose(f);
    fs::remove(probe, ec);
    return ok_status();
}

// ---- FfmpegEncoder -------------------------------------------------------------------------

class FfmpegEncoder final : public VideoEncoder {
public:
    FfmpegEncoder(fs::path file, fs::path temp) : m_file(std::move(file)), m_temp(std::move(temp)) {}
    ~FfmpegEncoder() override { abandon(); }

    Status open(const Plan& plan, CodecContextPtr codec, const VideoSettings& settings);
    Status write(const Image& frame) override;
    Status finish() override;
    std::int64_t frames_written() const override { return m_frames; }

private:
    Status fail(const std::string& what, int code);
    Status send(const AVFrame* frame);  // null drains
    void close_output();
    void abandon();

    fs::path m_file, m_temp;
    AVFormatContext* m_format = nullptr;
    CodecContextPtr m_codec;
    AVStream* m_stream = nullptr;
    FramePtr m_frame;
    PacketPtr m_packet;
    SwsPtr m_sws;
    AVPixelFormat m_sws_source = AV_PIX_FMT_NONE;
    std::int64_t m_frames = 0;
    bool m_header_written = false;
    bool m_done = false;
    std::optional<Diagnostic> m_error;  // after an error nothing more is written
};

Status FfmpegEncoder::fail(const std::string& what, int code) {
    m_error = Diagnostic::error(m_file.string(), 0, 0, what + ": " + av_error_text(code));
    return *m_error;
}

Status FfmpegEncoder::open(const Plan& plan, CodecContextPtr codec, const VideoSettings& settings) {
    m_codec = std::move(codec);
    const std::string url = file_url(m_temp);
    if (const int r = avformat_alloc_output_context2(&m_format, plan.format, nullptr, url.c_str()); r < 0 || !m_format)
        return fail("cannot start the container", r < 0 ? r : AVERROR(ENOMEM));
    m_format->protocol_whitelist = av_strdup(k_protocol_whitelist);
    m_stream = avformat_new_stream(m_format, nullptr);
    if (!m_stream) return fail("cannot add the video stream", AVERROR(ENOMEM));
    m_stream->time_base = m_codec->time_base;
    m_stream->avg_frame_rate = m_codec->framerate;
    if (const int r = avcodec_parameters_from_context(m_stream->codecpar, m_codec.get()); r < 0)
        return fail("cannot describe the stream", r);
    AVDictionary* io_options = nullptr;
    av_dict_set(&io_options, "protocol_whitelist", k_protocol_whitelist, 0);
    const int opened = avio_open2(&m_format->pb, url.c_str(), AVIO_FLAG_WRITE, nullptr, &io_options);
    av_dict_free(&io_options);
    if (opened < 0) return fail("cannot open " + m_temp.string() + " for writing", opened);
    if (const int r = avformat_write_header(m_format, nullptr); r < 0) return fail("cannot write the header", r);
    m_header_written = true;

    m_frame.reset(av_frame_alloc());
    m_packet.reset(av_packet_alloc());
    if (!m_frame || !m_packet) return fail("out of memory", AVERROR(ENOMEM));
    m_frame->format = m_codec->pix_fmt;
    m_frame->width = settings.width;
    m_frame->height = settings.height;
    m_frame->color_range = m_codec->color_range;
    m_frame->colorspace = m_codec->colorspace;
    m_frame->color_primaries = m_codec->color_primaries;
    m_frame->color_trc = m_codec->color_trc;
    if (const int r = av_frame_get_buffer(m_frame.get(), 0); r < 0) return fail("cannot allocate a frame", r);
    return ok_status();
}

Status FfmpegEncoder::write(const Image& image) {
    if (m_error) return *m_error;
    if (m_done) return Diagnostic::error(m_file.string(), 0, 0, "write after finish");
    if (image.type != PixelType::u8 || (image.channels != 3 && image.channels != 4) || image.width != m_codec->width ||
        image.height != m_codec->height) {
        m_error = Diagnostic::error(m_file.string(), 0, 0,
                                    "frame " + std::to_string(m_frames) + " is " + std::to_string(image.width) + "x" +
                                        std::to_string(image.height) + "; the video is " +
                                        std::to_string(m_codec->width) + "x" + std::to_string(m_codec->height));
        return *m_error;
    }
    const AVPixelFormat source = image.channels == 4 ? AV_PIX_FMT_RGBA : AV_PIX_FMT_RGB24;
    if (!m_sws || source != m_sws_source) {
        // Between RGB layouts a bit-exact permutation; to YUV BT.601 (set_bt601), chroma filtered.
        const AVPixFmtDescriptor* target = av_pix_fmt_desc_get(m_codec->pix_fmt);
        const bool rgb = target && (target->flags & AV_PIX_FMT_FLAG_RGB);
        const int flags = rgb ? SWS_POINT | SWS_BITEXACT : SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT;
        m_sws.reset(sws_getContext(image.width, image.height, source, image.width, image.height, m_codec->pix_fmt,
                                   flags, nullptr, nullptr, nullptr));
        if (!m_sws) return fail("libswscale cannot convert RGB to " + std::string(av_get_pix_fmt_name(m_codec->pix_fmt)),
                                AVERROR(ENOSYS));
        set_bt601(m_sws.get(), true, m_codec->color_range == AVCOL_RANGE_JPEG);
        m_sws_source = source;
    }
    if (const int r = av_frame_make_writable(m_frame.get()); r < 0) return fail("cannot reuse the frame", r);
    const std::uint8_t* planes[1] = {image.pixels.data()};
    const int strides[1] = {image.width * image.channels};
    sws_scale(m_sws.get(), planes, strides, 0, image.height, m_frame->data, m_frame->linesize);
    m_frame->pts = m_frames;
    if (auto sent = send(m_frame.get()); !sent) return sent;
    ++m_frames;
    return ok_status();
}

Status FfmpegEncoder::send(const AVFrame* frame) {
    if (const int r = avcodec_send_frame(m_codec.get(), frame); r < 0) return fail("cannot encode", r);
    for (;;) {
        const int r = avcodec_receive_packet(m_codec.get(), m_packet.get());
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return ok_status();
        if (r < 0) return fail("cannot encode", r);
        av_packet_rescale_ts(m_packet.get(), m_codec->time_base, m_stream->time_base);
        m_packet->stream_index = m_stream->index;
        if (const int w = av_interleaved_write_frame(m_format, m_packet.get()); w < 0) return fail("cannot write", w);
    }
}

Status FfmpegEncoder::finish() {
    if (m_error) {
        abandon();
        return *m_error;
    }
    if (m_done) return ok_status();
    Status status = send(nullptr);
    if (status) {
        if (const int r = av_write_trailer(m_format); r < 0) status = fail("cannot finish the file", r);
    }
    if (status && m_format->pb && m_format->pb->error < 0) status = fail("cannot write", m_format->pb->error);
    if (status) {
        if (const int r = avio_closep(&m_format->pb); r < 0) status = fail("cannot close", r);
    }
    if (!status) {
        abandon();
        return status;
    }
    close_output();
    std::error_code ec;
    fs::rename(m_temp, m_file, ec);
    if (ec) {
        fs::remove(m_temp, ec);
        m_error = Diagnostic::error(m_file.string(), 0, 0, "cannot rename the finished video into place: " + ec.message());
        m_done = true;
        return *m_error;
    }
    m_done = true;
    return ok_status();
}

void FfmpegEncoder::close_output() {
    if (!m_format) return;
    if (m_format->pb) avio_closep(&m_format->pb);
    avformat_free_context(m_format);
    m_format = nullptr;
}

void FfmpegEncoder::abandon() {
    if (m_done) return;
    m_done = true;
    m_codec.reset();
    close_output();
    std::error_code ec;
    fs::remove(m_temp, ec);
}

}  // namespace

Status ffmpeg_check_settings(const VideoSettings& settings) {
    auto plan = make_plan(settings);
    if (!plan) return plan.error();
    auto codec = open_codec(*plan, settings);
    if (!codec) return codec.error();
    return check_writable(settings.file);
}

Expected<std::unique_ptr<VideoEncoder>> ffmpeg_open_encoder(const VideoSettings& settings) {
    auto plan = make_plan(settings);
    if (!plan) return plan.error();
    auto codec = open_codec(*plan, settings);
    if (!codec) return codec.error();
    if (auto writable = check_writable(settings.file); !writable) return writable.error();
    auto encoder = std::make_unique<FfmpegEncoder>(settings.file, temporary_path(settings.file, lower_extension(settings.file)));
    if (auto opened = encoder->open(*plan, std::move(*codec), settings); !opened) return opened.error();
    return std::unique_ptr<VideoEncoder>(std::move(encoder));
}

}  // namespace tamarin::detail
