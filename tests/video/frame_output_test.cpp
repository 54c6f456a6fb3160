// Which frames a replay renders and at what times (--fps, --range), the per-technique video
// names, and the y4m stream's colour conversion. No GL, no FFmpeg.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "video/frame_sink.h"
#include "video/frame_stream.h"

namespace tamarin {
namespace {

Expected<FrameTimes> times(const std::string& range, std::optional<double> fps = std::nullopt,
                           std::optional<int> frames = std::nullopt) {
    FrameOutputOptions options;
    options.range = range;
    options.fps = fps;
    return frame_times(options, frames, 10, 1.0 / 60.0);
}

TEST(FrameTimes, DefaultsAreTheWorkspacesFramesAndTimeStep) {
    auto t = times("");
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(t->first, 0);
    EXPECT_EQ(t->end, 10);
    EXPECT_DOUBLE_EQ(t->step, 1.0 / 60.0);
    EXPECT_EQ(t->rate.numerator, 60);
    EXPECT_EQ(t->rate.denominator, 1);
    auto frames = times("", std::nullopt, 3);
    ASSERT_TRUE(frames.ok());
    EXPECT_EQ(frames->count(), 3);
}

TEST(FrameTimes, FpsSetsBothTheRateAndEachFramesTime) {
    auto t = times("", 24.0);
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(t->rate.numerator, 24);
    EXPECT_DOUBLE_EQ(t->time(12), 0.5);
    auto ntsc = times("", 29.97);
    ASSERT_TRUE(ntsc.ok());
    EXPECT_EQ(ntsc->rate.numerator, 30000);
    EXPECT_EQ(ntsc->rate.denominator, 1001);
    EXPECT_DOUBLE_EQ(ntsc->time(30000), 1001.0);
    EXPECT_FALSE(times("", 0.0).ok());
    EXPECT_FALSE(times("", 5000.0).ok());
}

TEST(FrameTimes, RangesInFramesOrSecondsExcludeTheirEnd) {
    auto frames = times("3..7");
    ASSERT_TRUE(frames.ok());
    EXPECT_EQ(frames->first, 3);
    EXPECT_EQ(frames->end, 7);
    // At 30 fps frame f shows f/30 s: [0.1 s, 0.2 s) holds frames 3, 4, 5.
    auto seconds = times("0.1s..0.2s", 30.0);
    ASSERT_TRUE(seconds.ok());
    EXPECT_EQ(seconds->first, 3);
    EXPECT_EQ(seconds->end, 6);
    auto late = times("0.55s..1s");  // 60 fps: 33 (0.55 s) … 59
    ASSERT_TRUE(late.ok());
    EXPECT_EQ(late->first, 33);
    EXPECT_EQ(late->end, 60);
    for (const char* bad : {"7..3", "4..4", "x..3", "1..200000", "1s..2", "-1..3", "3"}) {
        auto refused = times(bad);
        ASSERT_FALSE(refused.ok()) << bad;
        EXPECT_NE(refused.error().message.find("--range"), std::string::npos) << refused.error().message;
    }
}

TEST(TechniqueVideo, SeveralTechniquesEachGetTheirOwnFile) {
    EXPECT_EQ(technique_video("out/clip.mp4", "glow", 1), "out/clip.mp4");
    EXPECT_EQ(technique_video("out/clip.mp4", "glow", 2), "out/clip-glow.mp4");
    EXPECT_EQ(technique_video("clip.tar.mkv", "a", 3), "clip.tar-a.mkv");
}

TEST(Y4mStream, HeaderAndLimitedRangeBt601) {
    const auto header = stream_header(StreamFormat::y4m, 64, 48, {30000, 1001});
    EXPECT_EQ(std::string(header.begin(), header.end()), "YUV4MPEG2 W64 H48 F30000:1001 Ip A1:1 C444\n");
    EXPECT_TRUE(stream_header(StreamFormat::raw, 64, 48, {}).empty());
    const std::uint8_t white[3] = {255, 255, 255}, black[3] = {0, 0, 0}, red[3] = {255, 0, 0};
    std::uint8_t yuv[3];
    rgb_to_ycbcr(white, yuv);
    EXPECT_EQ(yuv[0], 235);
    EXPECT_EQ(yuv[1], 128);
    EXPECT_EQ(yuv[2], 128);
    rgb_to_ycbcr(black, yuv);
    EXPECT_EQ(yuv[0], 16);
    rgb_to_ycbcr(red, yuv);
    EXPECT_EQ(yuv[0], 81);   // 16 + 65.481
    EXPECT_EQ(yuv[2], 240);  // Cr of pure red is the top of the range
    // The inverse is within one step everywhere (limited range has fewer codes than RGB).
    int worst = 0;
    for (int r = 0; r < 256; r += 5)
        for (int g = 0; g < 256; g += 3)
            for (int b = 0; b < 256; b += 7) {
                const std::uint8_t rgb[3] = {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
                std::uint8_t back[3];
                rgb_to_ycbcr(rgb, yuv);
                ycbcr_to_rgb(yuv, back);
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(back[c] - rgb[c]));
            }
    EXPECT_LE(worst, 2);
}

TEST(StreamFrames, RawIsRgbaWithOpaqueAlphaAndFloatFramesAreEncodedToSrgb) {
    Image rgb = make_image(2, 1, 3, PixelType::u8, ColorEncoding::srgb);
    rgb.pixels = {1, 2, 3, 4, 5, 6};
    auto raw = stream_frame(StreamFormat::raw, rgb, 1);
    ASSERT_TRUE(raw.ok());
    EXPECT_EQ(*raw, (std::vector<std::uint8_t>{1, 2, 3, 255, 4, 5, 6, 255}));
    Image linear = make_image(1, 1, 4, PixelType::f32, ColorEncoding::linear);
    const float values[4] = {0.0f, 0.5f, 1.0f, 0.25f};
    std::memcpy(linear.pixels.data(), values, sizeof values);
    const Image srgb = to_srgb8(linear, 4);
    EXPECT_EQ(srgb.pixels, (std::vector<std::uint8_t>{0, 188, 255, 64}));  // sRGB(0.5) = 0.7354
    auto y4m = stream_frame(StreamFormat::y4m, rgb, 1);
    ASSERT_TRUE(y4m.ok());
    EXPECT_EQ(y4m->size(), 6u + 3 * 2);
    EXPECT_EQ(std::string(y4m->begin(), y4m->begin() + 6), "FRAME\n");
}

}  // namespace
}  // namespace tamarin
