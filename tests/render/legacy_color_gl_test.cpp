// Legacy colour is a plain GL context's colour. The same GLSL 1.10 shaders, the same 8-bit
// texture and the same clear colour are drawn twice on this driver: by Tamarin (a technique
// whose passes are workspace data, in the colour mode its GLSL version picks) and by the raw
// GL renderer below, which shares nothing with the renderer under test but the mesh's
// vertices: an RGBA8 framebuffer, GL_FRAMEBUFFER_SRGB off, an RGBA8 texture of the stored
// bytes, glBlendFunc. The pixels must be identical: the stored byte is what the shader wrote,
// the clear colour 0.502 is stored as 128, the texture is sampled as stored, and blending runs
// on stored values. In linear colour every one of these differs.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "headless_gl.h"
#include "plain_gl.h"
#include "plan_folder.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_size = 64;

// No #version: GLSL 1.10, as RenderMonkey and the thesis wrote it.
const char* k_vert = R"(attribute vec3 a_position;
attribute vec2 a_texcoord;
varying vec2 v_uv;
void main() {
    v_uv = a_texcoord;
    gl_Position = vec4(a_position.x * 0.8, -a_position.z * 0.8, 0.0, 1.0);
}
)";
const char* k_frag = R"(uniform sampler2D tex;
varying vec2 v_uv;
void main() {
    vec4 t = texture2D(tex, v_uv);
    gl_FragColor = vec4(t.rgb * vec3(0.8, 0.5, 1.0) + 0.1, 0.6);
}
)";

constexpr float k_clear[4] = {0.502f, 0.25f, 0.75f, 1.0f};

std::string manifest(const std::string& color) {
    return "[scene]\nclear_color = [0.502, 0.25, 0.75, 1.0]\n"
           "[scene.mesh]\nkind = \"plane\"\nsegments = 4\n"
           "[[technique]]\nname = \"legacy\"\n" + color +
           "textures = { tex = { generate = \"checker\", size = 64, cells = 4, filter = \"nearest\" } }\n"
           "[[technique.pass]]\nvertex = \"legacy.vert\"\nfragment = \"legacy.frag\"\n"
           "cull = \"none\"\ndepth = \"off\"\nblend = \"alpha\"\n"
           "[replay]\nsize = [64, 64]\n";
}

// The plain-GL rendering of the same draw, read back top row first.
Image raw_gl_render(const Mesh& mesh, const Image& checker) {
    testing::PlainGl gl(k_size, k_size, k_clear);
    gl.texture_2d(GL_TEXTURE0, checker, GL_NEAREST);  // the checker's bytes as stored
    gl.use_program(k_vert, k_frag, {{0, "a_position"}, {1, "a_texcoord"}});
    glUniform1i(gl.uniform("tex"), 0);
    std::vector<float> positions, texcoords;
    for (const Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        texcoords.insert(texcoords.end(), {v.texcoord.x, v.texcoord.y});
    }
    gl.attribute(0, 3, positions);
    gl.attribute(1, 2, texcoords);
    gl.element_buffer(mesh.indices);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_BLEND);
    return gl.read();
}

class LegacyColor : public testing::HeadlessGl {
protected:
    // Tamarin's rendering of the manifest; `mode` receives the plan's resolved colour mode.
    Image tamarin_render(const std::string& color_line, ColorMode& mode,
                         FramePrecision precision = FramePrecision::srgb8) {
        m_folder.write("legacy.vert", k_vert);
        m_folder.write("legacy.frag", k_frag);
        m_folder.write("workspace.toml", manifest(color_line));
        auto plan = testing::plan_folder_without_plugins(m_folder.path());
        if (!plan) return {};
        mode = plan->techniques[0].color;
        Diagnostics report;
        auto renderer = WorkspaceRenderer::create(std::move(*plan), k_size, k_size, precision, report);
        for (const auto& d : report) EXPECT_NE(d.severity, Severity::error) << format_diagnostic(d);
        if (!renderer) return {};
        auto image = renderer->render_image(0, {0, 0.0, 0.0});
        EXPECT_TRUE(image.ok());
        return image.ok() ? *image : Image{};
    }
    static Mesh plane() {
        MeshDesc desc;
        desc.kind = MeshKind::plane;
        desc.segments = 4;
        return build_mesh(desc);
    }
    testing::TempFolder m_folder{"tamarin_legacy_color_"};
};

TEST_F(LegacyColor, GlslOneTenDrawsExactlyAsAPlainGlContext) {
    ColorMode mode = ColorMode::linear;
    const Image tamarin = tamarin_render("", mode);
    EXPECT_EQ(mode, ColorMode::legacy) << "GLSL 1.10 shaders default to legacy colour";
    const Image raw = raw_gl_render(plane(), generate_checker(64, 4));
    ASSERT_FALSE(tamarin.empty());
    ASSERT_EQ(tamarin.pixels.size(), raw.pixels.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < raw.pixels.size(); ++i) differing += tamarin.pixels[i] != raw.pixels[i];
    EXPECT_EQ(differing, 0u) << "bytes differing from the plain GL rendering";
    // The clear colour's 0.502 is the byte 128, as RenderMonkey's .gdp files expect.
    EXPECT_EQ(tamarin.pixels[0], 128);
    // And something was drawn over it, from the texture and through the blend.
    std::size_t drawn = 0;
    for (std::size_t p = 0; p < raw.pixels.size() / 3; ++p) drawn += raw.pixels[p * 3] != 128;
    EXPECT_GT(drawn, raw.pixels.size() / 3 / 4);
}

TEST_F(LegacyColor, LinearColourOfTheSameShadersIsNotAPlainContexts) {
    ColorMode mode = ColorMode::legacy;
    const Image tamarin = tamarin_render("color = \"linear\"\n", mode);
    EXPECT_EQ(mode, ColorMode::linear);
    const Image raw = raw_gl_render(plane(), generate_checker(64, 4));
    ASSERT_EQ(tamarin.pixels.size(), raw.pixels.size());
    EXPECT_EQ(tamarin.pixels[0], 188);  // 0.502 encoded to sRGB
    std::size_t differing = 0;
    for (std::size_t i = 0; i < raw.pixels.size(); ++i) differing += tamarin.pixels[i] != raw.pixels[i];
    EXPECT_GT(differing, raw.pixels.size() / 2);
}

// A float (EXR) frame is linear light everywhere: a legacy frame's stored values are display
// values, so it is decoded, and its background is the linear value of byte 128's colour.
TEST_F(LegacyColor, AFloatFrameOfALegacyTechniqueIsLinearLight) {
    ColorMode mode = ColorMode::linear;
    const Image frame = tamarin_render("", mode, FramePrecision::float32);
    ASSERT_FALSE(frame.empty());
    ASSERT_EQ(frame.type, PixelType::f32);
    float first = 0.0f;
    std::memcpy(&first, frame.pixels.data(), sizeof first);
    EXPECT_NEAR(first, srgb_to_linear(k_clear[0]), 1e-4);
}

}  // namespace
}  // namespace tamarin
