// A shader written for glslViewer (u_time, u_resolution) runs without a [technique.semantics]
// line: the conventional names bind themselves. A uniform nothing feeds is warned about with
// the exact line to add, and an explicit line always wins over the convention.
#include <gtest/gtest.h>

#include "image/image.h"
#include "run_tamarin.h"

namespace tamarin::testing {
namespace {

using ConventionalNames = ScratchFolder;

constexpr const char* k_vertex = R"(#version 450 core
in vec3 a_position;
void main() { gl_Position = vec4(a_position.xy, 0.0, 1.0); }
)";

// Red: u_time's fraction; green: 1 where u_resolution is the frame's size; blue: u_gain.
constexpr const char* k_fragment = R"(#version 450 core
uniform float u_time;
uniform vec2 u_resolution;
uniform float u_gain;
out vec4 colour;
void main() {
    colour = vec4(fract(u_time), u_resolution == vec2(16.0, 8.0) ? 1.0 : 0.0, u_gain, 1.0);
}
)";

int channel(const fs::path& frame, int c) {
    auto image = load_image(frame);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : format_diagnostic(image.error()));
    if (!image) return -1;
    return image->pixels[static_cast<std::size_t>((4 * image->width + 8) * image->channels + c)];
}

// The toy on a fullscreen quad, 16×8, two frames 0.25 s apart; `technique_keys` are more keys of
// the technique (before its pass).
std::string manifest(const std::string& technique_keys) {
    return "[scene.mesh]\nkind = \"fullscreen_quad\"\n[[technique]]\nname = \"toy\"\ncolor = \"legacy\"\n" +
           technique_keys +
           "[[technique.pass]]\nvertex = \"quad.vert\"\nfragment = \"toy.frag\"\n"
           "[replay]\nsize = [16, 8]\nframes = 2\ntime_step = 0.25\n";
}

TEST_F(ConventionalNames, GlslViewerNamesBindThemselvesAndTheUnfedOneIsToldItsLine) {
    write("quad.vert", k_vertex);
    write("toy.frag", k_fragment);
    write("workspace.toml", manifest(""));
    RunResult r = run_tamarin("replay " + quoted(m_dir) + " --out " + quoted(m_dir / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // u_gain has no source, and the warning says what to write.
    EXPECT_NE(r.output.find("active uniform 'u_gain' has no source"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("under [technique.uniforms], u_gain = 1.0"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("'u_time' has no source"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("'u_resolution' has no source"), std::string::npos) << r.output;
    // Frame 1 is at 0.25 s: u_time reached the shader, as did the frame's size.
    EXPECT_EQ(channel(m_dir / "out/toy/frame_0000.png", 0), 0);
    EXPECT_NEAR(channel(m_dir / "out/toy/frame_0001.png", 0), 64, 1);
    EXPECT_EQ(channel(m_dir / "out/toy/frame_0001.png", 1), 255);
    EXPECT_EQ(channel(m_dir / "out/toy/frame_0001.png", 2), 0);

    // An explicit line wins: u_time given a value is that value at every frame.
    write("workspace.toml", manifest("uniforms = { u_time = 0.5, u_gain = 1.0 }\n"));
    r = run_tamarin("replay " + quoted(m_dir) + " --out " + quoted(m_dir / "out2"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("has no source"), std::string::npos) << r.output;
    EXPECT_NEAR(channel(m_dir / "out2/toy/frame_0001.png", 0), 128, 1);
    EXPECT_EQ(channel(m_dir / "out2/toy/frame_0001.png", 2), 255);
}

// Shadertoy's names are conventional names too: a shader reading iTime and iResolution in an
// ordinary workspace (no `shadertoy = true`) gets them fed, as glslViewer's are.
TEST_F(ConventionalNames, ShadertoysNamesBindThemselvesInAnyWorkspace) {
    write("quad.vert", k_vertex);
    write("toy.frag", R"(#version 450 core
uniform float iTime;
uniform vec3 iResolution;
out vec4 colour;
void main() { colour = vec4(fract(iTime), iResolution == vec3(16.0, 8.0, 1.0) ? 1.0 : 0.0, 0.0, 1.0); }
)");
    write("workspace.toml", manifest(""));
    RunResult r = run_tamarin("replay " + quoted(m_dir) + " --out " + quoted(m_dir / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("has no source"), std::string::npos) << r.output;
    EXPECT_NEAR(channel(m_dir / "out/toy/frame_0001.png", 0), 64, 1);
    EXPECT_EQ(channel(m_dir / "out/toy/frame_0001.png", 1), 255);
}

}  // namespace
}  // namespace tamarin::testing
