// Uniform blocks set from the manifest by member name ([technique.blocks.Lights]): the host
// lays each value where the program's reflection says (std140 here), so vec3 arrays (16-byte
// stride), mat3 (three 16-byte columns) and nested structs arrive exactly. A shader writes
// every member's components to pixels of a float frame, one float a pixel, read back exactly.
#include <gtest/gtest.h>

#include <vector>

#include "headless_gl.h"
#include "plan_folder.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

constexpr int k_size = 64;

const char* k_fullscreen_vert = R"(#version 450 core
in vec3 a_position;
void main() { gl_Position = vec4(a_position.xy, 0.0, 1.0); }
)";

// Pixel i (x + 64 y) shows value i of the block, in the order the test lists them.
const char* k_block_frag = R"(#version 450 core
struct Inner { vec2 b; float c[2]; };
struct S { vec3 a; Inner inner; mat3 m; };
layout(std140) uniform Lights { vec3 colour[3]; mat3 m; S s; ivec2 counts; S arr[2]; } lights;
out vec4 result;
void main() {
    float v[40];
    for (int k = 0; k < 3; ++k) for (int c = 0; c < 3; ++c) v[3 * k + c] = lights.colour[k][c];
    for (int k = 0; k < 3; ++k) for (int c = 0; c < 3; ++c) v[9 + 3 * k + c] = lights.m[k][c];
    for (int c = 0; c < 3; ++c) v[18 + c] = lights.s.a[c];
    v[21] = lights.s.inner.b.x; v[22] = lights.s.inner.b.y;
    v[23] = lights.s.inner.c[0]; v[24] = lights.s.inner.c[1];
    for (int k = 0; k < 3; ++k) for (int c = 0; c < 3; ++c) v[25 + 3 * k + c] = lights.s.m[k][c];
    v[34] = float(lights.counts.x); v[35] = float(lights.counts.y);
    for (int c = 0; c < 3; ++c) v[36 + c] = lights.arr[1].a[c];
    v[39] = lights.arr[1].inner.c[1] + lights.arr[0].a.x;
    const int i = int(gl_FragCoord.x) + 64 * int(gl_FragCoord.y);
    result = vec4(i < 40 ? v[i] : 0.0, 0.0, 0.0, 1.0);
}
)";

const char* k_block_values = R"(
[technique.blocks.Lights]
colour = [[0.1, 0.2, 0.3], [1.5, -2.25, 3.125], [0.001, 7, -0.0625]]
m = [[1.1, 2.2, 3.3], [4.4, 5.5, 6.6], [7.7, 8.8, 9.9]]
s = { a = [0.7, 0.8, 0.9], inner = { b = [11.5, -12.5], c = [13.25, 14.75] }, m = [[21, 22, 23], [24, 25, 26], [27, 28, 29]] }
counts = [-7, 12345]
arr = [{ a = [0, 0, 0] }, { a = [0.3333333333333333, 31, 32], inner = { c = [0, 33.5] } }]
"colour[1]" = [1.5, -2.25, 3.125]
)";

class UniformBlocks : public testing::HeadlessGl {
protected:
    // The first error or warning of loading, planning or building, or "" with the frame in m_image.
    std::string render(const std::string& frag, const std::string& blocks) {
        m_folder.write("f.vert", k_fullscreen_vert);
        m_folder.write("b.frag", frag);
        m_folder.write("workspace.toml", "[[technique]]\nname = \"t\"\n[[technique.pass]]\nvertex = \"f.vert\"\n"
                                         "fragment = \"b.frag\"\ngeometry = \"fullscreen\"\n" +
                                             blocks + "[replay]\nsize = [64, 64]\n");
        auto built = testing::build_folder(m_folder.path(), k_size, FramePrecision::float32, Severity::warning);
        if (!built.renderer) return built.first_problem;
        auto image = built.renderer->render_image(0, {});
        if (!image) return format_diagnostic(image.error());
        m_image = std::move(*image);
        return "";
    }
    float value(int i) const {  // pixel i from the bottom-left, as gl_FragCoord counts
        const int x = i % k_size, y = i / k_size;
        const auto* p = reinterpret_cast<const float*>(m_image.pixels.data());
        return p[(static_cast<std::size_t>(m_image.height - 1 - y) * m_image.width + x) * m_image.channels];
    }
    std::string manifest() const { return (m_folder.path() / "workspace.toml").string(); }
    testing::TempFolder m_folder;
    Image m_image;
};

TEST_F(UniformBlocks, Vec3ArraysMat3AndNestedStructsArriveExactly) {
    ASSERT_EQ(render(k_block_frag, k_block_values), "");
    const std::vector<double> expected = {
        0.1,  0.2,  0.3,  1.5,   -2.25, 3.125, 0.001, 7,  -0.0625,  // colour[3]
        1.1,  2.2,  3.3,  4.4,   5.5,   6.6,   7.7,   8.8, 9.9,     // m, by columns
        0.7,  0.8,  0.9,                                            // s.a
        11.5, -12.5, 13.25, 14.75,                                  // s.inner.b, s.inner.c
        21,   22,   23,   24,    25,    26,    27,    28, 29,       // s.m
        -7,   12345,                                                // counts
        0.3333333333333333, 31, 32,                                 // arr[1].a
        33.5};                                                      // arr[1].inner.c[1] + arr[0].a.x
    for (int i = 0; i < static_cast<int>(expected.size()); ++i)
        EXPECT_EQ(value(i), static_cast<float>(expected[static_cast<std::size_t>(i)])) << "value " << i;
}

TEST_F(UniformBlocks, AMemberTheBlockLacksGetsTheNearestNameAtItsLine) {
    const std::string error = render(k_block_frag, "[technique.blocks.Lights]\ncolor = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n");
    EXPECT_EQ(error.rfind(manifest() + ":8:1: error: uniform block 'Lights' in ", 0), 0u) << error;
    EXPECT_NE(error.find("has no member 'color'; did you mean 'colour'?"), std::string::npos) << error;
}

TEST_F(UniformBlocks, AValueOfTheWrongSizeIsAnError) {
    const std::string short_array = render(k_block_frag, "[technique.blocks.Lights]\ncolour = [[1, 0, 0], [0, 1, 0]]\n");
    EXPECT_EQ(short_array.rfind(manifest() + ":8:1: error: uniform 'Lights.colour' is a vec3[3]", 0), 0u) << short_array;
    EXPECT_NE(short_array.find("expected 9 numbers"), std::string::npos) << short_array;
    const std::string element = render(k_block_frag, "[technique.blocks.Lights]\n\"colour[1]\" = [1, 2]\n");
    EXPECT_NE(element.find(":8:1: error: uniform 'Lights.colour[1]' is a vec3"), std::string::npos) << element;
    const std::string outside = render(k_block_frag, "[technique.blocks.Lights]\n\"colour[3]\" = [1, 2, 3]\n");
    EXPECT_NE(outside.find("'colour[3]' is outside colour's 3 elements"), std::string::npos) << outside;
}

TEST_F(UniformBlocks, ABlockNoProgramHasIsAWarningWithTheNearestName) {
    const std::string error = render(k_block_frag, std::string(k_block_values) + "[technique.blocks.Light]\nx = 1\n");
    EXPECT_EQ(error, manifest() + ":15:19: warning: no pass's program has a uniform block 'Light'; did you mean 'Lights'?");
}

}  // namespace
}  // namespace tamarin
