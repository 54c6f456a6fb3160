// `tamarin run`'s recording under a private Xvfb, driven with xdotool as the window tests do
// (tests/window/window_driver.h): V starts a recording of the viewport, which renders each
// frame at its own time on the playback clock (start + n / fps), so --record-seconds S at
// --record-fps F gives exactly F × S frames however slowly llvmpipe draws them, and the file
// appears under its name only once finished. The record button starts one too. Skipped where
// no display, Xvfb or xdotool exists.
#include "../window/window_driver.h"

#include "video/video_file.h"

namespace tamarin::testing {
namespace {

using WindowRecording = WindowDriverTest;

constexpr const char* k_workspace =
    "[scene.mesh]\nkind = \"cube\"\nradius = 0.8\n[scene.transform]\nspin = [0, 90, 30]\n"
    "[[technique]]\nplugin = \"basic_texture\"\nname = \"a\"\n";

TEST_F(WindowRecording, RecordsExactlyFpsTimesSecondsFramesEachAtItsOwnTime) {
    write("ws/workspace.toml", k_workspace);
    const fs::path video = m_dir / "rec/clip.mkv";
    ChildProcess run = start("ws", "640x800", {"--record", video.string(), "--record-fps", "10", "--record-seconds", "2"});
    const std::string window = window_of("ws");
    ASSERT_TRUE(wait_for_control("button", "record")) << run.output();
    run_xdotool("key --window " + window + " v");
    ASSERT_TRUE(run.wait_for_output("recording " + video.string())) << run.output();
    ASSERT_TRUE(run.wait_for_output("recorded 20 frames (2.00 s)")) << run.output();
    // The status line said how far it was, then how it ended.
    EXPECT_TRUE(eventually([&] { return find_control(m_layout, "status", "recorded 20 frames").has_value(); }))
        << read_text(m_layout);
    auto decoded = decode_video(video);
    ASSERT_TRUE(decoded.ok()) << format_diagnostic(decoded.error());
    ASSERT_EQ(decoded->frames.size(), 20u);
    EXPECT_EQ(decoded->rate.numerator, 10);
    EXPECT_EQ(decoded->rate.denominator, 1);
    // The cube spins 9° a frame at 10 fps: no two neighbours are the same frame.
    for (std::size_t f = 1; f < decoded->frames.size(); ++f)
        EXPECT_NE(decoded->frames[f].pixels, decoded->frames[f - 1].pixels) << "frame " << f << " repeats " << f - 1;
    EXPECT_EQ(decoded->frames[0].width % 2, 0);

    // The panel's button starts another, which stops by itself as well.
    ASSERT_TRUE(click_control(window, "button", "record")) << read_text(m_layout);
    ASSERT_TRUE(run.wait_for_output("recorded 20 frames (2.00 s)", 2)) << run.output();
    for (const auto& entry : fs::directory_iterator(m_dir / "rec"))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    run_xdotool("key --window " + window + " Escape");
    EXPECT_EQ(run.finish(0), 0) << run.output();
}

// A recording stopped by V (or by closing the window) is finished cleanly too: a whole,
// playable file of the frames recorded so far.
TEST_F(WindowRecording, VStopsARecordingAndTheFileIsWhole) {
    write("ws/workspace.toml", k_workspace);
    const fs::path video = m_dir / "clip.mp4";
    ChildProcess run = start("ws", "640x800", {"--record", video.string()});
    const std::string window = window_of("ws");
    ASSERT_TRUE(wait_for_control("button", "record")) << run.output();
    run_xdotool("key --window " + window + " v");
    ASSERT_TRUE(eventually([&] { return find_control(m_layout, "status", "recording clip.mp4: 3").has_value(); }))
        << read_text(m_layout);
    EXPECT_FALSE(fs::exists(video)) << "nothing under the name until the recording is finished";
    run_xdotool("key --window " + window + " v");
    ASSERT_TRUE(run.wait_for_output("tamarin: recorded ")) << run.output();
    auto decoded = decode_video(video);
    ASSERT_TRUE(decoded.ok()) << format_diagnostic(decoded.error());
    EXPECT_GE(decoded->frames.size(), 3u);
    EXPECT_NE(run.output().find("recorded " + std::to_string(decoded->frames.size()) + " frames"), std::string::npos)
        << run.output();
    run_xdotool("key --window " + window + " Escape");
    EXPECT_EQ(run.finish(0), 0) << run.output();
}

}  // namespace
}  // namespace tamarin::testing
