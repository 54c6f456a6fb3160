// Hard cases that live in the host rather than in a shader function: periodic quantities the
// host reduces in double before they become floats.
#include <gtest/gtest.h>

#include <fstream>

#include "gl/program_builder.h"
#include "headless_gl.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"
#include "render/texture_library.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

class HardCases : public testing::HeadlessGl {
protected:

    void write(const std::string& name, const std::string& text) { std::ofstream(m_dir / name) << text; }

public:
    void write_file(const std::string& name, const std::string& text) { write(name, text); }
    const fs::path& folder() const { return m_dir; }

protected:

    std::unique_ptr<WorkspaceRenderer> build(const std::string& techniques) {
        write("workspace.toml", "[scene.mesh]\nkind = \"plane\"\n[scene.transform]\nrotate = [90, 0, 0]\n"
                                "[scene.camera]\neye = [0, 0, 2.5]\n" + techniques + "[replay]\nsize = [64, 64]\n");
        auto workspace = load_workspace(m_dir);
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        if (!workspace) return nullptr;
        PluginRegistry plugins({fs::path(TAMARIN_PLUGIN_DIR)}, nullptr);
        auto plan = plan_workspace(std::move(*workspace), plugins, ShaderLibrary::default_library(), "");
        EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format_diagnostic(plan.error()));
        if (!plan) return nullptr;
        Diagnostics report;
        auto renderer = WorkspaceRenderer::create(std::move(*plan), 64, 64, FramePrecision::srgb8, report);
        for (const auto& d : report) EXPECT_NE(d.severity, Severity::error) << format_diagnostic(d);
        return renderer;
    }

    testing::TempFolder m_folder{"tamarin_hard_"};
    const fs::path& m_dir = m_folder.path();
};


std::string checker_technique(const std::string& name, const std::string& offset) {
    return "[[technique]]\nplugin = \"basic_texture\"\nname = \"" + name +
           "\"\n[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 32, filter = \"nearest\" }\n"
           "[technique.uniforms]\nu_texcoord_offset = [" + offset + ", 0]\n";
}

TEST_F(HardCases, TextureOffsetsNear1e5AreReducedInDoubleUnderRepeat) {
    // A float holds 100000.25 only to 1/128: added in the shader, the checker's 256 texels
    // collapse onto 128 steps. Reduced modulo 1 in double first, it is exactly 0.25.
    auto renderer = build(checker_technique("near", "0.25") + checker_technique("far", "100000.25"));
    ASSERT_NE(renderer, nullptr);
    auto near = renderer->render_image(0, {0, 0.0, 0.0});
    auto far = renderer->render_image(1, {0, 0.0, 0.0});
    ASSERT_TRUE(near.ok() && far.ok());
    auto c = compare_images(*near, *far, 0.0);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->failing_pixels, 0u) << "max error " << c->max_error;
}

TEST_F(HardCases, UnreducedOffsetInFloatIsVisiblyWrong) {
    // The naive formulation, for contrast: a shader of the user's own adds a raw float offset
    // the host knows nothing about (no period), so it is converted to float as it is.
    write("raw.vert", "#version 450 core\nin vec3 a_position;\nin vec2 a_texcoord;\n"
                      "uniform mat4 u_model_view_projection;\nuniform vec2 u_raw_offset;\nout vec2 v_texcoord;\n"
                      "void main() { v_texcoord = a_texcoord + u_raw_offset;\n"
                      "  gl_Position = u_model_view_projection * vec4(a_position, 1.0); }\n");
    auto renderer = build(checker_technique("exact", "0.25") +
                          "[[technique]]\nplugin = \"basic_texture\"\nname = \"raw\"\nvertex = \"raw.vert\"\n"
                          "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 32, filter = \"nearest\" }\n"
                          "[technique.uniforms]\nu_raw_offset = [100000.25, 0]\n");
    ASSERT_NE(renderer, nullptr);
    auto exact = renderer->render_image(0, {0, 0.0, 0.0});
    auto raw = renderer->render_image(1, {0, 0.0, 0.0});
    ASSERT_TRUE(exact.ok() && raw.ok());
    auto c = compare_images(*exact, *raw, 0.1);
    ASSERT_TRUE(c.ok());
    std::printf("texcoord offset 1e5 + 0.25 in float: %llu of %llu pixels wrong (max %.3f)\n",
                static_cast<unsigned long long>(c->failing_pixels),
                static_cast<unsigned long long>(c->pixel_count), c->max_error);
    EXPECT_GT(c->failing_pixels, c->pixel_count / 20);
}

TEST_F(HardCases, TimeAfterLongRunsKeepsThePeriodicAnimation) {
    // The dynamic cube map's sun turns once per 4π s. At t = 1e5 s a float time has steps of
    // 1/128 s, 4 ms of sun; the host reduces t modulo the period in double, so frame t0 and
    // frame t0 + 7958 periods (≈ 1e5 s) are the same picture. (This scene is too coarse to
    // show the error of an unreduced time; uniform_values_gl_test measures it on the phase.)
    auto renderer = build("[[technique]]\nplugin = \"dynamic_cube_map\"\n");
    ASSERT_NE(renderer, nullptr);
    const double period = 4.0 * 3.14159265358979323846;  // the plugin's period_exact
    const double t0 = 1.234;
    auto early = renderer->render_image(0, {0, t0, 0.0});
    auto late = renderer->render_image(0, {1, t0 + 7958.0 * period, 0.0});
    ASSERT_TRUE(early.ok() && late.ok());
    auto c = compare_images(*early, *late, 1.5 / 255.0);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->failing_pixels, 0u) << "max error " << c->max_error;
}

// Two layers 1 cm apart, 100 m from the camera, with near = 1e-4 and far = 1e6: what fraction of
// the frame shows the nearer (green) one?
double front_fraction(HardCases& test, const std::string& depth) {
    test.write_file("workspace.toml", "[scene.mesh]\nkind = \"plane\"\nradius = 40\n"
                                      "[scene.camera]\neye = [0, 100, 0]\nup = [0, 0, -1]\nnear = 1e-4\nfar = 1e6\n"
                                      "depth = \"" + depth + "\"\n[[technique]]\nplugin = \"two_layers\"\n"
                                      "[replay]\nsize = [64, 64]\n");
    auto workspace = load_workspace(test.folder());
    EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
    if (!workspace) return 0.0;
    PluginRegistry plugins({fs::path(TAMARIN_TEST_PLUGIN_DIR)}, nullptr);
    ShaderLibrary library{{fs::path(TAMARIN_SOURCE_DIR) / "tests/data/shaders"}};
    auto plan = plan_workspace(std::move(*workspace), plugins, library, "");
    EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format_diagnostic(plan.error()));
    if (!plan) return 0.0;
    Diagnostics report;
    auto renderer = WorkspaceRenderer::create(std::move(*plan), 64, 64, FramePrecision::srgb8, report);
    EXPECT_NE(renderer, nullptr);
    if (!renderer) return 0.0;
    auto image = renderer->render_image(0, {0, 0.0, 0.0});
    EXPECT_TRUE(image.ok());
    // Of the pixels the plane covers (red or green; the frame's corners show the background).
    std::size_t green = 0, red = 0;
    for (std::size_t p = 0; p < image->pixels.size(); p += 3) {
        green += image->pixels[p + 1] > 128;
        red += image->pixels[p] > 128;
    }
    EXPECT_GT(green + red, image->pixels.size() / 6);
    return static_cast<double>(green) / static_cast<double>(std::max<std::size_t>(green + red, 1));
}

TEST_F(HardCases, ReversedDepthResolvesLayersThatStandardDepthCannot) {
    // Standard depth at 100 m with near = 1e-4 sits at 1 − 1e-6, where a float's step is 6e-8;
    // 1 cm of separation moves it by 1e-10: the layers fight. Reversed depth sits at 1e-6 where
    // the float step is 1e-13, so the 1e-10 is resolved everywhere.
    const double standard = front_fraction(*this, "standard");
    const double reversed = front_fraction(*this, "reversed");
    std::printf("near 1e-4, far 1e6, layers 1 cm apart at 100 m: front layer visible on %.1f%% (standard depth), "
                "%.1f%% (reversed depth)\n", 100.0 * standard, 100.0 * reversed);
    EXPECT_EQ(reversed, 1.0);
    EXPECT_LT(standard, 0.9);
}

// Reads texture(tex, (s, 0.5)) at lod `lod` on the GPU, through the host's own upload path.
std::vector<float> sample_row(const Image& image, const SamplerState& sampler, const std::vector<float>& s_values,
                              float lod) {
    gl::Texture texture = upload_texture_2d(image, sampler);
    auto source = gl::preprocess_shader_text(
        "#version 450 core\nlayout(local_size_x = 1) in;\nuniform sampler2D tex;\nuniform float lod;\n"
        "layout(std430, binding = 0) buffer Io { float v[]; };\n"
        "void main() { uint i = gl_GlobalInvocationID.x; v[i] = textureLod(tex, vec2(v[i], 0.5), lod).r; }\n",
        "srgb_probe.comp", {}, {});
    EXPECT_TRUE(source.ok());
    auto build = gl::build_program({{GL_COMPUTE_SHADER, *source}});
    EXPECT_TRUE(build.ok());
    if (!build.ok()) return {};
    gl::Buffer buffer = gl::Buffer::create();
    glNamedBufferData(buffer.name(), static_cast<GLsizeiptr>(s_values.size() * sizeof(float)), s_values.data(),
                      GL_DYNAMIC_READ);
    glUseProgram(build.program.name());
    glProgramUniform1f(build.program.name(), glGetUniformLocation(build.program.name(), "lod"), lod);
    glBindTextureUnit(0, texture.name());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer.name());
    glDispatchCompute(static_cast<GLuint>(s_values.size()), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> out(s_values.size());
    glGetNamedBufferSubData(buffer.name(), 0, static_cast<GLsizeiptr>(out.size() * sizeof(float)), out.data());
    glUseProgram(0);
    return out;
}

Image black_white(int width) {
    Image image = make_image(width, 1, 3, PixelType::u8, ColorEncoding::srgb);
    for (int x = width / 2; x < width; ++x)
        for (int c = 0; c < 3; ++c) image.pixels[static_cast<std::size_t>(x * 3 + c)] = 255;
    return image;
}

TEST_F(HardCases, SrgbTexelsAreDecodedBeforeFiltering) {
    // Halfway between a black and a white texel the linear answer is 0.5. A gamma-space
    // pipeline (the same bytes uploaded as plain RGBA8) filters the encoded values and yields
    // an encoded 0.5: in linear light 0.214, far too dark.
    const Image image = black_white(2);
    const auto srgb = sample_row(image, {TAM_FILTER_BILINEAR, TAM_WRAP_CLAMP}, {0.5f}, 0.0f);
    Image gamma = image;
    gamma.encoding = ColorEncoding::linear;  // what a host that ignores sRGB would upload
    const auto naive = sample_row(gamma, {TAM_FILTER_BILINEAR, TAM_WRAP_CLAMP}, {0.5f}, 0.0f);
    ASSERT_EQ(srgb.size(), 1u);
    ASSERT_EQ(naive.size(), 1u);
    std::printf("black|white at the midpoint, linear: sRGB texture %.4f, gamma-space pipeline %.4f (as linear %.4f)\n",
                srgb[0], naive[0], srgb_to_linear(naive[0]));
    EXPECT_NEAR(srgb[0], 0.5, 1.0 / 255.0);  // 8-bit filtering precision
    EXPECT_NEAR(srgb_to_linear(naive[0]), 0.214, 0.01);
}

TEST_F(HardCases, MipmapsOfSrgbTexturesAreAveragedInLinearLight) {
    // A 2×1 black|white texture's 1×1 level holds their average. In linear light it is 0.5;
    // stored as sRGB it reads back as 0.5 within one 8-bit step of the encoded value.
    const auto level1 = sample_row(black_white(2), {TAM_FILTER_TRILINEAR, TAM_WRAP_CLAMP}, {0.5f}, 1.0f);
    ASSERT_EQ(level1.size(), 1u);
    // One 8-bit sRGB step near 0.735 encoded is 0.0037 in linear light.
    EXPECT_NEAR(level1[0], 0.5, 0.005);
}

}  // namespace
}  // namespace tamarin
