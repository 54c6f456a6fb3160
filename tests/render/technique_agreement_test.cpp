// Every seed technique, rendered through the thesis's GLSL 1.10 shaders (verbatim where the
// thesis prints a whole shader) and through the GLSL 4.50 library, agrees pixel for pixel
// within a stated tolerance. The only differences are float rounding of equivalent formulas:
//   - fixed-function matrices (gl_ModelViewMatrix, gl_NormalMatrix, ftransform) against the
//     host's own double-computed ones converted to float;
//   - the thesis's sphere-map quotient R/m against the normalised half vector (identical
//     away from the rim; no vertex of these meshes reflects exactly away from the eye);
//   - eye-space lighting (GLSL 1.10) against world-space lighting (4.50) for cube + Phong.
// Per-fragment sphere mapping is NOT held to this: it differs from per-vertex by design, most
// at the silhouette, and that difference is measured and bounded separately below.
#include <gtest/gtest.h>

#include "headless_gl.h"
#include "render/workspace_renderer.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

class TechniqueAgreement : public testing::HeadlessGl {
protected:
    // Renders every technique of a repository workspace, all in one colour mode so that like is
    // compared with like (the workspaces show the GLSL 1.10 techniques in legacy colour, the
    // 4.50 ones in linear); keyed by technique name.
    std::map<std::string, Image> render(const std::string& workspace_name, ColorMode color = ColorMode::linear) {
        std::map<std::string, Image> images;
        auto workspace = load_workspace(fs::path(TAMARIN_SOURCE_DIR) / "workspaces" / workspace_name);
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        if (!workspace) return images;
        for (auto& technique : workspace->techniques) technique.color = Located<ColorMode>{color, {}};
        PluginRegistry plugins({fs::path(TAMARIN_PLUGIN_DIR)}, nullptr);
        auto plan = plan_workspace(std::move(*workspace), plugins, ShaderLibrary::default_library(), "");
        EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format_diagnostic(plan.error()));
        if (!plan) return images;
        Diagnostics report;
        auto renderer = WorkspaceRenderer::create(std::move(*plan), 256, 256, FramePrecision::srgb8, report);
        for (const auto& d : report) EXPECT_NE(d.severity, Severity::error) << format_diagnostic(d);
        if (!renderer) return images;
        for (std::size_t i = 0; i < renderer->technique_count(); ++i) {
            auto image = renderer->render_image(i, {0, 0.0, 0.0});
            EXPECT_TRUE(image.ok());
            if (image) images[renderer->technique(i).name()] = std::move(*image);
        }
        return images;
    }

    static void expect_agree(const std::map<std::string, Image>& images, const std::string& modern,
                             const std::string& legacy, double tolerance, std::uint64_t allowed_pixels) {
        ASSERT_TRUE(images.count(modern) && images.count(legacy)) << modern << " / " << legacy;
        auto c = compare_images(images.at(modern), images.at(legacy), tolerance);
        ASSERT_TRUE(c.ok());
        std::printf("%-24s vs %-28s max %.4f rmse %.5f, %llu pixels over %.4f\n", modern.c_str(),
                    legacy.c_str(), c->max_error, c->rmse,
                    static_cast<unsigned long long>(c->failing_pixels), tolerance);
        EXPECT_LE(c->failing_pixels, allowed_pixels)
            << modern << " vs " << legacy << ": max error " << c->max_error << " at " << c->max_error_x
            << "," << c->max_error_y;
    }

};


// One 8-bit step and a half: float rounding of equivalent formulas, nothing more.
constexpr double k_rounding = 1.5 / 255.0;

TEST_F(TechniqueAgreement, BasicTexture) {
    const auto images = render("basic_texture");
    expect_agree(images, "basic_texture", "basic_texture_glsl110", k_rounding, 0);
}

TEST_F(TechniqueAgreement, Multitexture) {
    const auto images = render("multitexture");
    expect_agree(images, "multitexture", "multitexture_glsl110", k_rounding, 0);
}

TEST_F(TechniqueAgreement, SphereMapAndPhong) {
    const auto images = render("sphere_map");
    expect_agree(images, "sphere_map", "sphere_map_glsl110", k_rounding, 0);
    expect_agree(images, "sphere_map_phong", "sphere_map_phong_glsl110", k_rounding, 0);
}

TEST_F(TechniqueAgreement, CubeMapAndPhong) {
    const auto images = render("cube_map");
    expect_agree(images, "cube_map", "cube_map_glsl110", k_rounding, 0);
    expect_agree(images, "cube_map_phong", "cube_map_phong_glsl110", k_rounding, 0);
}

// In legacy colour too: the formulas run on stored values in both, so they still agree.
TEST_F(TechniqueAgreement, InLegacyColourToo) {
    auto images = render("basic_texture", ColorMode::legacy);
    expect_agree(images, "basic_texture", "basic_texture_glsl110", k_rounding, 0);
    images = render("multitexture", ColorMode::legacy);
    expect_agree(images, "multitexture", "multitexture_glsl110", k_rounding, 0);
}

TEST_F(TechniqueAgreement, PerFragmentSphereMapDiffersMostlyAtTheRim) {
    // Interpolating per-vertex coordinates bends the reflection across each triangle; the
    // per-fragment version follows the surface. The reflection weight is 0.4, so a full swing
    // of the environment is at most 0.4 in colour; most pixels stay much closer.
    const auto images = render("sphere_map");
    ASSERT_TRUE(images.count("sphere_map") && images.count("sphere_map_fragment"));
    auto c = compare_images(images.at("sphere_map"), images.at("sphere_map_fragment"), 0.05);
    ASSERT_TRUE(c.ok());
    std::printf("per-vertex vs per-fragment sphere map: max %.4f rmse %.5f, %llu pixels over 0.05\n",
                c->max_error, c->rmse, static_cast<unsigned long long>(c->failing_pixels));
    EXPECT_LE(c->max_error, 0.41);
    EXPECT_LT(c->failing_pixels, c->pixel_count / 50);  // under 2% of the frame
}

}  // namespace
}  // namespace tamarin
