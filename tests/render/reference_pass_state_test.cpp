// The reference renderer reads the pass state the plan resolved: culling and winding choose the
// surface it shades, as they choose what GL draws, and state it cannot model (blending, lines,
// more passes) is refused with the reason instead of scored against a different picture.
#include <gtest/gtest.h>

#include <fstream>

#include "headless_gl.h"
#include "reference_scene.h"
#include "temp_folder.h"
#include "reference/error_metrics.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_size = 96;
const glm::dvec3 k_clear(1.0, 0.0, 1.0);

// A checkered sphere seen from outside; `pass` is laid over basic_texture's only pass.
std::string sphere_workspace(const std::string& pass) {
    return "[scene]\nclear_color = [1, 0, 1, 1]\n[scene.mesh]\nkind = \"uv_sphere\"\nsegments = 96\nrings = 48\n"
           "[scene.transform]\nrotate = [20, 30, 0]\n[scene.camera]\neye = [0, 0, 3.2]\n"
           "[[technique]]\nplugin = \"basic_texture\"\nname = \"t\"\n"
           "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 8 }\n"
           "[[technique.pass]]\nindex = 0\n" + pass;
}

class ReferencePassState : public testing::HeadlessGl {};

TEST_F(ReferencePassState, CullingAndWindingChooseTheSurfaceTheReferenceShades) {
    testing::TempFolder folder{"tamarin_reference_pass_state_"};
    const auto interior_rmse = [&](const std::string& gl_pass, const std::string& reference_pass) {
        folder.write("workspace.toml", sphere_workspace(reference_pass));
        auto reference = testing::build_reference_scene(folder.path(), k_size);
        folder.write("workspace.toml", sphere_workspace(gl_pass));
        auto drawn = testing::build_reference_scene(folder.path(), k_size);
        if (!reference.renderer || !drawn.renderer) return -1.0;
        auto image = drawn.renderer->render_image(0, {0, 0.0, 0.0});
        EXPECT_TRUE(image.ok());
        if (!image) return -1.0;
        const FrameError e = compare_with_reference(*image, reference.reference.color, reference.reference.coverage, k_clear);
        EXPECT_GT(e.interior.pixels, static_cast<std::uint64_t>(k_size * k_size / 5));
        return e.interior.rmse;
    };
    const std::string front = "cull = \"front\"\n", back = "cull = \"back\"\n";
    const std::string front_by_winding = "cull = \"back\"\nfront_face = \"cw\"\n";
    const double inside = interior_rmse(front, front);            // the far wall, from within
    const double by_winding = interior_rmse(front_by_winding, front);
    const double outside = interior_rmse(back, back);
    const double mismatched = interior_rmse(front, back);         // GL's inside against the outside
    std::printf("interior rmse: inside %.4f, inside by winding %.4f, outside %.4f, inside vs outside %.4f\n", inside,
                by_winding, outside, mismatched);
    // basic_texture's interior error against the reference is about 0.013 (bench); the far
    // wall is seen at the same distances, so twice that bounds it.
    EXPECT_GE(inside, 0.0);
    EXPECT_LE(inside, 0.03);
    EXPECT_LE(by_winding, 0.03);
    EXPECT_LE(outside, 0.03);
    EXPECT_GT(mismatched, 0.1);  // the two surfaces differ, so a reference ignoring the state fails
}

TEST_F(ReferencePassState, StateTheReferenceCannotModelIsRefusedWithTheReason) {
    testing::TempFolder folder{"tamarin_reference_pass_state_"};
    PluginRegistry plugins({fs::path(TAMARIN_PLUGIN_DIR)}, nullptr);
    for (const auto& [pass, reason] : std::vector<std::pair<std::string, std::string>>{
             {"blend = \"additive\"\n", "blends"},
             {"polygon = \"line\"\n", "draws lines"},
             {"depth = \"off\"\n", "does not keep the nearest surface"},
             {"color_mask = [true, false, true, true]\n", "masks colour channels"}}) {
        folder.write("workspace.toml", sphere_workspace(pass));
        auto workspace = load_workspace(folder.path());
        ASSERT_TRUE(workspace.ok()) << format_diagnostic(workspace.error());
        auto plan = plan_workspace(*workspace, plugins, ShaderLibrary::default_library(), "");
        ASSERT_TRUE(plan.ok()) << format_diagnostic(plan.error());
        auto reference = render_reference(plan->techniques[0], plan->workspace, 16, 16, 0.0, true);
        ASSERT_FALSE(reference.ok()) << pass;
        EXPECT_NE(reference.error().message.find("technique 't' has no reference for its passes: pass '"), std::string::npos)
            << reference.error().message;
        EXPECT_NE(reference.error().message.find(reason), std::string::npos) << reference.error().message;
    }
}

}  // namespace
}  // namespace tamarin
