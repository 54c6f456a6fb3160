// The window's save: tweaked values go into workspace.toml as targeted edits. Everything the
// user wrote that is not one of those values must come out byte for byte.
#include <gtest/gtest.h>

#include <cmath>

#include "manifest/manifest_edit.h"
#include "manifest/manifest_writer.h"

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

// The light editor's saves: keys of one [[scene.lights]] entry, addressed by its index, are
// replaced, added, renamed (removed and added) and removed; the other entries, every comment
// and the file's spacing stay as they were.
std::string table_edited(std::string_view text, const std::vector<TableEdit>& edits) {
    auto out = apply_table_edits(text, edits, "ws/workspace.toml");
    EXPECT_TRUE(out.ok()) << (out.ok() ? "" : format_diagnostic(out.error()));
    return out.ok() ? *out : std::string();
}

const std::string k_lights =
    "[scene]\nclear_color = [0, 0, 0, 1]\n\n# the key light\n[[scene.lights]]\nposition = [0, 3, 0]  # above\n"
    "diffuse  =  0.8   # grey\n\n# the rim\n[[scene.lights]]\ntype = \"spot\"\nposition = [1, 1, 1]\nspot_cutoff = 40 # wide\n"
    "spot_exponent = 2\n\n[replay]\nsize = [8, 8]\n";

TEST(ManifestEdit, ReplacesAKeyOfTheArrayOfTablesEntryGivenByIndex) {
    EXPECT_EQ(table_edited(k_lights, {TableEdit::set("scene.lights[1]", "position", {2.0, 0.5, 1.0})}),
              "[scene]\nclear_color = [0, 0, 0, 1]\n\n# the key light\n[[scene.lights]]\nposition = [0, 3, 0]  # above\n"
              "diffuse  =  0.8   # grey\n\n# the rim\n[[scene.lights]]\ntype = \"spot\"\nposition = [2.0, 0.5, 1.0]\n"
              "spot_cutoff = 40 # wide\nspot_exponent = 2\n\n[replay]\nsize = [8, 8]\n");
    EXPECT_EQ(table_edited(k_lights, {TableEdit::set("scene.lights[0]", "diffuse", {0.5, 0.25, 1.0})}),
              "[scene]\nclear_color = [0, 0, 0, 1]\n\n# the key light\n[[scene.lights]]\nposition = [0, 3, 0]  # above\n"
              "diffuse  =  [0.5, 0.25, 1.0]   # grey\n\n# the rim\n[[scene.lights]]\ntype = \"spot\"\nposition = [1, 1, 1]\n"
              "spot_cutoff = 40 # wide\nspot_exponent = 2\n\n[replay]\nsize = [8, 8]\n");
}

TEST(ManifestEdit, AddsAMissingKeyAfterTheEntrysLastKeyNotAtTheNextOne) {
    EXPECT_EQ(table_edited(k_lights, {TableEdit::set("scene.lights[0]", "specular", {0.25})}),
              "[scene]\nclear_color = [0, 0, 0, 1]\n\n# the key light\n[[scene.lights]]\nposition = [0, 3, 0]  # above\n"
              "diffuse  =  0.8   # grey\nspecular = 0.25\n\n# the rim\n[[scene.lights]]\ntype = \"spot\"\nposition = [1, 1, 1]\n"
              "spot_cutoff = 40 # wide\nspot_exponent = 2\n\n[replay]\nsize = [8, 8]\n");
}

// A spot turned directional: `type` written as a string, `position` renamed `direction` (its
// line goes, the new key comes after the entry's last key) and the spot keys removed with
// their comments.
TEST(ManifestEdit, RenamesAndRemovesKeysOfAnEntry) {
    EXPECT_EQ(table_edited(k_lights, {TableEdit::set_text("scene.lights[1]", "type", "directional"),
                                      TableEdit::remove("scene.lights[1]", "position"),
                                      TableEdit::set("scene.lights[1]", "direction", {1.0, 1.0, 1.0}),
                                      TableEdit::remove("scene.lights[1]", "spot_cutoff"),
                                      TableEdit::remove("scene.lights[1]", "spot_exponent"),
                                      TableEdit::remove("scene.lights[1]", "spot_direction")}),
              "[scene]\nclear_color = [0, 0, 0, 1]\n\n# the key light\n[[scene.lights]]\nposition = [0, 3, 0]  # above\n"
              "diffuse  =  0.8   # grey\n\n# the rim\n[[scene.lights]]\ntype = \"directional\"\ndirection = [1.0, 1.0, 1.0]\n"
              "\n[replay]\nsize = [8, 8]\n");
}

TEST(ManifestEdit, EditsAnEntryWithoutKeysAndASingleTable) {
    EXPECT_EQ(table_edited("[[scene.lights]] # default\n\n[[scene.lights]]\n",
                           {TableEdit::set("scene.lights[0]", "ambient", {0.5})}),
              "[[scene.lights]] # default\nambient = 0.5\n\n[[scene.lights]]\n");
    EXPECT_EQ(table_edited("[scene.light]\nposition = [3, 4, 5]\n[scene.mesh]\nkind = \"sphere\"\n",
                           {TableEdit::set("scene.light", "position", {1.0, 2.0, 3.0}),
                            TableEdit::set_text("scene.light", "space", "eye")}),
              "[scene.light]\nposition = [1.0, 2.0, 3.0]\nspace = \"eye\"\n[scene.mesh]\nkind = \"sphere\"\n");
}

TEST(ManifestEdit, EditsInlineAndDottedEntries) {
    EXPECT_EQ(table_edited("[scene]\nlights = [{ type = \"spot\", spot_cutoff = 20 }, { diffuse = 1 }]\n",
                           {TableEdit::remove("scene.lights[0]", "spot_cutoff"), TableEdit::set_text("scene.lights[0]", "type", "point"),
                            TableEdit::remove("scene.lights[1]", "diffuse"), TableEdit::set("scene.lights[1]", "specular", {0.5})}),
              "[scene]\nlights = [{ type = \"point\" }, { specular = 0.5 }]\n");
    EXPECT_EQ(table_edited("[scene]\n  light.position = [3, 4, 5]\n[replay]\nframes = 1\n",
                           {TableEdit::set("scene.light", "diffuse", {0.5})}),
              "[scene]\n  light.position = [3, 4, 5]\nlight.diffuse = 0.5\n[replay]\nframes = 1\n");
}

TEST(ManifestEdit, AMissingEntryIsAnErrorNamingItAndNothingIsWritten) {
    auto out = apply_table_edits(k_lights, {TableEdit::set("scene.lights[2]", "diffuse", {1.0})},
                                 "ws/workspace.toml");
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(format_diagnostic(out.error()),
              "ws/workspace.toml: error: cannot save 'diffuse': expected a table [scene.lights[2]] in the manifest");
}

TEST(ManifestEdit, NumbersAreTheShortestTextOfTheirFloat) {
    EXPECT_EQ(toml_number(static_cast<double>(0.35f)), "0.35");
    EXPECT_EQ(toml_number(2.0), "2.0");
    EXPECT_EQ(toml_number(-1e-7), "-1e-07");
    EXPECT_EQ(toml_number(100000.25), "100000.25");
    EXPECT_EQ(toml_number(0.1), "0.1");  // not a float: the shortest double
}


// The hostile saves of issue 26: each must come out reading back as the values shown, or be
// refused with the text unchanged; never a file that means something else.
TEST(ManifestEdit, AByteOrderMarkDoesNotShiftAValueOnLineOne) {
    EXPECT_EQ(edited("\xEF\xBB\xBFtechnique = [{ plugin = \"glow\", uniforms = { k = 1.0 } }]\n", {{"glow", "k", {2.0}}}),
              "\xEF\xBB\xBFtechnique = [{ plugin = \"glow\", uniforms = { k = 2.0 } }]\n");
}

TEST(ManifestEdit, ANewTableIsNeverInsertedInsideAMultiLineString) {
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"\nnotes = \"\"\"\n# Heading\n# more\"\"\"\n\n[replay]\nframes = 1\n",
                     {{"glow", "k", {2.0}}}),
              "[[technique]]\nplugin = \"glow\"\nnotes = \"\"\"\n# Heading\n# more\"\"\"\n[technique.uniforms]\nk = 2.0\n\n"
              "[replay]\nframes = 1\n");
}

TEST(ManifestEdit, AStructMemberIsSavedInTheTableThatSetsIt) {
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"\n[technique.uniforms.light]\nposition = [1.0, 2.0, 3.0]\n",
                     {{"glow", "light.position", {4.0, 5.0, 6.0}}, {"glow", "light.color", {0.5}}}),
              "[[technique]]\nplugin = \"glow\"\n[technique.uniforms.light]\nposition = [4.0, 5.0, 6.0]\ncolor = 0.5\n");
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"\nuniforms = { lights = [{ color = 0.0 }, { color = 0.0 }] }\n",
                     {{"glow", "lights[1].color", {0.25}}}),
              "[[technique]]\nplugin = \"glow\"\nuniforms = { lights = [{ color = 0.0 }, { color = 0.25 }] }\n");
}

TEST(ManifestEdit, AMemberAddedToADottedKeyInsideAnInlineTableStaysInsideIt) {
    EXPECT_EQ(edited("[[technique]]\nplugin = \"glow\"\nuniforms = { l.position = [1.0, 2.0, 3.0] }\n",
                     {{"glow", "l.color", {0.5}}}),
              "[[technique]]\nplugin = \"glow\"\nuniforms = { l.position = [1.0, 2.0, 3.0], l.color = 0.5 }\n");
}

TEST(ManifestEdit, ANumberThatIsNotFiniteIsRefusedAndNothingIsWritten) {
    for (double bad : {std::nan(""), 1.0 / 0.0}) {
        auto out = apply_uniform_edits("[[technique]]\nplugin = \"glow\"\n", {{"glow", "k", {bad}}}, "ws/workspace.toml");
        ASSERT_FALSE(out.ok());
        EXPECT_NE(out.error().message.find("not a finite number"), std::string::npos) << out.error().message;
        auto table = apply_table_edits("[scene.light]\ntype = \"point\"\n", {TableEdit::set("scene.light", "diffuse", {bad})},
                                       "ws/workspace.toml");
        ASSERT_FALSE(table.ok());
    }
}

TEST(ManifestEdit, LinesAddedToACrlfFileEndInCrlf) {
    EXPECT_EQ(edited("[[technique]]\r\nplugin = \"glow\"\r\n", {{"glow", "k", {2.0}}}),
              "[[technique]]\r\nplugin = \"glow\"\r\n[technique.uniforms]\r\nk = 2.0\r\n");
    EXPECT_EQ(table_edited("[scene.light]\r\ntype = \"point\"\r\n", {TableEdit::set("scene.light", "diffuse", {0.5})}),
              "[scene.light]\r\ntype = \"point\"\r\ndiffuse = 0.5\r\n");
}

}  // namespace
}  // namespace tamarin
