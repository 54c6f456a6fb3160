// `tamarin run shader.frag` under a real X server: a fresh Shadertoy file and no workspace
// shows its picture, the bytes its replay at the viewport's size writes (within the golden
// tolerance, 1.5/255: the window and replay draw with the same llvmpipe). Skipped without a display.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "image/image.h"
#include "../watch/watch_process.h"

namespace tamarin::testing {
namespace {

const fs::path k_tamarin{TAMARIN_EXECUTABLE};

using WindowShaderFile = ScratchTest;

TEST_F(WindowShaderFile, RunOnAShadertoyFileShowsItsPicture) {
    if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "$DISPLAY is not set: no X server";
    write("toy.frag",
          "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
          "    fragColor = vec4(fragCoord / iResolution.xy, 0.25, 1.0);\n"
          "}\n");
    ChildProcess run(k_tamarin,
                     {"run", (m_dir / "toy.frag").string(), "--screenshot-and-exit", "--screenshots",
                      (m_dir / "window").string()},
                     m_dir / "run.log");
    ASSERT_EQ(run.finish(0), 0) << run.output();
    auto shot = load_image(m_dir / "window" / "toy_window.png");
    ASSERT_TRUE(shot.ok()) << run.output();
    ChildProcess replay(k_tamarin,
                        {"replay", (m_dir / "toy.frag").string(), "--out", (m_dir / "headless").string(), "--size",
                         std::to_string(shot->width) + "x" + std::to_string(shot->height)},
                        m_dir / "replay.log");
    ASSERT_EQ(replay.finish(0), 0) << replay.output();
    auto headless = load_image(m_dir / "headless" / "toy" / "frame_0000.png");
    ASSERT_TRUE(headless.ok()) << replay.output();
    // A gradient: the top-right corner is bright red and green, the bottom-left dark; blue 0.25.
    const std::size_t last = (static_cast<std::size_t>(shot->width) - 1) * shot->channels;  // top row, right
    EXPECT_GT(shot->pixels[last], 240);
    EXPECT_GT(shot->pixels[last + 1], 240);
    EXPECT_NEAR(shot->pixels[last + 2], 64, 1);
    auto result = compare_images(*shot, *headless, 1.5 / 255.0);
    ASSERT_TRUE(result.ok()) << format_diagnostic(result.error());
    EXPECT_EQ(result->failing_pixels, 0u) << "the window differs from the replay (max " << result->max_error << ")";
}

}  // namespace
}  // namespace tamarin::testing
