// The window's save: tweaked values go into workspace.toml as targeted edits. Everything the
// user wrote that is not one of those values must come out byte for byte.
#include <gtest/gtest.h>

#include "workspace/manifest_edit.h"

namespace tamarin {
namespace {

std::string edited(std::string_view text, const std::vector<UniformEdit>& edits) {
    auto out = apply_uniform_edits(text, edits, "ws/workspace.toml");
    EXPECT_TRUE(out.ok()) << (out.ok() ? "" : format_diagnostic(out.error()));
    return out.ok() ? *out : std::string();
}

TEST(ManifestEdit, ReplacesOnlyTheValueKeepingCommentsAndSpacing) {
    const std::string text =
        "# the gallery\n[[technique]]\nplugin = \"glow\"   # a plugin\n[technique.uniforms]\n"
        "u_gain   =  0.5  # how bright\nu_tint = [1.0, 0.5,\n          0.25]  # warm\n\n[replay]\nsize = [64, 64]\n";
    EXPECT_EQ(edited(text, {{"glow", "u_gain", {0.75}}}),
              "# the gallery\n[[technique]]\nplugin = \"glow\"   # a plugin\n[technique.uniforms]\n"
              "u_gain   =  0.75  # how bright\nu_tint = [1.0, 0.5,\n          0.25]  # warm\n\n[replay]\nsize = [64, 64]\n");
}

TEST(ManifestEdit, ReplacesAMultiLineArrayWhole) {
    const std::string text = "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\nu_tint = [1.0, 0.5,\n  0.25] # warm\n";
    EXPECT_EQ(edited(text, {{"glow", "u_tint", {0.1, 0.2, 0.3}}}),
              "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\nu_tint = [0.1, 0.2, 0.3] # warm\n");
}

TEST(ManifestEdit, FindsTheTechniqueByNameAmongSeveralOfOnePlugin) {
    const std::string text = "[[technique]]\nplugin = \"glow\"\nname = \"a\"\n[technique.uniforms]\nk = 1.0\n"
                             "[[technique]]\nplugin = \"glow\"\nname = \"b\"\n[technique.uniforms]\nk = 1.0\n";
    EXPECT_EQ(edited(text, {{"b", "k", {2.0}}}),
              "[[technique]]\nplugin = \"glow\"\nname = \"a\"\n[technique.uniforms]\nk = 1.0\n"
              "[[technique]]\nplugin = \"glow\"\nname = \"b\"\n[technique.uniforms]\nk = 2.0\n");
}

TEST(ManifestEdit, AddsAMissingKeyAfterTheLastKeyOfTheTable) {
    const std::string text = "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\na = 1.0 # first\n\n"
                             "# the next one\n[[technique]]\nplugin = \"other\"\n";
    EXPECT_EQ(edited(text, {{"glow", "b", {0.5, 0.25}}}),
              "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\na = 1.0 # first\nb = [0.5, 0.25]\n\n"
              "# the next one\n[[technique]]\nplugin = \"other\"\n");
}

TEST(ManifestEdit, CreatesTheUniformsTableAtTheEndOfTheTechniquesSection) {
    const std::string text = "[[technique]]\nplugin = \"glow\"\n[technique.textures]\ntex = \"a.png\"\n\n"
                             "# the next one\n[[technique]]\nplugin = \"other\"\n[replay]\nsize = [8, 8]\n";
    EXPECT_EQ(edited(text, {{"glow", "a", {1.0}}, {"other", "b", {2.0}}, {"glow", "c", {3.0}}}),
              "[[technique]]\nplugin = \"glow\"\n[technique.textures]\ntex = \"a.png\"\n[technique.uniforms]\na = 1.0\n"
              "c = 3.0\n\n# the next one\n[[technique]]\nplugin = \"other\"\n[technique.uniforms]\nb = 2.0\n"
              "[replay]\nsize = [8, 8]\n");
}

// The material editor's values go into [technique.material] the same targeted way: a key there
// is replaced in place, a missing one added to that table (created when the technique has
// none), and a uniform of the same name is not touched.
TEST(ManifestEdit, WritesMaterialValuesIntoTheTechniquesMaterialTable) {
    const std::string text = "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\ndiffuse = 1.0\n"
                             "[technique.material]\ndiffuse = [1.0, 0.5, 0.25]  # warm\n\n"
                             "[[technique]]\nplugin = \"other\"\n";
    EXPECT_EQ(edited(text, {{"glow", "diffuse", {0.5, 0.5, 0.5}, "material"}, {"glow", "shininess", {8.0}, "material"},
                            {"other", "ambient", {0.25, 0.25, 0.25}, "material"}}),
              "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\ndiffuse = 1.0\n"
              "[technique.material]\ndiffuse = [0.5, 0.5, 0.5]  # warm\nshininess = 8.0\n\n"
              "[[technique]]\nplugin = \"other\"\n[technique.material]\nambient = [0.25, 0.25, 0.25]\n");
}

TEST(ManifestEdit, AddsToTheLastTechniqueAtTheEndOfAFileWithoutANewline) {
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"", {{"glow", "a", {1.0}}}),
              "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\na = 1.0\n");
}

TEST(ManifestEdit, EditsAnInlineUniformsTable) {
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"\nuniforms = { a = 1.0 } # inline\n",
                     {{"glow", "a", {2.0}}, {"glow", "b", {3.0}}}),
              "[[technique]]\nplugin = \"glow\"\nuniforms = { a = 2.0, b = 3.0 } # inline\n");
}

TEST(ManifestEdit, KeepsDottedKeysDotted) {
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"\nuniforms.a = 1.0\n", {{"glow", "b", {3.0}}}),
              "[[technique]]\nplugin = \"glow\"\nuniforms.a = 1.0\nuniforms.b = 3.0\n");
}

TEST(ManifestEdit, CountsColumnsInCharactersNotBytes) {
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\n\"é\" = 1.0\n", {{"glow", "é", {0.5}}}),
              "[[technique]]\nplugin = \"glow\"\n[technique.uniforms]\n\"é\" = 0.5\n");
}

TEST(ManifestEdit, AnUnknownTechniqueIsAnErrorAndNothingIsWritten) {
    auto out = apply_uniform_edits("[[technique]]\nplugin = \"glow\"\n", {{"nope", "a", {1.0}}}, "ws/workspace.toml");
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(format_diagnostic(out.error()),
              "ws/workspace.toml: error: cannot save uniform 'a': expected a [[technique]] named 'nope' in the manifest");
}

TEST(ManifestEdit, MalformedTomlIsAnErrorWithItsPosition) {
    auto out = apply_uniform_edits("[[technique]]\nplugin = \n", {{"glow", "a", {1.0}}}, "ws/workspace.toml");
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(out.error().line, 2);
    EXPECT_NE(out.error().message.find("malformed TOML"), std::string::npos);
}

TEST(ManifestEdit, NumbersAreTheShortestTextOfTheirFloat) {
    EXPECT_EQ(format_toml_number(static_cast<double>(0.35f)), "0.35");
    EXPECT_EQ(format_toml_number(2.0), "2.0");
    EXPECT_EQ(format_toml_number(-1e-7), "-1e-07");
    EXPECT_EQ(format_toml_number(100000.25), "100000.25");
    EXPECT_EQ(format_toml_number(0.1), "0.1");  // not a float: the shortest double
}

}  // namespace
}  // namespace tamarin
