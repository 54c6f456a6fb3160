// Hard cases that live in the host rather than in a shader function: periodic quantities the
// host reduces in double before they become floats.
#include <gtest/gtest.h>

#include <fstream>

#include "platform/gl_backend.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

class HardCases : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        GlContextRequest request;
        request.profile = GlProfile::compatibility;
        auto backend = create_headless_backend(request);
        ASSERT_TRUE(backend.ok()) << format_diagnostic(backend.error());
        s_backend = std::move(*backend).release();
    }
    static void TearDownTestSuite() {
        delete s_backend;
        s_backend = nullptr;
    }
    void SetUp() override {
        s_backend->make_current();
        m_dir = fs::temp_directory_path() / ("tamarin_hard_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    void write(const std::string& name, const std::string& text) { std::ofstream(m_dir / name) << text; }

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

    static GlBackend* s_backend;
    fs::path m_dir;
};

GlBackend* HardCases::s_backend = nullptr;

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
    // frame t0 + 7958 periods (≈ 1e5 s) are the same picture.
    auto renderer = build("[[technique]]\nplugin = \"dynamic_cube_map\"\n");
    ASSERT_NE(renderer, nullptr);
    const double period = static_cast<double>(12.566370614359172f);
    const double t0 = 1.234;
    auto early = renderer->render_image(0, {0, t0, 0.0});
    auto late = renderer->render_image(0, {1, t0 + 7958.0 * period, 0.0});
    ASSERT_TRUE(early.ok() && late.ok());
    auto c = compare_images(*early, *late, 1.5 / 255.0);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->failing_pixels, 0u) << "max error " << c->max_error;
}

}  // namespace
}  // namespace tamarin
