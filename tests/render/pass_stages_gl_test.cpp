// Geometry and tessellation stages in a pass ([[technique.pass]] geometry_shader, tess_control,
// tess_evaluation, patch_vertices, tess_outer/tess_inner), checked by what they must do to the
// pixels and to GL's primitive count. ortho = "pixels" puts pixel centres at (x + 0.5, y + 0.5),
// never on an edge the shaders below emit, so coverage is exact.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "headless_gl.h"
#include "plan_folder.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

constexpr int k_size = 64;

const char* k_points_scene = R"(
[scene.camera]
ortho = "pixels"
[scene.mesh]
primitive = "points"
[scene.mesh.attributes]
a_position = { type = "vec2", data = [[10, 10], [40, 20], [20, 50]] }
)";

const char* k_pass_vert = R"(#version 450 core
in vec2 a_position;
out vec2 v_position;
void main() { v_position = a_position; gl_Position = vec4(a_position, 0.0, 1.0); }
)";

// A square of 2 × u_half pixels around each point; u_half is read by this stage alone.
const char* k_quad_geom = R"(#version 450 core
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;
in vec2 v_position[];
uniform mat4 u_model_view_projection;
uniform float u_half;
void corner(vec2 d) { gl_Position = u_model_view_projection * vec4(v_position[0] + d * u_half, 0.0, 1.0); EmitVertex(); }
void main() { corner(vec2(-1, -1)); corner(vec2(1, -1)); corner(vec2(-1, 1)); corner(vec2(1, 1)); EndPrimitive(); }
)";

const char* k_white_frag = R"(#version 450 core
out vec4 colour;
void main() { colour = vec4(1.0); }
)";

// A quad patch of four corners: the unit square scaled to the frame, y displaced to
// v × height(x); `height` is the analytic surface the test compares against.
const char* k_surface_tese = R"(#version 450 core
layout(quads, equal_spacing, ccw) in;
uniform mat4 u_model_view_projection;
float height(float x) { return 24.0 + 12.0 * sin(6.28318530717958647692 * x / 64.0); }
void main() {
    vec2 bottom = mix(gl_in[0].gl_Position.xy, gl_in[1].gl_Position.xy, gl_TessCoord.x);
    vec2 top = mix(gl_in[3].gl_Position.xy, gl_in[2].gl_Position.xy, gl_TessCoord.x);
    vec2 p = mix(bottom, top, gl_TessCoord.y);
    gl_Position = u_model_view_projection * vec4(p.x, p.y * height(p.x), 0.0, 1.0);
}
)";

// Levels from a uniform the control stage alone reads.
const char* k_levels_tesc = R"(#version 450 core
layout(vertices = 4) out;
uniform float u_level;
void main() {
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    if (gl_InvocationID == 0) {
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = u_level;
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = u_level;
    }
}
)";

const char* k_patch_scene = R"(
[scene.camera]
ortho = "pixels"
[scene.mesh]
primitive = "points"
[scene.mesh.attributes]
a_position = { type = "vec2", data = [[0, 0], [64, 0], [64, 1], [0, 1]] }
)";

class PassStages : public testing::HeadlessGl {
protected:
    // Writes `files` and a workspace of `scene` and one [[technique.pass]] (`pass` keys after
    // vertex and fragment), plans and renders it into a float frame; empty on failure, with
    // every diagnostic in m_report.
    Image render(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& files,
                 const std::string& pass, const std::string& technique = "", GLuint* primitives = nullptr) {
        m_folder.write("p.vert", k_pass_vert);
        m_folder.write("p.frag", k_white_frag);
        for (const auto& [name, text] : files) m_folder.write(name, text);
        m_folder.write("workspace.toml", scene + "\n[[technique]]\nname = \"t\"\n" + technique +
                                             "[[technique.pass]]\nvertex = \"p.vert\"\nfragment = \"p.frag\"\n"
                                             "cull = \"none\"\n" +
                                             pass + "[replay]\nsize = [64, 64]\n");
        auto plan = testing::plan_folder_without_plugins(m_folder.path());
        if (!plan) return {};
        m_report = Diagnostics{};
        auto renderer = WorkspaceRenderer::create(std::move(*plan), k_size, k_size, FramePrecision::float32, m_report);
        for (const auto& d : m_report)
            EXPECT_TRUE(d.severity != Severity::error && d.severity != Severity::warning) << format_diagnostic(d);
        if (!renderer) return {};
        gl::Query query = gl::Query::create();
        if (primitives) glBeginQuery(GL_PRIMITIVES_GENERATED, query.name());
        auto image = renderer->render_image(0, {});
        if (primitives) {
            glEndQuery(GL_PRIMITIVES_GENERATED);
            glGetQueryObjectuiv(query.name(), GL_QUERY_RESULT, primitives);
        }
        EXPECT_TRUE(image.ok()) << (image.ok() ? "" : format_diagnostic(image.error()));
        return image.ok() ? *image : Image{};
    }
    // The plan's or the renderer's first error for the workspace, "" when it builds.
    std::string first_error(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& files,
                            const std::string& pass) {
        m_folder.write("p.vert", k_pass_vert);
        m_folder.write("p.frag", k_white_frag);
        for (const auto& [name, text] : files) m_folder.write(name, text);
        m_folder.write("workspace.toml", scene + "\n[[technique]]\nname = \"t\"\n"
                                                 "[[technique.pass]]\nvertex = \"p.vert\"\nfragment = \"p.frag\"\n" +
                                             pass);
        return testing::build_folder(m_folder.path(), k_size, FramePrecision::float32).first_problem;
    }
    static float red(const Image& image, int x, int y) {  // y from the bottom, as GL counts
        const auto* p = reinterpret_cast<const float*>(image.pixels.data());
        return p[(static_cast<std::size_t>(image.height - 1 - y) * image.width + x) * image.channels];
    }
    std::string workspace_file() const { return (m_folder.path() / "workspace.toml").string(); }
    testing::TempFolder m_folder;
    Diagnostics m_report;
};

TEST_F(PassStages, AGeometryShaderEmitsAQuadPerPointCoveringExactlyItsPixels) {
    const Image image = render(k_points_scene, {{"quad.geom", k_quad_geom}}, "geometry_shader = \"quad.geom\"\n",
                               "uniforms = { u_half = 3.0 }\nsemantics = { u_model_view_projection = \"model_view_projection\" }\n");
    ASSERT_FALSE(image.empty());
    std::set<std::pair<int, int>> expected;
    for (const auto& [cx, cy] : {std::pair{10, 10}, {40, 20}, {20, 50}})
        for (int y = cy - 3; y < cy + 3; ++y)
            for (int x = cx - 3; x < cx + 3; ++x) expected.insert({x, y});
    std::set<std::pair<int, int>> lit;
    for (int y = 0; y < k_size; ++y)
        for (int x = 0; x < k_size; ++x)
            if (red(image, x, y) != 0.0f) lit.insert({x, y});
    EXPECT_EQ(lit, expected);
}

TEST_F(PassStages, APatchAtKnownLevelsGivesTheExpectedPrimitiveCount) {
    // Quads at equal integer levels n: an n × n grid, two triangles a cell, per patch.
    for (const int n : {4, 7}) {
        GLuint primitives = 0;
        const std::string levels = std::to_string(n);
        const Image image = render(k_patch_scene, {{"surface.tese", k_surface_tese}},
                                   "tess_evaluation = \"surface.tese\"\npatch_vertices = 4\ntess_outer = [" + levels +
                                       ", " + levels + ", " + levels + ", " + levels + "]\ntess_inner = [" + levels +
                                       ", " + levels + "]\n",
                                   "semantics = { u_model_view_projection = \"model_view_projection\" }\n", &primitives);
        ASSERT_FALSE(image.empty());
        EXPECT_EQ(primitives, static_cast<GLuint>(2 * n * n)) << "levels " << n;
    }
}

TEST_F(PassStages, ADisplacedSurfaceMatchesItsAnalyticHeight) {
    // 64 segments across 64 pixels: the tessellated top edge is the chord of height() between
    // whole pixels, within max|height''| / 8 = 12 (2π/64)² / 8 ≈ 0.015 px of the curve. A column
    // is lit up to the pixel centres under the edge, so its count of lit pixels is the height at
    // the column's centre, rounded at the half: within 0.5 + 0.015 of it.
    constexpr double k_tolerance = 0.5 + 0.02;
    const Image image = render(k_patch_scene, {{"levels.tesc", k_levels_tesc}, {"surface.tese", k_surface_tese}},
                               "tess_control = \"levels.tesc\"\ntess_evaluation = \"surface.tese\"\npatch_vertices = 4\n",
                               "uniforms = { u_level = 64.0 }\nsemantics = { u_model_view_projection = \"model_view_projection\" }\n");
    ASSERT_FALSE(image.empty());
    for (int x = 0; x < k_size; ++x) {
        int column = 0;
        for (int y = 0; y < k_size; ++y) column += red(image, x, y) != 0.0f ? 1 : 0;
        const double height = 24.0 + 12.0 * std::sin(2.0 * std::numbers::pi * (x + 0.5) / 64.0);
        EXPECT_NEAR(column, height, k_tolerance) << "column " << x;
    }
}

TEST_F(PassStages, AShaderFileGivenToTheModelKeyNamesTheRightKey) {
    const std::string error = first_error(k_points_scene, {{"quad.geom", k_quad_geom}}, "geometry = \"quad.geom\"\n");
    EXPECT_EQ(error, workspace_file() +
                         ":13:12: error: 'geometry' names what the pass draws (a mesh or a model file); 'quad.geom' is "
                         "a shader: write geometry_shader = \"quad.geom\"");
    const std::string tese = first_error(k_points_scene, {{"s.tese", k_surface_tese}}, "geometry = \"s.tese\"\n");
    EXPECT_NE(tese.find("write tess_evaluation = \"s.tese\""), std::string::npos) << tese;
}

TEST_F(PassStages, AStageTheShadersVersionLacksIsAnErrorAtTheManifestLine) {
    std::string old_geometry = k_quad_geom;
    old_geometry.replace(0, std::string("#version 450 core").size(), "#version 140");
    const std::string error = first_error(k_points_scene, {{"quad.geom", old_geometry}}, "geometry_shader = \"quad.geom\"\n");
    EXPECT_EQ(error.rfind(workspace_file() + ":13:19: error: geometry_shader: '", 0), 0u) << error;
    EXPECT_NE(error.find("is GLSL 140, which has no geometry shaders: they need #version 150 or later"), std::string::npos)
        << error;
    std::string old_tess = k_surface_tese;
    old_tess.replace(0, std::string("#version 450 core").size(), "#version 330 core");
    const std::string tess = first_error(k_patch_scene, {{"s.tese", old_tess}}, "tess_evaluation = \"s.tese\"\n");
    EXPECT_NE(tess.find(":13:19: error: tess_evaluation: "), std::string::npos) << tess;
    EXPECT_NE(tess.find("need #version 400 or later"), std::string::npos) << tess;
}

TEST_F(PassStages, ACompileErrorInAStageNamesItsOwnFileAndLine) {
    std::string broken = k_quad_geom;
    broken.replace(broken.find("EndPrimitive();"), 15, "EndPrimitive() oops;");
    const std::string error = first_error(k_points_scene, {{"quad.geom", broken}}, "geometry_shader = \"quad.geom\"\n");
    EXPECT_NE(error.find("quad.geom:8:"), std::string::npos) << error;
}

TEST_F(PassStages, AGeometryShaderTakingAnotherPrimitiveThanThePassDrawsIsAnError) {
    std::string lines = k_quad_geom;
    lines.replace(lines.find("layout(points) in;"), 18, "layout(lines) in;");
    const std::string error = first_error(k_points_scene, {{"quad.geom", lines}}, "geometry_shader = \"quad.geom\"\n");
    EXPECT_NE(error.find("geometry_shader: '"), std::string::npos) << error;
    EXPECT_NE(error.find("takes lines (layout(lines) in) but the pass draws points"), std::string::npos) << error;
}

}  // namespace
}  // namespace tamarin
