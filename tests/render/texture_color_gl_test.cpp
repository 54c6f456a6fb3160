// Texture colour spaces: a normal map stored as a plain 8-bit PNG lights a plane exactly as the
// same (8-bit quantised) normals computed in the shader, once the workspace says it is data;
// decoded as sRGB colour (the default for 8-bit colour) it bends them. A normal map's mip levels
// are unit vectors, as GL's averaged levels are not.
#include <gtest/gtest.h>

#include <cmath>

#include "headless_gl.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_side = 8;

// The tangent-space normal of texel (i, j), j counted from the bottom (GL's t).
glm::dvec3 bump(int i, int j) { return glm::normalize(glm::dvec3((i - 3.5) / 4.0, (j - 3.5) / 4.0, 1.0)); }

Image normal_map_png() {
    Image image = make_image(k_side, k_side, 3, PixelType::u8, ColorEncoding::srgb);  // as any paint program saves it
    for (int r = 0; r < k_side; ++r)
        for (int i = 0; i < k_side; ++i) {
            const glm::dvec3 n = bump(i, k_side - 1 - r);  // rows are stored top first
            for (int c = 0; c < 3; ++c)
                image.pixels[static_cast<std::size_t>((r * k_side + i) * 3 + c)] =
                    static_cast<std::uint8_t>(std::lround((n[c] * 0.5 + 0.5) * 255.0));
        }
    return image;
}

const char* k_vert = R"(#version 450 core
in vec3 a_position;
in vec2 a_texcoord;
uniform mat4 u_model_view_projection;
out vec2 v_uv;
void main() { v_uv = a_texcoord; gl_Position = u_model_view_projection * vec4(a_position, 1.0); }
)";
// Both shaders light the same texel's normal with the same light; one reads it from the map,
// the other computes it and rounds it to 8 bits as the PNG stores it.
const std::string k_common = R"(#version 450 core
in vec2 v_uv;
out vec4 colour;
ivec2 texel() { return clamp(ivec2(floor(v_uv * 8.0)), ivec2(0), ivec2(7)); }
vec4 lit(vec3 n) { return vec4(vec3(max(dot(normalize(n), normalize(vec3(0.3, 0.5, 1.0))), 0.0)), 1.0); }
)";
const std::string k_sampled = k_common + R"(uniform sampler2D normals;
void main() { colour = lit(texelFetch(normals, texel(), 0).xyz * 2.0 - 1.0); }
)";
const std::string k_analytic = k_common + R"(void main() {
    vec3 n = normalize(vec3((vec2(texel()) - 3.5) / 4.0, 1.0));
    colour = lit(round((n * 0.5 + 0.5) * 255.0) / 255.0 * 2.0 - 1.0);
}
)";

class TextureColor : public testing::HeadlessGl {
protected:
    std::unique_ptr<WorkspaceRenderer> build(const std::string& techniques) {
        m_folder.write("workspace.toml", "[scene.mesh]\nkind = \"plane\"\n[scene.transform]\nrotate = [90, 0, 0]\n"
                                         "[scene.camera]\neye = [0, 0, 2.5]\n" + techniques + "[replay]\nsize = [64, 64]\n");
        auto workspace = load_workspace(m_folder.path());
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        if (!workspace) return nullptr;
        auto plan = plan_workspace(std::move(*workspace), m_plugins, ShaderLibrary::default_library(), "");
        EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format_diagnostic(plan.error()));
        if (!plan) return nullptr;
        return WorkspaceRenderer::create(std::move(*plan), 64, 64, FramePrecision::srgb8, m_report);
    }
    static std::string technique(const std::string& name, const std::string& fragment, const std::string& more = "") {
        return "[[technique]]\nplugin = \"basic_texture\"\nname = \"" + name + "\"\nvertex = \"n.vert\"\nfragment = \"" +
               fragment + "\"\n" + more;
    }
    testing::TempFolder m_folder{"tamarin_texture_color_"};
    PluginRegistry m_plugins{{fs::path(TAMARIN_PLUGIN_DIR)}, nullptr};
    Diagnostics m_report;
};

TEST_F(TextureColor, ANormalMapDeclaredAsDataLightsExactlyAsTheAnalyticNormals) {
    ASSERT_TRUE(save_image(normal_map_png(), m_folder.path() / "bumps.png").ok());
    m_folder.write("n.vert", k_vert);
    m_folder.write("sampled.frag", k_sampled);
    m_folder.write("analytic.frag", k_analytic);
    auto renderer = build(technique("analytic", "analytic.frag") +
                          technique("as_data", "sampled.frag",
                                    "[technique.textures]\nnormals = { file = \"bumps.png\", data = \"normal\" }\n") +
                          technique("as_linear", "sampled.frag",
                                    "[technique.textures]\nnormals = { file = \"bumps.png\", color = \"linear\" }\n") +
                          technique("as_colour", "sampled.frag", "[technique.textures]\nnormals = \"bumps.png\"\n"));
    ASSERT_NE(renderer, nullptr);
    auto analytic = renderer->render_image(0, {});
    auto as_data = renderer->render_image(1, {});
    auto as_linear = renderer->render_image(2, {});
    auto as_colour = renderer->render_image(3, {});
    ASSERT_TRUE(analytic.ok() && as_data.ok() && as_linear.ok() && as_colour.ok());
    // The same 8-bit values through the same arithmetic: identical pixels (0 tolerance).
    for (const Image* image : {&*as_data, &*as_linear}) {
        auto c = compare_images(*image, *analytic, 0.0);
        ASSERT_TRUE(c.ok());
        EXPECT_EQ(c->failing_pixels, 0u) << "max error " << c->max_error * 255.0 << "/255";
    }
    // Decoded as sRGB colour the normals bend: most of the plane is lit visibly differently.
    auto bent = compare_images(*as_colour, *analytic, 4.0 / 255.0);
    ASSERT_TRUE(bent.ok());
    EXPECT_GT(bent->failing_pixels, bent->pixel_count / 4) << "max error " << bent->max_error;
}

TEST_F(TextureColor, NormalMapMipLevelsAreUnitVectors) {
    // A ridge of alternating normals: the mean of the encoded values is a short vector.
    Image ridge = make_image(4, 4, 4, PixelType::u8, ColorEncoding::linear);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const glm::dvec3 n = glm::normalize(glm::dvec3(x % 2 ? 0.8 : -0.8, y % 2 ? 0.3 : -0.1, 0.5));
            std::uint8_t* t = &ridge.pixels[static_cast<std::size_t>((y * 4 + x) * 4)];
            for (int c = 0; c < 3; ++c) t[c] = static_cast<std::uint8_t>(std::lround((n[c] + 1.0) * 127.5));
            t[3] = 255;
        }
    const auto level_lengths = [&](bool normal_map) {
        const gl::Texture texture = upload_texture_2d(ridge, SamplerState{}, normal_map);
        std::vector<double> lengths;
        for (int level = 1; level <= 2; ++level) {
            const int side = 4 >> level;
            std::vector<std::uint8_t> texels(static_cast<std::size_t>(side * side * 4));
            glGetTextureImage(texture.name(), level, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(texels.size()),
                              texels.data());
            for (std::size_t i = 0; i < texels.size(); i += 4)
                lengths.push_back(glm::length(glm::dvec3(texels[i], texels[i + 1], texels[i + 2]) / 127.5 - 1.0));
        }
        return lengths;
    };
    // One 8-bit step of each component moves the length by at most √3/127.5 ≈ 0.014.
    for (const double length : level_lengths(true)) EXPECT_NEAR(length, 1.0, 0.014);
    // The driver's averages are what a normal map must not get: far shorter than 1.
    for (const double length : level_lengths(false)) EXPECT_LT(length, 0.8);
}

}  // namespace
}  // namespace tamarin
