// The pipelined read-back (FrameReadRing) gives replay byte for byte the frames of the
// synchronous read: an animated technique, whose every frame differs, is drawn through rings of
// several depths and compared frame by frame with render_image_into() of a second renderer, in
// 8-bit and float frames, with and without alpha. A ring that returned a stale slot, took frames
// out of order, or lost the row order of GL_MESA_pack_invert would differ here.
#include <gtest/gtest.h>

#include <cstring>

#include "headless_gl.h"
#include "plan_folder.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

constexpr int k_width = 48, k_height = 32;  // not square, not a power of two: rows and stride show

// Every frame differs from the last, and each row and column from its neighbours.
const char* k_frag = R"(#version 450
uniform float u_time;
uniform int u_frame;
out vec4 colour;
void main() {
    vec2 p = gl_FragCoord.xy;
    colour = vec4(fract(p.x / 48.0 + u_time * 0.37), fract(p.y / 32.0 + float(u_frame) * 0.11),
                  fract((p.x + 3.0 * p.y) / 97.0 + u_time), 0.25 + 0.5 * fract(u_time * 0.5));
}
)";
const char* k_vert = R"(#version 450
in vec3 a_position;
void main() { gl_Position = vec4(a_position.xy, 0.0, 1.0); }
)";

class FrameReadRingTest : public testing::HeadlessGl {
protected:
    std::unique_ptr<WorkspaceRenderer> renderer(bool alpha, FramePrecision precision) {
        m_folder.write("ring.vert", k_vert);
        m_folder.write("ring.frag", k_frag);
        m_folder.write("workspace.toml",
                       std::string("[[technique]]\nname = \"ring\"\n[[technique.pass]]\nvertex = \"ring.vert\"\n"
                                   "fragment = \"ring.frag\"\ngeometry = \"fullscreen\"\n"
                                   "cull = \"none\"\ndepth = \"off\"\n[replay]\nalpha = ") +
                           (alpha ? "true" : "false") + "\n");
        auto plan = testing::plan_folder_without_plugins(m_folder.path());
        if (!plan) return nullptr;
        Diagnostics report;
        auto made = WorkspaceRenderer::create(std::move(*plan), k_width, k_height, precision, report);
        for (const auto& d : report) EXPECT_NE(d.severity, Severity::error) << format_diagnostic(d);
        return made;
    }

    // Frames 0..count-1 through a ring of `depth`, in the order replay takes them.
    std::vector<Image> through_ring(WorkspaceRenderer& r, int depth, int count) {
        r.set_read_ring_depth(depth);
        std::vector<Image> frames;
        for (int f = 0; f < count; ++f) {
            if (r.read_queue_full()) {
                EXPECT_TRUE(r.take_frame(frames.emplace_back()).ok());
            }
            EXPECT_TRUE(r.queue_frame(0, info(f)).ok());
        }
        while (r.frames_queued() > 0) EXPECT_TRUE(r.take_frame(frames.emplace_back()).ok());
        return frames;
    }
    static FrameInfo info(int f) { return {static_cast<std::uint32_t>(f), f / 30.0, f == 0 ? 0.0 : 1 / 30.0}; }

    void expect_same_frames(bool alpha, FramePrecision precision) {
        auto ring = renderer(alpha, precision);
        auto sync = renderer(alpha, precision);
        ASSERT_TRUE(ring && sync);
        constexpr int k_frames = 9;
        std::vector<Image> expected(k_frames);
        for (int f = 0; f < k_frames; ++f) ASSERT_TRUE(sync->render_image_into(0, info(f), expected[f]).ok());
        for (int f = 1; f < k_frames; ++f)
            ASSERT_NE(expected[f].pixels, expected[f - 1].pixels) << "the test needs every frame to differ";
        for (int depth : {0, 1, 2, 3, 5}) {
            const std::vector<Image> frames = through_ring(*ring, depth, k_frames);
            ASSERT_EQ(frames.size(), static_cast<std::size_t>(k_frames)) << "depth " << depth;
            for (int f = 0; f < k_frames; ++f) {
                EXPECT_EQ(frames[f].width, k_width);
                EXPECT_EQ(frames[f].height, k_height);
                EXPECT_EQ(frames[f].channels, alpha ? 4 : 3);
                EXPECT_EQ(frames[f].type, expected[f].type);
                EXPECT_TRUE(frames[f].pixels == expected[f].pixels) << "depth " << depth << ", frame " << f;
            }
        }
    }
    testing::TempFolder m_folder{"tamarin_read_ring_"};
};

TEST_F(FrameReadRingTest, EightBitFramesAreTheSynchronousReadsBytes) { expect_same_frames(false, FramePrecision::srgb8); }
TEST_F(FrameReadRingTest, EightBitFramesWithAlphaAreTheSynchronousReadsBytes) {
    expect_same_frames(true, FramePrecision::srgb8);
}
TEST_F(FrameReadRingTest, FloatFramesAreTheSynchronousReadsBytes) { expect_same_frames(true, FramePrecision::float32); }

// The slots are reused: a ring smaller than the replay keeps going round, and a frame read after
// its slot was refilled would be the later frame's.
TEST_F(FrameReadRingTest, ARingOfTwoGoesRoundManyTimesInOrder) {
    auto ring = renderer(false, FramePrecision::srgb8);
    auto sync = renderer(false, FramePrecision::srgb8);
    ASSERT_TRUE(ring && sync);
    const std::vector<Image> frames = through_ring(*ring, 2, 24);
    ASSERT_EQ(frames.size(), 24u);
    Image expected;
    for (int f = 0; f < 24; ++f) {
        ASSERT_TRUE(sync->render_image_into(0, info(f), expected).ok());
        EXPECT_TRUE(frames[f].pixels == expected.pixels) << "frame " << f;
    }
}

}  // namespace
}  // namespace tamarin
