// [[technique.pass]] and [[technique.target]] as the manifest reader takes them: every GL state
// spelt by name, each mistake at its line and column with the nearest name suggested.
#include <gtest/gtest.h>

#include "temp_folder.h"
#include "workspace/workspace.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

Expected<Workspace> load(const testing::TempFolder& folder, const std::string& technique) {
    folder.write("a.vert", "void main() {}");
    folder.write("a.frag", "void main() {}");
    folder.write("workspace.toml", "[[technique]]\nname = \"t\"\n" + technique);
    return load_workspace(folder.path());
}

std::string error_at(const Expected<Workspace>& result, int line, int column) {
    if (result.ok()) return "no error";
    EXPECT_EQ(result.error().line, line) << result.error().message;
    EXPECT_EQ(result.error().column, column) << result.error().message;
    return result.error().message;
}

TEST(PassTable, ReadsEveryStateByName) {
    testing::TempFolder folder;
    const auto w = load(folder, R"([[technique.pass]]
name = "reflect"
vertex = "a.vert"
fragment = "a.frag"
target = "scene_rt"
clear = { color = [0, 0.5, 0, 1], depth = 0.5 }
blend = { src = "src_alpha", dst = "one_minus_src_alpha", op = "reverse_subtract", src_alpha = "one", dst_alpha = "zero", op_alpha = "max" }
depth = { test = "gequal", write = false }
cull = "front"
front_face = "cw"
polygon = "line"
line_width = 2
color_mask = [true, false, true, false]
viewport = [0, 0, 64, 32]
geometry = "fullscreen"
samplers = { previous = "scene_rt.1" }
[[technique.target]]
name = "scene_rt"
scale = 0.5
format = "rgba32f"
mipmapped = false
depth = false
attachments = 2
)");
    ASSERT_TRUE(w.ok()) << format_diagnostic(w.error());
    const TechniqueDesc& t = w->techniques[0];
    EXPECT_TRUE(t.plugin.empty());
    ASSERT_EQ(t.passes.size(), 1u);
    const PassEntry& p = t.passes[0];
    EXPECT_EQ(p.name, "reflect");
    EXPECT_EQ(p.target->value, "scene_rt");
    EXPECT_EQ(p.clear, TAM_CLEAR_COLOR_DEPTH);
    EXPECT_EQ(*p.clear_color, (std::array<float, 4>{0, 0.5f, 0, 1}));
    EXPECT_EQ(p.clear_depth, 0.5);
    const BlendState blend{true, TAM_FACTOR_SRC_ALPHA, TAM_FACTOR_ONE_MINUS_SRC_ALPHA, TAM_OP_REVERSE_SUBTRACT,
                           TAM_FACTOR_ONE, TAM_FACTOR_ZERO, TAM_OP_MAX};
    EXPECT_EQ(*p.blend, blend);
    EXPECT_EQ(*p.depth, (DepthState{true, TAM_COMPARE_GEQUAL, false}));
    EXPECT_EQ(p.cull, TAM_CULL_FRONT);
    EXPECT_EQ(p.front_face, TAM_FRONT_CW);
    EXPECT_EQ(p.polygon, TAM_POLYGON_LINE);
    EXPECT_EQ(p.line_width, 2.0f);
    EXPECT_EQ(*p.color_mask, (std::array<bool, 4>{true, false, true, false}));
    EXPECT_EQ(*p.viewport, (std::array<int, 4>{0, 0, 64, 32}));
    EXPECT_EQ(p.geometry->value.kind, TAM_GEOMETRY_FULLSCREEN);
    EXPECT_EQ(p.samplers.at("previous").value, "scene_rt.1");
    ASSERT_EQ(t.targets.size(), 1u);
    EXPECT_EQ(t.targets[0].scale, 0.5);
    EXPECT_EQ(t.targets[0].format, TAM_FORMAT_RGBA32F);
    EXPECT_FALSE(t.targets[0].mipmapped);
    EXPECT_FALSE(t.targets[0].depth);
    EXPECT_EQ(t.targets[0].color_attachments, 2);
}

TEST(PassTable, ReadsGeometryAndTessellationStages) {
    testing::TempFolder folder;
    folder.write("common.glsl", "float f();");
    folder.write("a.geom", "void main() {}");
    folder.write("a.tesc", "void main() {}");
    folder.write("a.tese", "void main() {}");
    const auto w = load(folder, R"([[technique.pass]]
vertex = "a.vert"
fragment = "a.frag"
geometry_shader = ["common.glsl", "a.geom"]
tess_control = "a.tesc"
tess_evaluation = "a.tese"
patch_vertices = 4
)");
    ASSERT_TRUE(w.ok()) << format_diagnostic(w.error());
    const PassEntry& p = w->techniques[0].passes[0];
    ASSERT_EQ(p.geometry_shader.size(), 2u);
    EXPECT_EQ(p.geometry_shader[0].value.filename(), "common.glsl");
    EXPECT_EQ(p.geometry_shader[1].value.filename(), "a.geom");
    EXPECT_EQ(p.geometry_shader[1].where.line, 6);
    ASSERT_EQ(p.tess_control.size(), 1u);
    ASSERT_EQ(p.tess_evaluation.size(), 1u);
    EXPECT_EQ(p.patch_vertices->value, 4);
    EXPECT_FALSE(p.tess_outer.has_value());
}

TEST(PassTable, TessellationKeysWithoutAnEvaluationShaderOrWithAControlShadersLevelsAreRefused) {
    testing::TempFolder folder;
    folder.write("a.tesc", "void main() {}");
    folder.write("a.tese", "void main() {}");
    EXPECT_EQ(error_at(load(folder, "[[technique.pass]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\npatch_vertices = 4\n"), 6, 18),
              "'patch_vertices' needs a tessellation evaluation shader in the same pass: add tess_evaluation = \"x.tese\"");
    EXPECT_EQ(error_at(load(folder, "[[technique.pass]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\ntess_control = \"a.tesc\"\n"
                                    "tess_evaluation = \"a.tese\"\ntess_outer = [2, 2, 2, 2]\n"),
                       6, 16),
              "a pass with a tess_control shader gets its levels from it (gl_TessLevelOuter/Inner): leave out tess_outer "
              "and tess_inner");
    EXPECT_EQ(error_at(load(folder, "[[technique.pass]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\ntess_evaluation = "
                                    "\"a.tese\"\ntess_inner = [0.5, 2]\n"),
                       7, 15),
              "'tess_inner[0]' must be a number in [1, 64], got 0.5");
}

TEST(PassTable, UnsetFieldsStayUnsetSoThePluginsValuesShowThrough) {
    testing::TempFolder folder;
    const auto w = load(folder, "plugin = \"basic_texture\"\n[[technique.pass]]\nindex = 0\ncull = \"none\"\n");
    ASSERT_TRUE(w.ok()) << format_diagnostic(w.error());
    const PassEntry& p = w->techniques[0].passes[0];
    EXPECT_EQ(p.index, 0);
    EXPECT_EQ(p.cull, TAM_CULL_NONE);
    EXPECT_FALSE(p.blend || p.depth || p.clear || p.vertex || p.target || p.polygon);
}

TEST(PassTable, AnUnknownBlendFactorSuggestsTheNearest) {
    testing::TempFolder folder;
    const auto w = load(folder, "[[technique.pass]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\n"
                                "blend = { src = \"src_alpah\", dst = \"one\" }\n");
    const std::string message = error_at(w, 6, 17);
    EXPECT_NE(message.find("'blend.src' must be one of zero, one, src_color"), std::string::npos) << message;
    EXPECT_NE(message.find("got 'src_alpah'; did you mean 'src_alpha'?"), std::string::npos) << message;
}

TEST(PassTable, AnUnknownCompareFunctionSuggestsTheNearest) {
    testing::TempFolder folder;
    const auto w = load(folder, "[[technique.pass]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\n"
                                "depth = { test = \"lesser\" }\n");
    const std::string message = error_at(w, 6, 18);
    EXPECT_NE(message.find("did you mean 'less'?"), std::string::npos) << message;
    EXPECT_NE(message.find("never, less, equal, lequal, greater, notequal, gequal, always"), std::string::npos);
}

TEST(PassTable, AMisspeltKeySuggestsTheNearest) {
    testing::TempFolder folder;
    const auto w = load(folder, "[[technique.pass]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\nbelnd = \"alpha\"\n");
    EXPECT_EQ(error_at(w, 6, 1), "unknown key 'belnd' in [[technique.pass]]; did you mean 'blend'?");
}

TEST(PassTable, AShaderOutsideTheWorkspaceIsRefused) {
    testing::TempFolder folder;
    const auto w = load(folder, "[[technique.pass]]\nvertex = \"../a.vert\"\nfragment = \"a.frag\"\n");
    ASSERT_FALSE(w.ok());
    EXPECT_EQ(w.error().line, 4);
}

TEST(PassTable, ATechniqueWithoutPluginOrPassesIsNamedAsSuch) {
    testing::TempFolder folder;
    const auto w = load(folder, "");
    EXPECT_EQ(error_at(w, 1, 1),
              "[[technique]] is missing the required key 'plugin' (or its passes as [[technique.pass]])");
}

TEST(PassTable, ColourModeIsLinearOrLegacy) {
    testing::TempFolder folder;
    auto w = load(folder, "color = \"legacy\"\nplugin = \"p\"\n");
    ASSERT_TRUE(w.ok());
    EXPECT_EQ(w->techniques[0].color->value, ColorMode::legacy);
    w = load(folder, "color = \"srgb\"\nplugin = \"p\"\n");
    EXPECT_EQ(error_at(w, 3, 9), "'color' must be one of linear, legacy; got 'srgb'");
}

TEST(PassTable, ATargetsSizeAndScaleExcludeEachOther) {
    testing::TempFolder folder;
    const auto w = load(folder, "plugin = \"p\"\n[[technique.target]]\nname = \"rt\"\nsize = [64, 64]\nscale = 0.5\n");
    EXPECT_EQ(error_at(w, 7, 9), "'scale' sizes a 2D target by the frame: give either 'size' or 'scale'");
}

}  // namespace
}  // namespace tamarin
