// Geometry as data: vertices, indices and the primitive written in workspace.toml, drawn through
// an orthographic camera. Pixel-exact checks are possible because ortho = "pixels" puts pixel
// centres at (x + 0.5, y + 0.5), never on a primitive's edge, so GL's rasterisation rules leave
// no pixel in doubt; a float frame stores what the shader wrote without rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

#include "headless_gl.h"
#include "plan_folder.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_size = 64;

const char* k_flat_vert = R"(#version 450 core
in vec2 a_position;
uniform mat4 u_model_view_projection;
void main() { gl_Position = u_model_view_projection * vec4(a_position, 0.0, 1.0); }
)";
const char* k_white_frag = R"(#version 450 core
out vec4 colour;
void main() { colour = vec4(1.0); }
)";

class MeshData : public testing::HeadlessGl {
protected:
    // Renders `scene` (TOML from [scene.mesh] on) with one pass of p.vert/p.frag into a float
    // frame of k_size × k_size; empty on failure.
    // `technique` is added to the [[technique]] table; the diagnostics go to m_report, and a
    // warning fails the test unless `warnings_expected`.
    Image render(const std::string& scene, const std::string& vert = k_flat_vert,
                 const std::string& frag = k_white_frag, const std::string& technique = "",
                 bool warnings_expected = false) {
        m_folder.write("p.vert", vert);
        m_folder.write("p.frag", frag);
        m_folder.write("workspace.toml",
                       scene + "\n[[technique]]\nname = \"t\"\n" +
                           (vert.find("u_model_view_projection") != std::string::npos
                                ? "semantics = { u_model_view_projection = \"model_view_projection\" }\n"
                                : "") +
                           technique + "[[technique.pass]]\nvertex = \"p.vert\"\nfragment = \"p.frag\"\ncull = \"none\"\n"
                               "[replay]\nsize = [64, 64]\nalpha = true\n");
        auto plan = testing::plan_folder_without_plugins(m_folder.path());
        if (!plan) return {};
        m_report = Diagnostics{};
        auto renderer = WorkspaceRenderer::create(std::move(*plan), k_size, k_size, FramePrecision::float32, m_report);
        for (const auto& d : m_report) {
            if (warnings_expected) continue;
            EXPECT_NE(d.severity, Severity::warning) << format_diagnostic(d);
        }
        if (!renderer) return {};
        auto image = renderer->render_image(0, {});
        EXPECT_TRUE(image.ok());
        return image.ok() ? *image : Image{};
    }
    // Channel c of pixel (x, y), y counted from the bottom as GL does.
    static float at(const Image& image, int x, int y, int c = 0) {
        const auto* p = reinterpret_cast<const float*>(image.pixels.data());
        return p[(static_cast<std::size_t>(image.height - 1 - y) * image.width + x) * image.channels + c];
    }
    // The pixels whose red channel is not the clear colour's 0.
    static std::set<std::pair<int, int>> lit(const Image& image) {
        std::set<std::pair<int, int>> out;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                if (at(image, x, y) != 0.0f) out.insert({x, y});
        return out;
    }
    static std::set<std::pair<int, int>> rectangle(int x0, int y0, int x1, int y1) {
        std::set<std::pair<int, int>> out;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) out.insert({x, y});
        return out;
    }
    testing::TempFolder m_folder{"tamarin_mesh_data_"};
    Diagnostics m_report;
};

constexpr const char* k_pixels = "[scene.camera]\northo = \"pixels\"\n";

TEST_F(MeshData, PointsAtPixelCentresUnderAPixelCameraLightExactlyThosePixels) {
    const Image image = render(std::string(k_pixels) + R"(
[scene.mesh]
primitive = "points"
[scene.mesh.attributes]
a_position = { type = "vec2", data = [[0.5, 0.5], [63.5, 0.5], [0.5, 63.5], [63.5, 63.5], [10.5, 20.5], [33.5, 7.5]] }
)");
    ASSERT_FALSE(image.empty());
    const std::set<std::pair<int, int>> expected = {{0, 0}, {63, 0}, {0, 63}, {63, 63}, {10, 20}, {33, 7}};
    EXPECT_EQ(lit(image), expected);
}

TEST_F(MeshData, IntegerAttributesArriveExactly) {
    // Each point writes one 32-bit word as its four bytes (red = low byte … alpha = high byte):
    // row 0 the int, rows 1 and 2 the uvec2's components. 2147483647 and 16777217 (2^24 + 1)
    // have no float of their own, so a float path would change their low bytes.
    const char* vert = R"(#version 450 core
in vec2 a_position;
in int a_signed;
in uvec2 a_unsigned;
uniform mat4 u_model_view_projection;
flat out uvec3 v_words;
void main() {
    v_words = uvec3(uint(a_signed), a_unsigned);
    gl_Position = u_model_view_projection * vec4(a_position, 0.0, 1.0);
}
)";
    const char* frag = R"(#version 450 core
flat in uvec3 v_words;
out vec4 colour;
vec4 bytes(uint w) { return vec4(w & 255u, (w >> 8) & 255u, (w >> 16) & 255u, w >> 24) / 255.0; }
void main() { colour = bytes(v_words[int(gl_FragCoord.y)]); }
)";
    const std::int64_t signed_values[] = {2147483647, -2147483648ll, 16777217, -1};
    const std::uint32_t unsigned_values[][2] = {{4294967295u, 0xDEADBEEFu}, {16777217u, 0u}, {1u, 0x80000000u}, {2147483647u, 3u}};
    std::string positions, signed_data, unsigned_data;
    for (int i = 0; i < 4; ++i)
        for (int row = 0; row < 3; ++row) {
            positions += "[" + std::to_string(i) + ".5, " + std::to_string(row) + ".5], ";
            signed_data += std::to_string(signed_values[i]) + ", ";
            unsigned_data += "[" + std::to_string(unsigned_values[i][0]) + ", " + std::to_string(unsigned_values[i][1]) + "], ";
        }
    const Image image = render(std::string(k_pixels) + "[scene.mesh]\nprimitive = \"points\"\n[scene.mesh.attributes]\n" +
                                   "a_position = { type = \"vec2\", data = [" + positions + "] }\n" +
                                   "a_signed = { type = \"int\", data = [" + signed_data + "] }\n" +
                                   "a_unsigned = { type = \"uvec2\", data = [" + unsigned_data + "] }\n",
                               vert, frag);
    ASSERT_FALSE(image.empty());
    ASSERT_EQ(image.channels, 4);
    const auto word = [&](int x, int y) {
        std::uint32_t w = 0;
        for (int c = 0; c < 4; ++c) w |= static_cast<std::uint32_t>(std::lround(at(image, x, y, c) * 255.0f)) << (8 * c);
        return w;
    };
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(word(i, 0), static_cast<std::uint32_t>(signed_values[i])) << "int of vertex " << i;
        EXPECT_EQ(word(i, 1), unsigned_values[i][0]) << "uvec2.x of vertex " << i;
        EXPECT_EQ(word(i, 2), unsigned_values[i][1]) << "uvec2.y of vertex " << i;
    }
}

// One rectangle, pixels [8, 40) × [8, 24), as each primitive spells it.
TEST_F(MeshData, EveryTrianglePrimitiveOfTheSameQuadCoversTheSameRectangle) {
    const auto quad = rectangle(8, 8, 40, 24);
    const std::pair<const char*, const char*> spellings[] = {
        {"triangles", "[[8, 8], [40, 8], [40, 24], [8, 8], [40, 24], [8, 24]]"},
        {"triangle_strip", "[[8, 8], [40, 8], [8, 24], [40, 24]]"},
        {"triangle_fan", "[[8, 8], [40, 8], [40, 24], [8, 24]]"},
    };
    for (const auto& [primitive, data] : spellings) {
        const Image image = render(std::string(k_pixels) + "[scene.mesh]\nprimitive = \"" + primitive +
                                   "\"\n[scene.mesh.attributes]\na_position = { type = \"vec2\", data = " + data + " }\n");
        ASSERT_FALSE(image.empty()) << primitive;
        EXPECT_EQ(lit(image), quad) << primitive;
    }
}

TEST_F(MeshData, IndicesPickAndReorderTheVertices) {
    // The corners listed out of order; the indices put the two triangles back together.
    const std::string corners = std::string(k_pixels) + "[scene.mesh]\n";
    const std::string attributes =
        "[scene.mesh.attributes]\na_position = { type = \"vec2\", data = [[40, 24], [8, 8], [8, 24], [40, 8]] }\n";
    const Image whole = render(corners + "indices = [1, 3, 0, 1, 0, 2]\n" + attributes);
    ASSERT_FALSE(whole.empty());
    EXPECT_EQ(lit(whole), rectangle(8, 8, 40, 24));
    // Only the first triangle, (8, 8), (40, 8), (40, 24): the pixels whose centres lie below
    // its diagonal y − 8 = (x − 8) / 2 (no centre lies on it).
    const Image half = render(corners + "indices = [1, 3, 0]\n" + attributes);
    ASSERT_FALSE(half.empty());
    std::set<std::pair<int, int>> below;
    for (const auto& [x, y] : rectangle(8, 8, 40, 24))
        if (y + 0.5 - 8.0 < (x + 0.5 - 8.0) / 2.0) below.insert({x, y});
    EXPECT_EQ(lit(half), below);
    // Points through an index list: the vertices named, not the ones before them in the list.
    const Image points = render(std::string(k_pixels) + "[scene.mesh]\nprimitive = \"points\"\nindices = [3, 1, 3]\n"
                                "[scene.mesh.attributes]\na_position = { type = \"vec2\", data = "
                                "[[0.5, 0.5], [5.5, 6.5], [7.5, 8.5], [9.5, 10.5]] }\n");
    ASSERT_FALSE(points.empty());
    EXPECT_EQ(lit(points), (std::set<std::pair<int, int>>{{5, 6}, {9, 10}}));
}

TEST_F(MeshData, LinePrimitivesJoinTheirVerticesAsGLDefines) {
    // (4.5, 10.5) → (60.5, 10.5) → (60.5, 50.5): a row and a column of pixel centres.
    const std::string path = "[[4.5, 10.5], [60.5, 10.5], [60.5, 50.5]]";
    const auto draw = [&](const char* primitive, const std::string& data) {
        return render(std::string(k_pixels) + "[scene.mesh]\nprimitive = \"" + primitive +
                      "\"\n[scene.mesh.attributes]\na_position = { type = \"vec2\", data = " + data + " }\n");
    };
    const Image strip = draw("line_strip", path);
    const Image loop = draw("line_loop", path);
    const Image pairs = draw("lines", "[[4.5, 10.5], [60.5, 10.5], [60.5, 20.5], [60.5, 50.5]]");
    ASSERT_FALSE(strip.empty() || loop.empty() || pairs.empty());
    // The segments' inner pixels (GL's diamond-exit rule decides only the end pixels).
    for (int x = 5; x < 60; ++x) EXPECT_NE(at(strip, x, 10), 0.0f) << x;
    for (int y = 11; y < 50; ++y) EXPECT_NE(at(strip, 60, y), 0.0f) << y;
    for (const auto& [x, y] : lit(strip)) EXPECT_TRUE(y == 10 || x == 60) << x << ", " << y;
    // The loop closes back to the start through (32.5, 30.5), a pixel centre; the strip does not.
    EXPECT_EQ(at(strip, 32, 30), 0.0f);
    EXPECT_NE(at(loop, 32, 30), 0.0f);
    // Separate lines leave the gap between their segments (rows 11 … 19 of column 60) empty.
    for (int y = 11; y < 20; ++y) EXPECT_EQ(at(pairs, 60, y), 0.0f) << y;
    for (int y = 21; y < 50; ++y) EXPECT_NE(at(pairs, 60, y), 0.0f) << y;
}

TEST_F(MeshData, AnOrthographicBoxMapsItsUnitsOntoTheFrame) {
    // [−1, 3] × [0, 2] onto 64 × 64 pixels: 16 pixels per unit across, 32 up; the origin at
    // pixel (16, 0).
    const Image image = render(R"(
[scene.camera]
projection = "orthographic"
ortho = [-1, 3, 0, 2]
[scene.mesh]
primitive = "triangle_fan"
[scene.mesh.attributes]
a_position = { type = "vec2", data = [[0, 0.5], [2, 0.5], [2, 1.5], [0, 1.5]] }
)");
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(lit(image), rectangle(16, 16, 48, 48));
}

TEST_F(MeshData, ATechniqueMapsAnotherInputNameToAnAttribute) {
    // A shader written for RenderMonkey reads rm_Vertex; the workspace's a_position feeds it.
    const char* vert = R"(#version 450 core
in vec2 rm_Vertex;
uniform mat4 u_model_view_projection;
void main() { gl_Position = u_model_view_projection * vec4(rm_Vertex, 0.0, 1.0); }
)";
    const std::string points = std::string(k_pixels) + "[scene.mesh]\nprimitive = \"points\"\n[scene.mesh.attributes]\n"
                               "a_position = { type = \"vec2\", data = [[3.5, 4.5], [60.5, 2.5]] }\n";
    const Image image = render(points, vert, k_white_frag, "attributes = { rm_Vertex = \"a_position\" }\n");
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(lit(image), (std::set<std::pair<int, int>>{{3, 4}, {60, 2}}));
}

TEST_F(MeshData, AnIntegerInputIsNotFedFromAFloatAttribute) {
    // Bound, the float's bits would arrive as an integer; so it is left unbound (GL's default
    // of 0 for an integer input) and the mismatch is a warning naming both types.
    const char* vert = R"(#version 450 core
in vec2 a_position;
in ivec2 a_cell;
uniform mat4 u_model_view_projection;
flat out ivec2 v_cell;
void main() { v_cell = a_cell; gl_Position = u_model_view_projection * vec4(a_position, 0.0, 1.0); }
)";
    const char* frag = R"(#version 450 core
flat in ivec2 v_cell;
out vec4 colour;
void main() { colour = vec4(v_cell == ivec2(0) ? 1.0 : 0.5, 0.0, 0.0, 1.0); }
)";
    const Image image = render(std::string(k_pixels) + "[scene.mesh]\nprimitive = \"points\"\n[scene.mesh.attributes]\n"
                               "a_position = { type = \"vec2\", data = [[3.5, 4.5]] }\n"
                               "a_cell = { type = \"vec2\", data = [[7, 9]] }\n",
                               vert, frag, "", true);
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(at(image, 3, 4), 1.0f);
    bool warned = false;
    for (const auto& d : m_report)
        warned |= d.severity == Severity::warning &&
                  d.message == "active input 'a_cell' is ivec2 but the mesh's attribute 'a_cell' is vec2; integer and "
                               "float attributes do not convert, so it is not bound";
    EXPECT_TRUE(warned);
}

TEST_F(MeshData, FullscreenKindsCoverTheFrameWithTexcoordsFromCornerToCorner) {
    const char* vert = R"(#version 450 core
in vec3 a_position;
in vec2 a_texcoord;
out vec2 v_uv;
void main() { v_uv = a_texcoord; gl_Position = vec4(a_position, 1.0); }
)";
    const char* frag = R"(#version 450 core
in vec2 v_uv;
out vec4 colour;
void main() { colour = vec4(v_uv, 1.0, 1.0); }
)";
    for (const char* kind : {"fullscreen", "fullscreen_quad"}) {
        const Image image = render(std::string("[scene.mesh]\nkind = \"") + kind + "\"\n", vert, frag);
        ASSERT_FALSE(image.empty()) << kind;
        EXPECT_EQ(lit(image).size(), static_cast<std::size_t>(k_size * k_size)) << kind;
        // Interpolated at pixel centres: u = (x + 0.5) / 64, to float rounding.
        for (const auto& [x, y] : {std::pair{0, 0}, {63, 0}, {17, 40}, {63, 63}}) {
            EXPECT_NEAR(at(image, x, y, 0), (x + 0.5) / k_size, 1e-5) << kind;
            EXPECT_NEAR(at(image, x, y, 1), (y + 0.5) / k_size, 1e-5) << kind;
            EXPECT_EQ(at(image, x, y, 2), 1.0f) << kind;
        }
    }
}

}  // namespace
}  // namespace tamarin
