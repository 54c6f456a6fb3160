// `tamarin replay --video FILE` and `--out -` as a user runs them: the video is decoded again
// with the same FFmpeg libraries (decode_video, the module's) and compared with the PNG replay
// of the same frames; the stdout stream is parsed back frame by frame. Bad settings are refused
// before a frame is rendered, and an interrupted video never leaves a partial file under its name.
//
// Tolerances: the lossless choices (FFV1 in .mkv, x264 RGB in .mp4, VP9 lossless in .webm,
// APNG) and the raw and PNG streams are exact. Lossy H.264/VP9 at the default quality 75 code
// 4:2:0, which halves colour resolution: on these 64×48 frames the cube's checker edges are a
// large share of the pixels and differ by much more than a step, so frames are held to a mean
// instead, PSNR ≥ 25 dB (x264 gives 27.4–29 here, VP9 more), and each decoded frame must be
// closer to its own PNG than to its neighbours' (a dropped, repeated or reordered frame fails).
// GIF's 3-3-2 palette is held to PSNR ≥ 20 dB. Y4M is BT.601 4:4:4 in limited range: back in RGB
// within 2/255 of the PNG (frame_output_test checks the conversion over the RGB cube).
#include "../replay/run_tamarin.h"

#include <signal.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "image/image.h"
#include "video/frame_stream.h"
#include "video/video_file.h"

namespace tamarin::testing {
namespace {

constexpr int k_width = 64, k_height = 48, k_frames = 6;

// A spinning textured cube: every frame differs, and the checker's edges are hard.
std::string manifest(const std::string& techniques = "[[technique]]\nplugin = \"basic_texture\"\nname = \"spin\"\n") {
    return "[scene.mesh]\nkind = \"cube\"\nradius = 0.8\n[scene.transform]\nspin = [0, 90, 30]\n"
           "[replay]\nsize = [" + std::to_string(k_width) + ", " + std::to_string(k_height) + "]\nframes = " +
           std::to_string(k_frames) + "\n" + techniques;
}

struct Streamed {
    int exit_code = -1;
    std::string out, err;
};

class VideoReplay : public ScratchFolder {
protected:
    void SetUp() override {
        ScratchFolder::SetUp();
        write("ws/workspace.toml", manifest());
    }
    RunResult replay(const std::string& extra, const std::string& environment = "") {
        return run_tamarin("replay " + quoted(m_dir / "ws") + " " + extra, environment);
    }
    // stdout and stderr apart, through files (the stream is binary).
    Streamed replay_to_stdout(const std::string& extra) {
        const std::string command = TAMARIN_EXECUTABLE " replay " + quoted(m_dir / "ws") + " " + extra + " > " +
                                    quoted(m_dir / "stdout") + " 2> " + quoted(m_dir / "stderr");
        const int status = std::system(command.c_str());
        Streamed s;
        s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        s.out = read_bytes(m_dir / "stdout");
        s.err = read_bytes(m_dir / "stderr");
        return s;
    }
    // The PNG replay's frames [first, end) of `technique`, written to scratch/png.
    std::vector<Image> png_frames(const std::string& extra = "", int first = 0, int end = k_frames,
                                  const std::string& technique = "spin") {
        fs::remove_all(m_dir / "png");
        const auto r = replay("--out " + quoted(m_dir / "png") + " " + extra);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        std::vector<Image> frames;
        for (int f = first; f < end; ++f) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%04d.png", f);
            auto image = load_image(m_dir / "png" / technique / name);
            EXPECT_TRUE(image.ok()) << name << ": " << (image ? "" : format_diagnostic(image.error()));
            if (image) frames.push_back(std::move(*image));
        }
        return frames;
    }
    DecodedVideo decoded(const fs::path& file) {
        auto video = decode_video(file);
        EXPECT_TRUE(video.ok()) << (video ? "" : format_diagnostic(video.error()));
        return video ? std::move(*video) : DecodedVideo{};
    }
    void expect_refused(const std::string& extra, const std::string& text, const fs::path& video) {
        const auto r = replay(extra);
        EXPECT_EQ(r.exit_code, 2) << extra << "\n" << r.output;
        EXPECT_NE(r.output.find(text), std::string::npos) << "expected «" << text << "» for " << extra << " in:\n"
                                                          << r.output;
        EXPECT_FALSE(fs::exists(video)) << extra;
        // Refused up front: the run never reached a technique's frames.
        EXPECT_EQ(r.output.find("did not build or write every frame"), std::string::npos) << extra << "\n" << r.output;
    }
};

void expect_exact(const std::vector<Image>& expected, const DecodedVideo& video, const std::string& what) {
    ASSERT_EQ(video.frames.size(), expected.size()) << what;
    for (std::size_t f = 0; f < expected.size(); ++f) {
        ASSERT_EQ(video.frames[f].channels, expected[f].channels) << what;
        EXPECT_TRUE(video.frames[f].pixels == expected[f].pixels) << what << " frame " << f << " differs";
    }
}

double psnr(const Image& a, const Image& b) {
    auto compared = compare_images(a, b, 1.0);
    EXPECT_TRUE(compared.ok()) << format_diagnostic(compared.error());
    return compared ? compared->psnr : 0.0;
}

void expect_close(const std::vector<Image>& expected, const DecodedVideo& video, double min_psnr,
                  const std::string& what) {
    ASSERT_EQ(video.frames.size(), expected.size()) << what;
    for (std::size_t f = 0; f < expected.size(); ++f) {
        const double own = psnr(video.frames[f], expected[f]);
        EXPECT_GE(own, min_psnr) << what << " frame " << f;
        for (std::size_t n : {f - 1, f + 1}) {
            if (n >= expected.size()) continue;
            EXPECT_GT(own, psnr(video.frames[f], expected[n])) << what << " frame " << f << " against PNG " << n;
        }
    }
}

TEST_F(VideoReplay, LosslessVideosDecodeToExactlyThePngFrames) {
    const auto png = png_frames();
    ASSERT_EQ(png.size(), std::size_t{k_frames});
    ASSERT_NE(png[0].pixels, png[3].pixels) << "the cube spins: frames differ";
    struct Case {
        const char* file;
        const char* flags;
        const char* codec;
    };
    for (const Case c : {Case{"clip.mkv", "--lossless", "ffv1"}, Case{"clip.png", "", "apng"},
                         Case{"clip.mp4", "--lossless", "h264"}, Case{"clip.webm", "--lossless", "vp9"}}) {
        const fs::path file = m_dir / c.file;
        const auto r = replay("--video " + quoted(file) + " " + c.flags);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find(file.string()), std::string::npos) << "the video's path is printed:\n" << r.output;
        const DecodedVideo video = decoded(file);
        EXPECT_EQ(video.codec.substr(0, std::strlen(c.codec)), c.codec) << c.file;
        EXPECT_EQ(video.rate.numerator, 60) << c.file;
        expect_exact(png, video, c.file);
    }
}

TEST_F(VideoReplay, LossyVideosAreWithinTheirStatedTolerance) {
    const auto png = png_frames();
    for (const char* file : {"clip.mp4", "clip.webm", "clip.mkv"}) {
        const auto r = replay("--video " + quoted(m_dir / file));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const DecodedVideo video = decoded(m_dir / file);
        EXPECT_EQ(video.pixel_format, "yuv420p") << file;
        expect_close(png, video, 25.0, file);
    }
    const auto gif = replay("--video " + quoted(m_dir / "clip.gif") + " --fps 50");
    ASSERT_EQ(gif.exit_code, 0) << gif.output;
    expect_close(png_frames("--fps 50"), decoded(m_dir / "clip.gif"), 20.0, "clip.gif");
    // Quality trades size for error: the lowest is smaller than the default.
    const auto small = replay("--video " + quoted(m_dir / "small.mp4") + " --quality 1");
    ASSERT_EQ(small.exit_code, 0) << small.output;
    EXPECT_LT(fs::file_size(m_dir / "small.mp4"), fs::file_size(m_dir / "clip.mp4"));
}

// --fps sets the rate and each frame's time; --range picks frames by number or by time.
TEST_F(VideoReplay, FpsAndRangeChooseTheFramesAndTheirTimes) {
    const auto png = png_frames("--fps 30 --range 2..5", 2, 5);
    ASSERT_EQ(png.size(), 3u);
    EXPECT_FALSE(fs::exists(m_dir / "png/spin/frame_0000.png")) << "frames before the range are not rendered";
    EXPECT_FALSE(fs::exists(m_dir / "png/spin/frame_0005.png")) << "the range's end is excluded";
    const auto r = replay("--video " + quoted(m_dir / "range.mkv") + " --lossless --fps 30 --range 2..5");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const DecodedVideo video = decoded(m_dir / "range.mkv");
    EXPECT_EQ(video.rate.numerator, 30);
    EXPECT_EQ(video.rate.denominator, 1);
    expect_exact(png, video, "range.mkv");
    // [0.0666 s, 0.1666 s) at 30 fps holds frames 2 (0.0667 s), 3 and 4, not 5 (0.1667 s).
    const auto seconds = replay("--video " + quoted(m_dir / "seconds.mkv") + " --lossless --fps 30 --range 0.0666s..0.1666s");
    ASSERT_EQ(seconds.exit_code, 0) << seconds.output;
    expect_exact(png, decoded(m_dir / "seconds.mkv"), "seconds.mkv");
    const auto other_rate = png_frames("--fps 24 --range 2..5", 2, 5);
    ASSERT_EQ(other_rate.size(), 3u);
    EXPECT_NE(other_rate[1].pixels, png[1].pixels) << "frame 3 at 24 fps shows another time than at 30 fps";
}

TEST_F(VideoReplay, EachTechniqueGetsItsOwnVideoOrTheOneAskedForTheFile) {
    write("ws/workspace.toml", manifest("[[technique]]\nplugin = \"basic_texture\"\nname = \"a\"\n"
                                        "[[technique]]\nplugin = \"basic_texture\"\nname = \"b\"\n"
                                        "[technique.textures]\ntex = { generate = \"gradient\", size = 64 }\n"));
    const auto both = replay("--video " + quoted(m_dir / "v/clip.mkv") + " --lossless");
    ASSERT_EQ(both.exit_code, 0) << both.output;
    EXPECT_FALSE(fs::exists(m_dir / "v/clip.mkv"));
    const auto png_b = png_frames("", 0, k_frames, "b");
    expect_exact(png_frames("", 0, k_frames, "a"), decoded(m_dir / "v/clip-a.mkv"), "clip-a.mkv");
    expect_exact(png_b, decoded(m_dir / "v/clip-b.mkv"), "clip-b.mkv");
    EXPECT_FALSE(fs::exists(m_dir / "v/contact_sheet.png"));
    const auto one = replay("--technique b --video " + quoted(m_dir / "one.mkv") + " --lossless");
    ASSERT_EQ(one.exit_code, 0) << one.output;
    expect_exact(png_b, decoded(m_dir / "one.mkv"), "one.mkv");
}

// The stream: raw RGBA is exactly frames × W × H × 4 bytes (so nothing else reached stdout).
TEST_F(VideoReplay, RawAndPngStreamsOnStdoutAreExactlyThePngFrames) {
    const auto png = png_frames();
    const auto raw = replay_to_stdout("--out - --stream raw");
    ASSERT_EQ(raw.exit_code, 0) << raw.err;
    const std::size_t frame_bytes = std::size_t{k_width} * k_height * 4;
    ASSERT_EQ(raw.out.size(), frame_bytes * k_frames) << "stdout holds only the frames; stderr:\n" << raw.err;
    for (int f = 0; f < k_frames; ++f) {
        const Image rgba = to_srgb8(png[f], 4);
        EXPECT_EQ(std::memcmp(raw.out.data() + f * frame_bytes, rgba.pixels.data(), frame_bytes), 0) << "frame " << f;
    }
    EXPECT_FALSE(fs::exists("-")) << "no folder named '-'";

    const auto stream = replay_to_stdout("--out - --stream png");
    ASSERT_EQ(stream.exit_code, 0) << stream.err;
    // Split at each IEND chunk (length 0, type, CRC: 12 bytes).
    std::size_t at = 0;
    int f = 0;
    while (at < stream.out.size()) {
        ASSERT_EQ(stream.out.compare(at, 8, "\x89PNG\r\n\x1a\n"), 0) << "frame " << f << " starts with a signature";
        const std::size_t iend = stream.out.find("IEND", at);
        ASSERT_NE(iend, std::string::npos);
        const std::size_t end = iend + 8;
        std::ofstream(m_dir / "one.png", std::ios::binary) << stream.out.substr(at, end - at);
        auto image = load_image(m_dir / "one.png");
        ASSERT_TRUE(image.ok()) << format_diagnostic(image.error());
        ASSERT_LT(f, k_frames);
        EXPECT_EQ(image->pixels, png[f].pixels) << "frame " << f;
        at = end;
        ++f;
    }
    EXPECT_EQ(f, k_frames);
}

TEST_F(VideoReplay, Y4mStreamOnStdoutIsThePngFramesInBt601) {
    const auto png = png_frames("--fps 25");
    const auto y4m = replay_to_stdout("--out - --fps 25");  // y4m is the default
    ASSERT_EQ(y4m.exit_code, 0) << y4m.err;
    const std::string header = "YUV4MPEG2 W64 H48 F25:1 Ip A1:1 C444\n";
    ASSERT_EQ(y4m.out.compare(0, header.size(), header), 0) << y4m.out.substr(0, 60);
    const std::size_t plane = std::size_t{k_width} * k_height;
    std::size_t at = header.size();
    int worst = 0;
    for (int f = 0; f < k_frames; ++f) {
        ASSERT_EQ(y4m.out.compare(at, 6, "FRAME\n"), 0) << "frame " << f;
        at += 6;
        ASSERT_LE(at + 3 * plane, y4m.out.size());
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(y4m.out.data() + at);
        for (std::size_t p = 0; p < plane; ++p) {
            const std::uint8_t yuv[3] = {bytes[p], bytes[plane + p], bytes[2 * plane + p]};
            std::uint8_t rgb[3];
            ycbcr_to_rgb(yuv, rgb);
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(rgb[c] - png[f].pixels[p * 3 + c]));
        }
        at += 3 * plane;
    }
    EXPECT_EQ(at, y4m.out.size()) << "nothing after the last frame";
    EXPECT_LE(worst, 2);
}

TEST_F(VideoReplay, BadSettingsAreRefusedBeforeAnyFrameIsRendered) {
    const fs::path video = m_dir / "v/clip.mp4";
    expect_refused("--video " + quoted(m_dir / "v/clip.avi"), ".mp4, .webm, .mkv, .gif, .png", m_dir / "v/clip.avi");
    expect_refused("--video " + quoted(video) + " --codec nosuch264", "libx264", video);
    expect_refused("--video " + quoted(video) + " --codec nosuch264", "has no video encoder 'nosuch264'", video);
    expect_refused("--video " + quoted(video) + " --codec ffv1", ".mp4 cannot hold 'ffv1'", video);
    expect_refused("--video " + quoted(video) + " --size 63x48", "63x48: 'libx264' codes yuv420p", video);
    expect_refused("--video " + quoted(video) + " --size 64x47", "--size 64x48", video);
    expect_refused("--video " + quoted(m_dir / "v/clip.gif") + " --lossless", "no lossless codec", m_dir / "v/clip.gif");
    expect_refused("--video " + quoted(m_dir / "v/clip.gif"), "--fps 50 or less", m_dir / "v/clip.gif");
    expect_refused("--video " + quoted(video) + " --range 4..2", "holds no frame", video);
    write("file", "not a folder");
    expect_refused("--video " + quoted(m_dir / "file/clip.mp4"), "cannot create the folder", m_dir / "file/clip.mp4");
    fs::create_directories(m_dir / "folder.mkv");
    expect_refused("--video " + quoted(m_dir / "folder.mkv"), "is a folder", m_dir / "nothing");
    expect_refused("--video " + quoted(video) + " --compare " + quoted(m_dir), "excludes", video);
    // A video is one workspace's frames: a second workspace or a shard is refused, not merged.
    write("ws2/workspace.toml", manifest());
    expect_refused(quoted(m_dir / "ws2") + " --video " + quoted(video), "takes one workspace", video);
    expect_refused("--video " + quoted(video) + " --shard 0/2", "takes one workspace", video);
    const auto two = replay_to_stdout(quoted(m_dir / "ws2") + " --out -");
    EXPECT_EQ(two.exit_code, 2);
    EXPECT_NE(two.err.find("--out - takes one workspace"), std::string::npos) << two.err;
    EXPECT_TRUE(two.out.empty());
    const auto both = replay_to_stdout("--out - --video " + quoted(video));
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.err.find("cannot be combined"), std::string::npos) << both.err;
    EXPECT_TRUE(both.out.empty());
    // The odd size is fine where nothing is subsampled.
    const auto odd = replay("--video " + quoted(m_dir / "odd.mkv") + " --lossless --size 63x47");
    ASSERT_EQ(odd.exit_code, 0) << odd.output;
    EXPECT_EQ(decoded(m_dir / "odd.mkv").frames.at(0).width, 63);
    EXPECT_FALSE(fs::exists(m_dir / "out")) << "no image folder for a video";
}

// Killed part way, a video leaves the file that was there before (or none), never a partial
// one: frames go to a hidden temporary, renamed over the name only when the video is complete.
TEST_F(VideoReplay, AnInterruptedVideoLeavesThePreviousFileWhole) {
    const fs::path video = m_dir / "clip.mkv";
    ASSERT_EQ(replay("--video " + quoted(video) + " --lossless --frames 2").exit_code, 0);
    const std::string before = read_bytes(video);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::setpgid(0, 0);
        const std::string ws = (m_dir / "ws").string(), out = video.string();
        ::execl(TAMARIN_EXECUTABLE, TAMARIN_EXECUTABLE, "replay", ws.c_str(), "--video", out.c_str(), "--lossless",
                "--frames", "100000", "--size", "256x256", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // Wait until the temporary has frames in it, then stop the run as Ctrl-C would.
    bool started = false;
    for (int i = 0; i < 600 && !started; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        for (const auto& entry : fs::directory_iterator(m_dir)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind(".clip.mkv.tmp", 0) == 0 && fs::file_size(entry.path()) > 20000) started = true;
        }
    }
    ::kill(-child, SIGINT);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(started) << "the long replay never wrote its temporary";
    EXPECT_EQ(read_bytes(video), before) << "the previous video is untouched";
    EXPECT_EQ(decoded(video).frames.size(), 2u);
    // The next run cleans the temporary the interrupted one left.
    ASSERT_EQ(replay("--video " + quoted(video) + " --lossless --frames 3").exit_code, 0);
    EXPECT_EQ(decoded(video).frames.size(), 3u);
    for (const auto& entry : fs::directory_iterator(m_dir))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

// A technique that takes the renderer down mid-stream: the watchdog's fresh worker would stream
// the frames before it again, so it refuses, and the stream holds each earlier frame once.
TEST_F(VideoReplay, ACrashWhileStreamingEndsTheStreamInsteadOfStartingItAgain) {
    write("ws/workspace.toml", manifest("[[technique]]\nplugin = \"basic_texture\"\nname = \"first\"\n"
                                        "[[technique]]\nplugin = \"misbehaving\"\n"));
    const std::string command = "TAMARIN_TEST_MISBEHAVE=thread-crash TAMARIN_SHADER_PATH=" TAMARIN_TEST_SHADER_DIR
                                " timeout 120 " TAMARIN_EXECUTABLE " replay " + quoted(m_dir / "ws") +
                                " --plugin-path " + quoted(TAMARIN_TEST_PLUGIN_DIR) + " --out - --stream raw > " +
                                quoted(m_dir / "stdout") + " 2> " + quoted(m_dir / "stderr");
    const int status = std::system(command.c_str());
    const std::string err = read_bytes(m_dir / "stderr");
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2) << err;
    EXPECT_NE(err.find("technique 'misbehaving' crashed the renderer"), std::string::npos) << err;
    EXPECT_NE(err.find("while the frames streamed to stdout"), std::string::npos) << err;
    EXPECT_EQ(read_bytes(m_dir / "stdout").size(), std::size_t{k_width} * k_height * 4 * k_frames)
        << "the first technique's frames, each once; stderr:\n" << err;
}

// FFmpeg's libraries are in tamarin_video_ffmpeg.so, loaded only for a video: an image replay
// and a stream never map them.
TEST_F(VideoReplay, OnlyAVideoLoadsFfmpeg) {
    const auto png = replay("--out " + quoted(m_dir / "png"), "LD_DEBUG=files");
    ASSERT_EQ(png.exit_code, 0) << png.output;
    EXPECT_NE(png.output.find("libpng"), std::string::npos) << "LD_DEBUG gave no log:\n" << png.output;
    EXPECT_EQ(png.output.find("libavcodec"), std::string::npos) << png.output;
    EXPECT_EQ(png.output.find("tamarin_video_ffmpeg"), std::string::npos) << png.output;
    const auto video = replay("--video " + quoted(m_dir / "clip.mp4"), "LD_DEBUG=files");
    ASSERT_EQ(video.exit_code, 0) << video.output;
    EXPECT_NE(video.output.find("tamarin_video_ffmpeg.so"), std::string::npos) << video.output;
    EXPECT_NE(video.output.find("libavcodec"), std::string::npos) << video.output;
}

}  // namespace
}  // namespace tamarin::testing
