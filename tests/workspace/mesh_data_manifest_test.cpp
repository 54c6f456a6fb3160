// [scene.mesh.attributes], indices and primitive, and the orthographic camera as the manifest
// reads them: what a workspace may write, and the line and column of every mistake in it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "temp_folder.h"
#include "workspace/workspace.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view k_technique = "[[technique]]\nplugin = \"basic\"\n";

Expected<Workspace> load(const testing::TempFolder& folder, const std::string& manifest) {
    folder.write("workspace.toml", manifest + std::string(k_technique));
    return load_workspace(folder.path());
}

// Fixtures start on line 1 (TempFolder drops the raw string's first newline); positions are
// counted by hand from them.
void expect_error(const Expected<Workspace>& result, int line, int column, const std::string& message) {
    ASSERT_FALSE(result.ok()) << "expected: " << message;
    EXPECT_EQ(result.error().message, message);
    EXPECT_EQ(result.error().line, line) << result.error().message;
    EXPECT_EQ(result.error().column, column) << result.error().message;
}

TEST(MeshDataManifest, AttributesOfEveryTypeIndicesAndPrimitiveAreRead) {
    testing::TempFolder folder;
    folder.write("workspace.toml", R"(
[scene.mesh]
primitive = "triangle_strip"
indices = [0, 1, 2, 2, 1, 0]
[scene.mesh.attributes]
a_position = { type = "vec3", data = [[0, 0, 0], [1, 0, 0], [0, 1, 0]] }
a_id = { type = "int", data = [-2147483648, 0, 2147483647] }
a_mask = { type = "uvec2", data = [4294967295, 0xFF, 0, 1, 2, 3] }
a_weight = { type = "float", data = [0.25, 0.5, 1e-3] }
[[technique]]
plugin = "basic"
attributes = { rm_Vertex = "a_position" }
)");
    const auto w = load_workspace(folder.path());
    ASSERT_TRUE(w.ok()) << format_diagnostic(w.error());
    const MeshDesc& mesh = w->scene.mesh;
    ASSERT_TRUE(mesh.is_inline());
    EXPECT_EQ(mesh.primitive, Primitive::triangle_strip);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0}));
    ASSERT_EQ(mesh.attributes.size(), 4u);
    // In the manifest's order, nested or flat alike, integers exact.
    EXPECT_EQ(mesh.attributes[0].name, "a_position");
    EXPECT_EQ(mesh.attributes[0].values, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_EQ(std::string(attribute_type_name(mesh.attributes[1].type)), "int");
    EXPECT_EQ(mesh.attributes[1].values, (std::vector<double>{-2147483648.0, 0, 2147483647.0}));
    EXPECT_EQ(std::string(attribute_type_name(mesh.attributes[2].type)), "uvec2");
    EXPECT_EQ(mesh.attributes[2].values.front(), 4294967295.0);
    EXPECT_EQ(mesh.attributes[3].type.scalar, AttributeScalar::f32);
    EXPECT_EQ(w->techniques.front().attributes.at("rm_Vertex"), "a_position");
}

TEST(MeshDataManifest, ACountThatIsNotWholeVerticesIsAnErrorAtTheData) {
    testing::TempFolder folder;
    expect_error(load(folder, R"(
[scene.mesh.attributes]
a_position = { type = "vec3", data = [0, 0, 0, 1, 0] }
)"),
                 2, 38, "'data' of attribute 'a_position' has 5 numbers, not a multiple of 3 (one vec3 per vertex)");
    expect_error(load(folder, R"(
[scene.mesh.attributes]
a_position = { type = "vec2", data = [[0, 0], [1, 0, 0]] }
)"),
                 2, 47, "vertex 1 of attribute 'a_position' has 3 numbers; a vec2 has 2");
}

TEST(MeshDataManifest, AttributesOfUnequalVertexCountsAreAnErrorAtTheLaterOne) {
    testing::TempFolder folder;
    expect_error(load(folder, R"(
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
a_color = { type = "vec4", data = [1, 1, 1, 1, 0, 0, 0, 1] }
)"),
                 3, 1, "attribute 'a_color' has 2 vertices but 'a_position' has 3; every attribute gives one value per vertex");
}

TEST(MeshDataManifest, AnIndexOutOfRangeIsAnErrorAtThatIndex) {
    testing::TempFolder folder;
    expect_error(load(folder, R"(
[scene.mesh]
indices = [0, 1, 3]
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
)"),
                 2, 18, "index 3 at element 3 is out of range: the mesh has 3 vertices, numbered 0..2");
    expect_error(load(folder, R"(
[scene.mesh]
indices = [0, -1, 2]
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
)"),
                 2, 15, "index -1 at element 2 is out of range: the mesh has 3 vertices, numbered 0..2");
}

TEST(MeshDataManifest, AnUnknownPrimitiveIsAnErrorWithTheNearestName) {
    testing::TempFolder folder;
    expect_error(load(folder, R"(
[scene.mesh]
primitive = "triangle_fans"
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
)"),
                 2, 13,
                 "'primitive' must be one of points, lines, line_strip, line_loop, triangles, triangle_strip, "
                 "triangle_fan, quads, quad_strip; got 'triangle_fans'; did you mean 'triangle_fan'?");
}

TEST(MeshDataManifest, AVertexCountThePrimitiveCannotUseIsAnError) {
    testing::TempFolder folder;
    expect_error(load(folder, R"(
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1, 1, 1] }
)"),
                 2, 1, "primitive 'triangles' needs a multiple of 3 vertices, got 4");
    expect_error(load(folder, R"(
[scene.mesh]
primitive = "lines"
indices = [0, 1, 2]
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
)"),
                 3, 11, "primitive 'lines' needs a multiple of 2 indices, got 3");
}

TEST(MeshDataManifest, IntegerAttributesTakeOnlyIntegersOfTheirRange) {
    testing::TempFolder folder;
    expect_error(load(folder, R"(
[scene.mesh]
primitive = "points"
[scene.mesh.attributes]
a_id = { type = "uint", data = [1, -1] }
)"),
                 4, 36, "'data' of attribute 'a_id' (uint) must hold integers in 0..4294967295, got -1");
    expect_error(load(folder, R"(
[scene.mesh]
primitive = "points"
[scene.mesh.attributes]
a_id = { type = "int", data = [1, 2.5] }
)"),
                 4, 35, "'data' of attribute 'a_id' (int) must hold integers in -2147483648..2147483647, got float");
    expect_error(load(folder, R"(
[scene.mesh]
primitive = "points"
[scene.mesh.attributes]
a_id = { type = "ivec5", data = [1] }
)"),
                 4, 17,
                 "'type' must be one of float, vec2, vec3, vec4, int, ivec2, ivec3, ivec4, uint, uvec2, uvec3, uvec4; "
                 "got 'ivec5'; did you mean 'ivec2'?");
}

TEST(MeshDataManifest, InlineVerticesExcludeKindsFilesAndBuiltinNames) {
    testing::TempFolder folder;
    expect_error(load(folder, R"(
[scene.mesh]
kind = "cube"
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
)"),
                 2, 8, "'kind' does not apply to vertices given in [scene.mesh.attributes]; remove one of them");
    expect_error(load(folder, R"(
[scene.mesh]
primitive = "points"
)"),
                 2, 13,
                 "'primitive' only applies to vertices given in [scene.mesh.attributes] (built-in kinds and model "
                 "files are triangle lists)");
    expect_error(load(folder, R"(
[scene.mesh.attributes]
gl_Vertex = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
)"),
                 2, 1,
                 "'gl_Vertex' is not a vertex input name: expected a GLSL identifier (letters, digits, '_', not "
                 "starting with a digit or 'gl_'), the name of the shader's 'in' variable");
}

TEST(MeshDataManifest, ATechniqueMapsInputsOnlyToStreamsOrAttributesThatExist) {
    testing::TempFolder folder;
    folder.write("workspace.toml", R"(
[scene.mesh.attributes]
a_position = { type = "vec2", data = [0, 0, 1, 0, 0, 1] }
[[technique]]
plugin = "basic"
attributes = { rm_Vertex = "a_positon" }
)");
    expect_error(load_workspace(folder.path()), 5, 28,
                 "'rm_Vertex' must name a mesh stream or an attribute of [scene.mesh.attributes] (position, normal, "
                 "tangent, texcoord, color, a_position); got 'a_positon'; did you mean 'a_position'?");
}

TEST(MeshDataManifest, AVerticesFileHoldsWhatTheManifestWouldSayInline) {
    testing::TempFolder folder;
    const std::string body = "primitive = \"triangle_fan\"\nindices = [3, 2, 1, 0]\n";
    const std::string attributes = "a_position = { type = \"vec2\", data = [[0, 0], [1, 0], [1, 1], [0, 1]] }\n"
                                   "a_id = { type = \"uint\", data = [4294967295, 1, 2, 3] }\n";
    folder.write("geometry/quad.toml", body + "[attributes]\n" + attributes);
    const auto from_file = load(folder, "[scene.mesh]\nvertices = \"geometry/quad.toml\"\n");
    ASSERT_TRUE(from_file.ok()) << format_diagnostic(from_file.error());
    const auto in_line = load(folder, "[scene.mesh]\n" + body + "[scene.mesh.attributes]\n" + attributes);
    ASSERT_TRUE(in_line.ok()) << format_diagnostic(in_line.error());
    const MeshDesc& a = from_file->scene.mesh;
    const MeshDesc& b = in_line->scene.mesh;
    EXPECT_EQ(a.vertices_file, fs::canonical(folder.path() / "geometry/quad.toml"));
    EXPECT_EQ(a.primitive, b.primitive);
    EXPECT_EQ(a.indices, b.indices);
    ASSERT_EQ(a.attributes.size(), b.attributes.size());
    for (std::size_t i = 0; i < a.attributes.size(); ++i) {
        EXPECT_EQ(a.attributes[i].name, b.attributes[i].name);
        EXPECT_EQ(a.attributes[i].values, b.attributes[i].values);
    }
}

TEST(MeshDataManifest, AMistakeInAVerticesFileIsReportedAtItsOwnLine) {
    testing::TempFolder folder;
    const fs::path file = folder.write("quad.toml", R"(
primitive = "points"
indices = [0, 9]
[attributes]
a_position = { type = "vec2", data = [[0, 0], [1, 0]] }
)");
    const auto w = load(folder, "[scene.mesh]\nvertices = \"quad.toml\"\n");
    ASSERT_FALSE(w.ok());
    EXPECT_EQ(w.error().file, fs::canonical(file).string());
    EXPECT_EQ(w.error().line, 2);
    EXPECT_EQ(w.error().column, 15);
    EXPECT_EQ(w.error().message, "index 9 at element 2 is out of range: the mesh has 2 vertices, numbered 0..1");
}

TEST(MeshDataManifest, AVerticesFileIsConfinedAndExclusive) {
    testing::TempFolder folder, outside;
    outside.write("quad.toml", "[attributes]\na_position = { type = \"vec2\", data = [0, 0, 1, 0, 0, 1] }\n");
    const auto escape = load(folder, "[scene.mesh]\nvertices = \"" + (outside.path() / "quad.toml").string() + "\"\n");
    ASSERT_FALSE(escape.ok());
    EXPECT_EQ(escape.error().line, 2);
    folder.write("quad.toml", "[attributes]\na_position = { type = \"vec2\", data = [0, 0, 1, 0, 0, 1] }\n");
    expect_error(load(folder, "[scene.mesh]\nvertices = \"quad.toml\"\nprimitive = \"points\"\n"), 3, 13,
                 "'primitive' does not apply with a 'vertices' file (which holds the primitive, indices and "
                 "attributes); remove one of them");
}

TEST(MeshDataManifest, AnOrthographicCameraTakesABoxOrPixels) {
    testing::TempFolder folder;
    auto box = load(folder, "[scene.camera]\nprojection = \"orthographic\"\northo = [-2, 2, -1, 1]\nnear = -1\nfar = 1\n");
    ASSERT_TRUE(box.ok()) << format_diagnostic(box.error());
    EXPECT_EQ(box->scene.camera.projection, Projection::orthographic);
    EXPECT_EQ(box->scene.camera.ortho, glm::dvec4(-2, 2, -1, 1));
    EXPECT_EQ(box->scene.camera.near_plane, -1.0);  // a box may start behind the eye
    // `ortho` alone says orthographic.
    auto pixels = load(folder, "[scene.camera]\northo = \"pixels\"\n");
    ASSERT_TRUE(pixels.ok()) << format_diagnostic(pixels.error());
    EXPECT_EQ(pixels->scene.camera.projection, Projection::orthographic);
    EXPECT_TRUE(pixels->scene.camera.ortho_pixels);
}

TEST(MeshDataManifest, OrthographicMistakesAreErrorsAtTheirKey) {
    testing::TempFolder folder;
    expect_error(load(folder, "[scene.camera]\northo = \"pixel\"\n"), 2, 9,
                 "'ortho' must be [left, right, bottom, top] or \"pixels\"; got 'pixel'; did you mean 'pixels'?");
    expect_error(load(folder, "[scene.camera]\nprojection = \"perspective\"\northo = [0, 1, 0, 1]\n"), 3, 9,
                 "'ortho' is for projection = \"orthographic\"; remove it or change 'projection'");
    expect_error(load(folder, "[scene.camera]\northo = [1, 1, 0, 1]\n"), 2, 9,
                 "'ortho' = [left, right, bottom, top] needs left != right and bottom != top, got [1, 1, 0, 1]");
    expect_error(load(folder, "[scene.camera]\nprojection = \"orthographic\"\nfov_y = 60\n"), 3, 9,
                 "'fov_y' is for a perspective camera; an orthographic one has 'ortho' = [left, right, bottom, top]");
    expect_error(load(folder, "[scene.camera]\nprojection = \"orthografic\"\n"), 2, 14,
                 "'projection' must be one of perspective, orthographic, identity; got 'orthografic'; did you mean 'orthographic'?");
    // A perspective camera still needs near > 0.
    expect_error(load(folder, "[scene.camera]\nnear = -1\n"), 2, 8, "'near' must be > 0, got -1");
}

}  // namespace
}  // namespace tamarin
