// The renderer against a real (headless) context: compile errors point at the right file,
// line and column, reflection drives binding and its warnings, unchanged uniforms are not
// uploaded again, and the thesis's GLSL 1.10 shaders render what the GLSL 4.50 ones do.
#include <gtest/gtest.h>

#include <fstream>

#include "headless_gl.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

class RenderGl : public testing::HeadlessGl {
protected:

    void write(const std::string& name, const std::string& text) {
        fs::create_directories((m_dir / name).parent_path());
        std::ofstream(m_dir / name, std::ios::binary) << text;
    }

    // Writes workspace.toml with `techniques` after a small scene, then plans and builds it.
    std::unique_ptr<WorkspaceRenderer> build(const std::string& techniques) {
        write("workspace.toml", "[scene.mesh]\nkind = \"plane\"\n[scene.transform]\nrotate = [90, 0, 0]\n"
                                "[scene.camera]\neye = [0, 0, 2.5]\n" + techniques +
                                "[replay]\nsize = [64, 64]\n");
        auto workspace = load_workspace(m_dir);
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        if (!workspace) return nullptr;
        auto plan = plan_workspace(std::move(*workspace), m_plugins, m_library, "");
        // Values for declared uniforms are checked by the plan, before any GL: its error is
        // reported like the renderer's.
        if (!plan) {
            m_report.add(plan.error());
            return nullptr;
        }
        return WorkspaceRenderer::create(std::move(*plan), 64, 64, FramePrecision::srgb8, m_report);
    }

    // Basic texturing twice: the library's GLSL 4.50 ("modern") and the thesis's 1.10 ("legacy").
    std::unique_ptr<WorkspaceRenderer> build_modern_and_legacy() {
        const fs::path seed = fs::path(TAMARIN_SOURCE_DIR) / "workspaces/basic_texture/seed";
        fs::copy(seed / "basic_texture.vert", m_dir / "seed.vert");
        fs::copy(seed / "basic_texture.frag", m_dir / "seed.frag");
        return build("[[technique]]\nplugin = \"basic_texture\"\nname = \"modern\"\n"
                     "[[technique]]\nplugin = \"basic_texture\"\nname = \"legacy\"\n"
                     "vertex = \"seed.vert\"\nfragment = \"seed.frag\"\n"
                     "color = \"linear\"\n");  // like with like: GLSL 1.10 would default to legacy colour
    }

    bool reported(Severity severity, const std::string& text) const {
        for (const auto& d : m_report)
            if (d.severity == severity && format_diagnostic(d).find(text) != std::string::npos) return true;
        return false;
    }
    std::string report_text() const {
        std::string all;
        for (const auto& d : m_report) all += format_diagnostic(d) + "\n";
        return all;
    }

    testing::TempFolder m_folder{"tamarin_render_"};
    const fs::path& m_dir = m_folder.path();
    PluginRegistry m_plugins{{fs::path(TAMARIN_TEST_PLUGIN_DIR), fs::path(TAMARIN_PLUGIN_DIR)}, nullptr};
    ShaderLibrary m_library{{fs::path(TAMARIN_SOURCE_DIR) / "tests/data/shaders",
                             fs::path(TAMARIN_SOURCE_DIR) / "shaders"}};
    Diagnostics m_report;
};


const char* k_pulse = "[[technique]]\nplugin = \"pulse\"\n";

TEST_F(RenderGl, CompileErrorPointsAtFileLineAndColumn) {
    write("broken.frag", "#version 450 core\nout vec4 c;\nvoid main() {\n    c = vec4(1.0);\n    c += undefined_thing;\n}\n");
    auto renderer = build(std::string(k_pulse) + "fragment = \"broken.frag\"\n");
    EXPECT_EQ(renderer, nullptr);
    bool found = false;
    for (const auto& d : m_report)
        if (d.severity == Severity::error && d.file.ends_with("broken.frag") && d.line == 5 && d.column > 0)
            found = true;
    EXPECT_TRUE(found) << report_text();
}

TEST_F(RenderGl, ErrorInsideAnIncludePointsIntoTheInclude) {
    write("lib/helpers.glsl", "// helpers\nvec4 helper() {\n    return vec4(oops);\n}\n");
    write("inc.frag", "#version 450 core\n#include \"lib/helpers.glsl\"\nout vec4 c;\nvoid main() { c = helper(); }\n");
    auto renderer = build(std::string(k_pulse) + "fragment = \"inc.frag\"\n");
    EXPECT_EQ(renderer, nullptr);
    bool found = false;
    for (const auto& d : m_report)
        if (d.severity == Severity::error && d.file.ends_with("lib/helpers.glsl") && d.line == 3) found = true;
    EXPECT_TRUE(found) << report_text();
}

TEST_F(RenderGl, MissingIncludeIsAnErrorAtTheDirective) {
    write("inc.frag", "#version 450 core\nout vec4 c;\n  #include \"nowhere.glsl\"\nvoid main() { c = vec4(1); }\n");
    write("workspace.toml", "[[technique]]\nplugin = \"pulse\"\nfragment = \"inc.frag\"\n");
    auto workspace = load_workspace(m_dir);
    ASSERT_TRUE(workspace.ok());
    auto plan = plan_workspace(std::move(*workspace), m_plugins, m_library, "");
    ASSERT_FALSE(plan.ok());
    EXPECT_TRUE(plan.error().file.ends_with("inc.frag"));
    EXPECT_EQ(plan.error().line, 3);
    EXPECT_EQ(plan.error().column, 3);
    EXPECT_NE(plan.error().message.find("cannot find include 'nowhere.glsl'"), std::string::npos);
}

TEST_F(RenderGl, DeclaredUniformThatIsNotActiveWarns) {
    auto renderer = build(k_pulse);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(reported(Severity::warning, "declared uniform 'u_unused' is not active")) << report_text();
    EXPECT_FALSE(reported(Severity::warning, "'u_tint'")) << report_text();
}

// An unbound sampler would read whatever another unit holds, so it is refused, not warned about.
TEST_F(RenderGl, ActiveSamplerWithoutTextureIsAnError) {
    write("two.frag", "#version 450 core\nin vec2 v_uv;\nuniform sampler2D tex;\nuniform sampler2D extra_tex;\n"
                      "out vec4 c;\nvoid main() { c = texture(tex, v_uv) + texture(extra_tex, v_uv); }\n");
    auto renderer = build(std::string(k_pulse) + "fragment = \"two.frag\"\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:7:1: error: sampler 'extra_tex' of pass 'main' (")) << report_text();
    EXPECT_TRUE(reported(Severity::error, "two.frag) has no texture")) << report_text();
}

TEST_F(RenderGl, ActiveUniformWithoutSourceWarns) {
    write("extra.frag", "#version 450 core\nin vec2 v_uv;\nuniform float u_mystery;\nout vec4 c;\n"
                        "void main() { c = vec4(u_mystery); }\n");
    auto renderer = build(std::string(k_pulse) + "fragment = \"extra.frag\"\n");
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(reported(Severity::warning, "active uniform 'u_mystery' has no source")) << report_text();
}

TEST_F(RenderGl, WorkspaceUniformWithWrongCountIsAnErrorAtItsLine) {
    auto renderer = build(std::string(k_pulse) + "[technique.uniforms]\nu_gain = [1, 2]\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:10:1: error: uniform 'u_gain' is a float")) << report_text();
    EXPECT_TRUE(reported(Severity::error, "uniform 'u_gain' is a float")) << report_text();
}

TEST_F(RenderGl, WorkspaceUniformOutsideThePluginsRangeIsAnError) {
    auto renderer = build(std::string(k_pulse) + "[technique.uniforms]\nu_gain = 10\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "outside the plugin's range")) << report_text();
}

TEST_F(RenderGl, CorruptTextureNamesTheBindingAndTheFile) {
    write("bad.png", "\x89PNG\r\n\x1a\n but then nothing useful");
    auto renderer = build(std::string(k_pulse) + "[technique.textures]\ntex = \"bad.png\"\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "texture 'tex'")) << report_text();
    EXPECT_TRUE(reported(Severity::error, "bad.png")) << report_text();
}

TEST_F(RenderGl, CubeSamplerGivenA2DImageIsAnError) {
    write("cube.frag", "#version 450 core\nin vec2 v_uv;\nuniform samplerCube env;\nout vec4 c;\n"
                       "void main() { c = texture(env, vec3(v_uv, 1.0)); }\n");
    auto renderer = build(std::string(k_pulse) + "fragment = \"cube.frag\"\n[technique.textures]\n"
                                                 "env = { generate = \"checker\" }\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "sampler 'env' is a samplerCube")) << report_text();
}

TEST(RenderTextureSource, GeneratedCubeMapsOfDifferentFaceSizesAreDifferentTextures) {
    // The cache key must spell out everything that changes the pixels.
    TextureSource a, b;
    a.origin = b.origin = texture_origin::Generated{TextureGenerator::environment, EnvironmentLayout::cube};
    a.face_size = 64;
    b.face_size = 256;
    EXPECT_NE(a.key(), b.key());
    b.face_size = 64;
    EXPECT_EQ(a.key(), b.key());
}

TEST_F(RenderGl, StaticTechniqueUploadsItsUniformsOnce) {
    auto renderer = build("[[technique]]\nplugin = \"basic_texture\"\n");
    ASSERT_NE(renderer, nullptr) << report_text();
    TechniqueRenderer& technique = renderer->technique(0);
    EXPECT_FALSE(technique.is_time_dependent());
    ASSERT_TRUE(renderer->render_image(0, {0, 0.0, 0.0}).ok());
    const std::size_t first = technique.uniform_uploads();
    EXPECT_EQ(first, 3u);  // u_model_view_projection, u_texcoord_scale and _offset, nothing else
    ASSERT_TRUE(renderer->render_image(0, {1, 1.0, 1.0}).ok());
    EXPECT_EQ(technique.uniform_uploads(), first);
}

TEST_F(RenderGl, OnlyTheAttributesTheProgramsReadAreUploaded) {
    // Basic texturing reads positions and texcoords, in GLSL 4.50 (a_*) and 1.10 (gl_Vertex,
    // gl_MultiTexCoord0) alike: normals and tangents stay on the CPU.
    auto renderer = build_modern_and_legacy();
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_EQ(renderer->mesh().uploaded_attributes(), "position, texcoord");
    EXPECT_LT(renderer->mesh().uploaded_bytes(), renderer->mesh().all_attribute_bytes());

    // A lit technique reads normals too, and still not tangents.
    auto lit = build("[[technique]]\nplugin = \"sphere_map_phong\"\n");
    ASSERT_NE(lit, nullptr) << report_text();
    EXPECT_EQ(lit->mesh().uploaded_attributes(), "position, normal, texcoord");
}

TEST_F(RenderGl, UpdateHookMakesATechniqueTimeDependent) {
    auto renderer = build(k_pulse);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(renderer->technique(0).is_time_dependent());
    auto at_zero = renderer->render_image(0, {0, 0.0, 0.0});
    auto at_pi = renderer->render_image(0, {1, 3.14159265, 3.14159265});
    ASSERT_TRUE(at_zero.ok() && at_pi.ok());
    auto comparison = compare_images(*at_zero, *at_pi, 0.01);
    ASSERT_TRUE(comparison.ok());
    EXPECT_GT(comparison->failing_pixels, 0u);  // the red channel dropped to zero
}

TEST_F(RenderGl, SeedGlsl110ShadersMatchTheGlsl450Version) {
    auto renderer = build_modern_and_legacy();
    ASSERT_NE(renderer, nullptr) << report_text();
    auto modern = renderer->render_image(0, {0, 0.0, 0.0});
    auto legacy = renderer->render_image(1, {0, 0.0, 0.0});
    ASSERT_TRUE(modern.ok() && legacy.ok());
    auto comparison = compare_images(*modern, *legacy, 1.5 / 255.0);
    ASSERT_TRUE(comparison.ok());
    // Same texels through the same rasteriser: only float rounding of the matrices differs.
    EXPECT_EQ(comparison->failing_pixels, 0u) << "max error " << comparison->max_error;
}

}  // namespace
}  // namespace tamarin
