// Issue 25: programs a GL driver takes, drawn as GL draws them. Each case is a workspace written
// as a user would (shaders and workspace.toml in a folder), rendered by Tamarin
// (conformance_fixture.h), and drawn again by a plain GL program in the same context
// (plain_gl.h); the bytes must be identical, and the
// values the case is about are checked too, so two identical wrong pictures do not pass. Every
// frame is legacy colour (the stored byte is what the shader wrote) and every value is
// constant over a primitive or exact at pixel centres, so no tolerance is needed.
//
// [SECTION] Core-profile built-ins (bug 1)
// [SECTION] One-element arrays (bug 2)
// [SECTION] Legacy attributes from inline data (bug 3)
// [SECTION] Quads and quad strips (gap 4)
// [SECTION] Non-finite uniform values (gap 5)
// [SECTION] Mipmap filters, level range, LOD clamp, border (gap 6)
// [SECTION] Constant attribute values (gap 8)
// [SECTION] Two texture-coordinate sets of a model (gap 9)
// [SECTION] The identity projection (gap 10)
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include "conformance_fixture.h"
#include "plain_gl.h"
#include "model_files.h"
#include "model/model_import.h"
#include "plan/texture_pixels.h"
#include "manifest/load_workspace.h"
#include "platform/gl_backend.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

using namespace testing;

// [SECTION] Core-profile built-ins (bug 1)

// The fullscreen mesh is one triangle, vertices 0, 1, 2; this shader places it by gl_VertexID
// alone, so no array feeds it, and writes what gl_InstanceID and gl_DepthRange say.
const char* k_vertex_id_vert = R"(#version 330 core
out vec3 v_colour;
void main() {
    const vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
    v_colour = vec3(0.25 + 0.5 * float(gl_InstanceID), gl_DepthRange.far * 0.25, gl_DepthRange.diff * 0.75);
}
)";
const char* k_vertex_id_frag = R"(#version 330 core
in vec3 v_colour;
out vec4 colour;
void main() { colour = vec4(v_colour, 1.0); }
)";

TEST_F(CoreProfile, VertexIdInstanceIdAndDepthRangeDrawAsAPlainCoreContext) {
    const Image tamarin = render(pass_manifest(k_fullscreen, ""), {{"p.vert", k_vertex_id_vert}, {"p.frag", k_vertex_id_frag}});
    ASSERT_FALSE(tamarin.empty()) << report();
    EXPECT_FALSE(reported(Severity::warning, "")) << report();

    testing::PlainGl gl(k_size, k_size, k_clear);
    gl.use_program(k_vertex_id_vert, k_vertex_id_frag);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    const Image plain = gl.read();
    EXPECT_EQ(differing_bytes(tamarin, plain), 0u);
    // Every pixel: instance 0, far 1, far − near 1 (0.25, 0.25, 0.75 as bytes).
    EXPECT_EQ(pixel(tamarin, 0, 0), (std::array<int, 3>{64, 64, 191}));
    EXPECT_EQ(pixel(tamarin, k_size - 1, k_size - 1), (std::array<int, 3>{64, 64, 191}));
}

// [SECTION] One-element arrays (bug 2)

// a: declared with one element; b: four, of which only b[0] is read (active size 1); t: a
// one-element sampler array. Left half: a and b; right half: the texture.
const char* k_array_frag = R"(#version 330 core
uniform float a[1];
uniform vec4 b[4];
uniform sampler2D t[1];
in vec2 v_uv;
out vec4 colour;
void main() {
    colour = v_uv.x < 0.5 ? vec4(a[0], b[0].y, 0.0, 1.0) : texture(t[0], v_uv);
}
)";

TEST_F(CoreProfile, ElementZeroKeysReachArraysOfOneActiveElement) {
    const Image tamarin = render(
        pass_manifest(k_clip_quad,
                      "uniforms = { \"a[0]\" = 0.25, \"b[0]\" = [0, 0.6, 0, 0] }\n"
                      "textures = { \"t[0]\" = { generate = \"checker\", size = 32, cells = 4, filter = \"nearest\" } }\n"),
        {{"p.vert", k_array_vert}, {"p.frag", k_array_frag}});
    ASSERT_FALSE(tamarin.empty()) << report();

    testing::PlainGl gl(k_size, k_size, k_clear);
    gl.use_program(k_array_vert, k_array_frag, {{0, "a_position"}});
    glUniform1f(gl.uniform("a[0]"), 0.25f);
    glUniform4f(gl.uniform("b[0]"), 0.0f, 0.6f, 0.0f, 0.0f);
    glUniform1i(gl.uniform("t[0]"), 0);
    gl.texture_2d(GL_TEXTURE0, generate_checker(32, 4));
    gl.attribute(0, 2, {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
    glDrawArrays(GL_TRIANGLES, 0, 6);
    const Image plain = gl.read();
    EXPECT_EQ(differing_bytes(tamarin, plain), 0u);
    EXPECT_EQ(pixel(tamarin, 4, 4), (std::array<int, 3>{64, 153, 0}));  // 0.25, 0.6 as bytes
    // The checker's cells differ: the texture is bound, not unit 0's nothing.
    EXPECT_NE(pixel(tamarin, 20, 4), pixel(tamarin, 28, 4));
}

TEST_F(CoreProfile, ElementZeroOfAUniformThatIsNotAnArrayIsAnError) {
    const char* frag = R"(#version 330 core
uniform float plain_value;
out vec4 colour;
void main() { colour = vec4(plain_value); }
)";
    const Image tamarin = render(pass_manifest(k_clip_quad, "uniforms = { \"plain_value[0]\" = 0.25 }\n"),
                                 {{"p.vert", k_array_vert}, {"p.frag", frag}});
    EXPECT_TRUE(tamarin.empty());
    // path:line:col at the key's value in workspace.toml.
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:9:")) << report();
    EXPECT_TRUE(reported(Severity::error, "uniform 'plain_value' is not an array")) << report();
}

// [SECTION] Legacy attributes from inline data (bug 3)

// Two triangles over clip space, given as the workspace's own vertices: each legacy input is
// mapped to one of them in [technique.attributes], as Tamarin's own warning recommends.
constexpr const char* k_legacy_mesh = R"([scene.mesh.attributes]
vertex = { type = "vec2", data = [[-1, -1], [1, -1], [1, 1], [-1, -1], [1, 1], [-1, 1]] }
colour = { type = "vec4", data = [0.2, 0.4, 0.6, 1, 0.2, 0.4, 0.6, 1, 0.2, 0.4, 0.6, 1, 0.2, 0.4, 0.6, 1, 0.2, 0.4, 0.6, 1, 0.2, 0.4, 0.6, 1] }
facing = { type = "vec3", data = [0.2, 0.4, 0.8, 0.2, 0.4, 0.8, 0.2, 0.4, 0.8, 0.2, 0.4, 0.8, 0.2, 0.4, 0.8, 0.2, 0.4, 0.8] }
uv1 = { type = "vec2", data = [0.6, 0.8, 0.6, 0.8, 0.6, 0.8, 0.6, 0.8, 0.6, 0.8, 0.6, 0.8] }
second = { type = "vec3", data = [0.75, 0.25, 0.125, 0.75, 0.25, 0.125, 0.75, 0.25, 0.125, 0.75, 0.25, 0.125, 0.75, 0.25, 0.125, 0.75, 0.25, 0.125] }
fog = { type = "float", data = [0.375, 0.375, 0.375, 0.375, 0.375, 0.375] }
)";
constexpr const char* k_legacy_map =
    "attributes = { gl_Vertex = \"vertex\", gl_Color = \"colour\", gl_Normal = \"facing\", "
    "gl_MultiTexCoord1 = \"uv1\", gl_SecondaryColor = \"second\", gl_FogCoord = \"fog\" }\n";

// GLSL 1.10 (no #version): two programs, each reading three of the six legacy inputs.
const char* k_first_legacy_vert = R"(varying vec3 v_colour;
void main() {
    v_colour = vec3(gl_Color.g, gl_Normal.z, gl_MultiTexCoord1.y);
    gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0);
}
)";
const char* k_second_legacy_vert = R"(varying vec3 v_colour;
void main() {
    v_colour = vec3(gl_SecondaryColor.r, gl_FogCoord, gl_Color.b);
    gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0);
}
)";
const char* k_legacy_frag = R"(varying vec3 v_colour;
void main() { gl_FragColor = vec4(v_colour, 1.0); }
)";

// The same vertices through the fixed-function client arrays.
Image plain_legacy_draw(const char* vertex) {
    testing::PlainGl gl(k_size, k_size, k_clear);
    gl.use_program(vertex, k_legacy_frag);
    const auto repeat = [](std::vector<float> one) {
        std::vector<float> all;
        for (int i = 0; i < 6; ++i) all.insert(all.end(), one.begin(), one.end());
        return all;
    };
    gl.array_buffer({-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    gl.array_buffer(repeat({0.2f, 0.4f, 0.6f, 1.0f}));
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, nullptr);
    gl.array_buffer(repeat({0.2f, 0.4f, 0.8f}));
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, nullptr);
    gl.array_buffer(repeat({0.6f, 0.8f}));
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, nullptr);
    glClientActiveTexture(GL_TEXTURE0);
    gl.array_buffer(repeat({0.75f, 0.25f, 0.125f}));
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glSecondaryColorPointer(3, GL_FLOAT, 0, nullptr);
    gl.array_buffer(repeat({0.375f}));
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glFogCoordPointer(GL_FLOAT, 0, nullptr);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    Image image = gl.read();
    for (GLenum array : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY})
        glDisableClientState(array);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    return image;
}

int byte_of(double v) { return static_cast<int>(std::lround(v * 255.0)); }

TEST_F(CompatibilityProfile, EveryLegacyAttributeReadsTheInlineStreamMappedToIt) {
    const std::string manifest = pass_manifest(k_legacy_mesh, k_legacy_map, "first.vert", "p.frag") +
                                 "[[technique]]\nname = \"second\"\ncolor = \"legacy\"\n" + k_legacy_map +
                                 "[[technique.pass]]\nvertex = \"second.vert\"\nfragment = \"p.frag\"\n"
                                 "cull = \"none\"\ndepth = \"off\"\n";
    const std::vector<std::pair<std::string, std::string>> files = {
        {"first.vert", k_first_legacy_vert}, {"second.vert", k_second_legacy_vert}, {"p.frag", k_legacy_frag}};

    const Image first = render(manifest, files, 0);
    ASSERT_FALSE(first.empty()) << report();
    EXPECT_FALSE(reported(Severity::warning, "")) << report();
    EXPECT_EQ(differing_bytes(first, plain_legacy_draw(k_first_legacy_vert)), 0u);
    EXPECT_EQ(pixel(first, 16, 16), (std::array<int, 3>{byte_of(0.4), byte_of(0.8), byte_of(0.8)}));

    const Image second = render(manifest, files, 1);
    ASSERT_FALSE(second.empty()) << report();
    EXPECT_FALSE(reported(Severity::warning, "")) << report();
    EXPECT_EQ(differing_bytes(second, plain_legacy_draw(k_second_legacy_vert)), 0u);
    EXPECT_EQ(pixel(second, 16, 16), (std::array<int, 3>{byte_of(0.75), byte_of(0.375), byte_of(0.6)}));
}

TEST_F(CompatibilityProfile, ALegacyInputGivenTheWrongComponentCountIsWarnedAboutAndNotBound) {
    // gl_Normal takes three components (glNormalPointer); a vec2 stream cannot feed it.
    const Image image = render(pass_manifest(k_legacy_mesh, "attributes = { gl_Vertex = \"vertex\", gl_Normal = \"uv1\" }\n",
                                             "p.vert", "p.frag"),
                               {{"p.vert", "varying vec3 v_colour;\nvoid main() { v_colour = gl_Normal;"
                                           " gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0); }\n"},
                                {"p.frag", k_legacy_frag}});
    ASSERT_FALSE(image.empty()) << report();
    EXPECT_TRUE(reported(Severity::warning, "built-in input 'gl_Normal' takes 3 components but 'uv1' has 2"))
        << report();
}

// [SECTION] Quads and quad strips (gap 4)

const char* k_position_vert = R"(#version 330 core
in vec2 vertex;
void main() { gl_Position = vec4(vertex, 0.0, 1.0); }
)";
// Each primitive's number as red: 0 → 0.125, 1 → 0.375, 2 → 0.625 (32, 96, 159 as bytes).
const char* k_primitive_id_frag = R"(#version 330 core
out vec4 colour;
void main() { colour = vec4(0.125 + 0.25 * float(gl_PrimitiveID), 0.0, 0.0, 1.0); }
)";

Image plain_quads(GLenum mode, const std::vector<float>& vertices) {
    testing::PlainGl gl(k_size, k_size, k_clear);
    gl.use_program(k_position_vert, k_primitive_id_frag, {{0, "vertex"}});
    gl.attribute(0, 2, vertices);
    glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size() / 2));
    return gl.read();
}

std::string toml_vec2s(const std::vector<float>& v) {
    std::string text;
    for (std::size_t i = 0; i < v.size(); i += 2)
        text += (text.empty() ? "[" : ", [") + std::to_string(v[i]) + ", " + std::to_string(v[i + 1]) + "]";
    return "[" + text + "]";
}

TEST_F(CompatibilityProfile, QuadsDrawAsGlQuadsAndPrimitiveIdCountsQuads) {
    // Two quads: the frame's left half and its right half.
    const std::vector<float> quads = {-1, -1, 0, -1, 0, 1, -1, 1, 0, -1, 1, -1, 1, 1, 0, 1};
    const Image tamarin = render(pass_manifest("[scene.mesh]\nprimitive = \"quads\"\n[scene.mesh.attributes]\n"
                                               "vertex = { type = \"vec2\", data = " + toml_vec2s(quads) + " }\n", ""),
                                 {{"p.vert", k_position_vert}, {"p.frag", k_primitive_id_frag}});
    ASSERT_FALSE(tamarin.empty()) << report();
    EXPECT_EQ(differing_bytes(tamarin, plain_quads(GL_QUADS, quads)), 0u);
    // Both triangles of each quad are one primitive: the whole half has its quad's number.
    for (int y : {1, 16, 30}) {
        EXPECT_EQ(pixel(tamarin, 2, y)[0], 32) << "row " << y;
        EXPECT_EQ(pixel(tamarin, 13, y)[0], 32) << "row " << y;
        EXPECT_EQ(pixel(tamarin, 18, y)[0], 96) << "row " << y;
        EXPECT_EQ(pixel(tamarin, 30, y)[0], 96) << "row " << y;
    }
}

TEST_F(CompatibilityProfile, AQuadStripDrawsAsGlQuadStripAndPrimitiveIdCountsItsQuads) {
    // Pairs of vertices at x = −1, −0.5, 0.5, 1: quads 8, 16 and 8 pixels wide.
    const std::vector<float> strip = {-1, -1, -1, 1, -0.5f, -1, -0.5f, 1, 0.5f, -1, 0.5f, 1, 1, -1, 1, 1};
    const Image tamarin = render(pass_manifest("[scene.mesh]\nprimitive = \"quad_strip\"\n[scene.mesh.attributes]\n"
                                               "vertex = { type = \"vec2\", data = " + toml_vec2s(strip) + " }\n", ""),
                                 {{"p.vert", k_position_vert}, {"p.frag", k_primitive_id_frag}});
    ASSERT_FALSE(tamarin.empty()) << report();
    EXPECT_EQ(differing_bytes(tamarin, plain_quads(GL_QUAD_STRIP, strip)), 0u);
    for (int y : {1, 16, 30}) {
        EXPECT_EQ(pixel(tamarin, 4, y)[0], 32) << "row " << y;
        EXPECT_EQ(pixel(tamarin, 10, y)[0], 96) << "row " << y;
        EXPECT_EQ(pixel(tamarin, 21, y)[0], 96) << "row " << y;
        EXPECT_EQ(pixel(tamarin, 28, y)[0], 159) << "row " << y;
    }
}

TEST_F(CompatibilityProfile, QuadCountsThatAreNotWholeQuadsAreErrorsAtTheirLine) {
    const auto manifest = [](const char* primitive, int vertices) {
        std::vector<float> v;
        for (int i = 0; i < vertices; ++i) v.insert(v.end(), {static_cast<float>(i), 0.0f});
        return pass_manifest(std::string("[scene.mesh]\nprimitive = \"") + primitive +
                                 "\"\n[scene.mesh.attributes]\nvertex = { type = \"vec2\", data = " + toml_vec2s(v) + " }\n",
                             "");
    };
    EXPECT_FALSE(plan(manifest("quads", 6), {{"p.vert", k_position_vert}, {"p.frag", k_primitive_id_frag}}));
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:4:13: error: primitive 'quads' needs a multiple of 4 vertices, got 6"))
        << report();
    EXPECT_FALSE(plan(manifest("quad_strip", 5), {}));
    EXPECT_TRUE(reported(Severity::error, "primitive 'quad_strip' needs at least 4 and a multiple of 2 vertices, got 5"))
        << report();
}

// [SECTION] Non-finite uniform values (gap 5)

const char* k_non_finite_frag = R"(#version 330 core
uniform float u_inf;
uniform float u_minus_inf;
uniform vec2 u_nan;
out vec4 colour;
void main() {
    colour = vec4(isinf(u_inf) && u_inf > 0.0 ? 1.0 : 0.25, isinf(u_minus_inf) && u_minus_inf < 0.0 ? 1.0 : 0.25,
                  isnan(u_nan.y) && !isnan(u_nan.x) ? 1.0 : 0.25, 1.0);
}
)";

TEST_F(CoreProfile, InfinitiesAndNanWrittenInTheManifestReachTheShader) {
    const Image tamarin = render(pass_manifest(k_clip_quad, "uniforms = { u_inf = inf, u_minus_inf = -inf, u_nan = [0.5, nan] }\n"),
                                 {{"p.vert", k_array_vert}, {"p.frag", k_non_finite_frag}});
    ASSERT_FALSE(tamarin.empty()) << report();
    testing::PlainGl gl(k_size, k_size, k_clear);
    gl.use_program(k_array_vert, k_non_finite_frag, {{0, "a_position"}});
    glUniform1f(gl.uniform("u_inf"), std::numeric_limits<float>::infinity());
    glUniform1f(gl.uniform("u_minus_inf"), -std::numeric_limits<float>::infinity());
    glUniform2f(gl.uniform("u_nan"), 0.5f, std::numeric_limits<float>::quiet_NaN());
    gl.attribute(0, 2, {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
    glDrawArrays(GL_TRIANGLES, 0, 6);
    EXPECT_EQ(differing_bytes(tamarin, gl.read()), 0u);
    EXPECT_EQ(pixel(tamarin, 16, 16), (std::array<int, 3>{255, 255, 255}));
}

TEST_F(CoreProfile, ANonFiniteConstantIsUploadedOnceLikeAnyOtherConstant) {
    auto renderer = build(pass_manifest(k_clip_quad, "uniforms = { u_inf = inf, u_minus_inf = -inf, u_nan = [0.5, nan] }\n"),
                          {{"p.vert", k_array_vert}, {"p.frag", k_non_finite_frag}});
    ASSERT_NE(renderer, nullptr) << report();
    ASSERT_TRUE(renderer->render_image(0, {0, 0.0, 0.0}).ok());
    const std::size_t first = renderer->technique(0).uniform_uploads();
    EXPECT_EQ(first, 3u);
    ASSERT_TRUE(renderer->render_image(0, {1, 1.0, 1.0}).ok());
    ASSERT_TRUE(renderer->render_image(0, {2, 2.0, 1.0}).ok());
    EXPECT_EQ(renderer->technique(0).uniform_uploads(), first) << "a NaN never equals itself: compared by value, it is re-sent every frame";
}

TEST_F(CoreProfile, ANumberThatOverflowsAFloatAndANonFiniteIntegerAreErrors) {
    const char* frag = R"(#version 330 core
uniform float u_big;
uniform int u_count;
out vec4 colour;
void main() { colour = vec4(u_big, float(u_count), 0.0, 1.0); }
)";
    const std::vector<std::pair<std::string, std::string>> files = {{"p.vert", k_array_vert}, {"p.frag", frag}};
    EXPECT_TRUE(render(pass_manifest(k_clip_quad, "uniforms = { u_big = 1e39, u_count = 1 }\n"), files).empty());
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:9:")) << report();
    EXPECT_TRUE(reported(Severity::error, "1e+39 is beyond single precision")) << report();
    EXPECT_TRUE(render(pass_manifest(k_clip_quad, "uniforms = { u_big = 1, u_count = inf }\n"), files).empty());
    EXPECT_TRUE(reported(Severity::error, "uniform 'u_count' is a int")) << report();
}

// [SECTION] Mipmap filters, level range, LOD clamp, border (gap 6)

// A 32-texel checker of 8-texel cells: levels 0–3 still show the cells (level 3's texels are one
// cell each), level 4's 2×2 texels are each the mean of four cells, so a level-4 sample is one
// grey everywhere. uv runs from −0.25 to 1.25 over the frame, so the border shows around it.
const char* k_lod_frag = R"(#version 330 core
uniform sampler2D t;
uniform float u_lod;
in vec2 v_uv;
out vec4 colour;
void main() { colour = textureLod(t, v_uv * 1.5 - 0.25, u_lod); }
)";

class Sampling : public CoreProfile {
protected:
    Image tamarin(const std::string& texture_keys, double lod) {
        return render(pass_manifest(k_clip_quad, "uniforms = { u_lod = " + std::to_string(lod) +
                                                     " }\ntextures = { t = { generate = \"checker\", size = 32, cells = 4, " +
                                                     texture_keys + " } }\n"),
                      {{"p.vert", k_array_vert}, {"p.frag", k_lod_frag}});
    }
    // The same checker, mipmapped by the driver, with `parameters` set on it.
    static Image plain(const std::function<void()>& parameters, double lod) {
        testing::PlainGl gl(k_size, k_size, k_clear);
        gl.use_program(k_array_vert, k_lod_frag, {{0, "a_position"}});
        glUniform1f(gl.uniform("u_lod"), static_cast<float>(lod));
        glUniform1i(gl.uniform("t"), 0);
        gl.texture_2d(GL_TEXTURE0, generate_checker(32, 4));
        glGenerateMipmap(GL_TEXTURE_2D);
        parameters();
        gl.attribute(0, 2, {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
        glDrawArrays(GL_TRIANGLES, 0, 6);
        return gl.read();
    }
    static std::function<void()> filters(GLenum min, GLenum mag) {
        return [=] {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min));
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag));
        };
    }
    static bool uniform_image(const Image& image) {
        for (std::size_t i = 3; i < image.pixels.size(); ++i)
            if (image.pixels[i] != image.pixels[i % 3]) return false;
        return !image.pixels.empty();
    }
};

TEST_F(Sampling, GlsOtherMipmapFiltersSampleAsPlainGlDoes) {
    const Image nearest_nearest = tamarin("filter = \"nearest_mipmap_nearest\"", 3.7);
    ASSERT_FALSE(nearest_nearest.empty()) << report();
    EXPECT_EQ(differing_bytes(nearest_nearest, plain(filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST), 3.7)), 0u);
    EXPECT_TRUE(uniform_image(nearest_nearest)) << "level 4 alone";

    const Image nearest_linear = tamarin("filter = \"nearest_mipmap_linear\"", 3.7);
    ASSERT_FALSE(nearest_linear.empty()) << report();
    EXPECT_EQ(differing_bytes(nearest_linear, plain(filters(GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST), 3.7)), 0u);
    EXPECT_FALSE(uniform_image(nearest_linear)) << "levels 3 and 4 blended: the cells show";

    const Image linear_nearest = tamarin("filter = \"linear_mipmap_nearest\"", 2.2);
    ASSERT_FALSE(linear_nearest.empty()) << report();
    EXPECT_EQ(differing_bytes(linear_nearest, plain(filters(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR), 2.2)), 0u);
}

TEST_F(Sampling, BaseLevelAndLodClampChooseTheLevelsSampled) {
    const auto trilinear = filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    const Image base = tamarin("base_level = 4", 0.0);
    ASSERT_FALSE(base.empty()) << report();
    EXPECT_EQ(differing_bytes(base, plain([&] { trilinear(); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 4); }, 0.0)), 0u);
    EXPECT_TRUE(uniform_image(base)) << "level 4 at lod 0";

    const Image min_lod = tamarin("min_lod = 4", 0.0);
    ASSERT_FALSE(min_lod.empty()) << report();
    EXPECT_EQ(differing_bytes(min_lod, plain([&] { trilinear(); glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 4.0f); }, 0.0)), 0u);
    EXPECT_TRUE(uniform_image(min_lod));

    const Image max_lod = tamarin("max_lod = 0, max_level = 5", 3.7);
    ASSERT_FALSE(max_lod.empty()) << report();
    EXPECT_EQ(differing_bytes(max_lod, plain([&] {
                  trilinear();
                  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 0.0f);
                  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5);
              }, 3.7)),
              0u);
    EXPECT_FALSE(uniform_image(max_lod)) << "level 0 at lod 3.7";
}

TEST_F(Sampling, BorderWrapShowsTheBorderColourOutsideTheImage) {
    const Image border = tamarin("filter = \"nearest\", wrap = \"border\", border_color = [1, 0, 0]", 0.0);
    ASSERT_FALSE(border.empty()) << report();
    EXPECT_EQ(differing_bytes(border, plain([] {
                  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
                  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
                  const float red[4] = {1, 0, 0, 1};
                  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, red);
              }, 0.0)),
              0u);
    EXPECT_EQ(pixel(border, 1, 16), (std::array<int, 3>{255, 0, 0}));   // u < 0
    EXPECT_EQ(pixel(border, 16, 30), (std::array<int, 3>{255, 0, 0}));  // v < 0
    EXPECT_NE(pixel(border, 16, 16), (std::array<int, 3>{255, 0, 0}));
}

TEST_F(Sampling, ABorderColourWithoutBorderWrapAndAnInvertedLevelRangeAreErrors) {
    EXPECT_TRUE(tamarin("border_color = [1, 0, 0]", 0.0).empty());
    EXPECT_TRUE(reported(Severity::error, "'border_color' is for wrap = \"border\"")) << report();
    EXPECT_TRUE(tamarin("base_level = 3, max_level = 2", 0.0).empty());
    EXPECT_TRUE(reported(Severity::error, "'max_level' must be at least 'base_level' (3), got 2")) << report();
}

// [SECTION] 3D textures (gap 7)

const char* k_volume_frag = R"(#version 330 core
uniform sampler3D volume;
uniform float u_r;
in vec2 v_uv;
out vec4 colour;
void main() { colour = texture(volume, vec3(v_uv, u_r)); }
)";

class Volume : public CoreProfile {
protected:
    Image tamarin(const std::string& texture_keys, double r, const char* frag = k_volume_frag) {
        return render(pass_manifest(k_clip_quad, "uniforms = { u_r = " + std::to_string(r) +
                                                     " }\ntextures = { volume = { generate = \"noise\", " + texture_keys +
                                                     " } }\n"),
                      {{"p.vert", k_array_vert}, {"p.frag", frag}});
    }
    // The same volume through glTexImage3D, with `parameters` set on it.
    static Image plain(const Image& volume, const std::function<void()>& parameters, double r) {
        testing::PlainGl gl(k_size, k_size, k_clear);
        gl.use_program(k_array_vert, k_volume_frag, {{0, "a_position"}});
        glUniform1f(gl.uniform("u_r"), static_cast<float>(r));
        glUniform1i(gl.uniform("volume"), 0);
        GLuint texture = 0;
        glGenTextures(1, &texture);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_3D, texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, volume.width, volume.width, volume.width, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     volume.pixels.data());
        glGenerateMipmap(GL_TEXTURE_3D);
        parameters();
        gl.attribute(0, 2, {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
        glDrawArrays(GL_TRIANGLES, 0, 6);
        Image image = gl.read();
        glBindTexture(GL_TEXTURE_3D, 0);
        glDeleteTextures(1, &texture);
        return image;
    }
};

TEST_F(Volume, ANoiseVolumeSamplesAsAPlainGl3DTexture) {
    const Image volume = generate_noise_volume(8);
    const Image nearest = tamarin("size = 8, filter = \"nearest\"", 0.4);
    ASSERT_FALSE(nearest.empty()) << report();
    EXPECT_EQ(differing_bytes(nearest, plain(volume, [] {
                  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
                  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
              }, 0.4)),
              0u);
    // r = 0.4 is slice 3; each 4 × 4 block of pixels is one texel, x and y counted from the bottom.
    for (const auto& [x, y] : {std::pair{1, 1}, {13, 6}, {30, 29}}) {
        const std::size_t texel = (static_cast<std::size_t>(3 * 8 + y / 4) * 8 + static_cast<std::size_t>(x / 4)) * 4;
        const auto p = pixel(nearest, x, k_size - 1 - y);
        EXPECT_EQ(p, (std::array<int, 3>{volume.pixels[texel], volume.pixels[texel + 1], volume.pixels[texel + 2]}))
            << x << ", " << y;
    }

    const Image filtered = tamarin("size = 8, wrap = [\"repeat\", \"repeat\", \"clamp\"]", 1.3);
    ASSERT_FALSE(filtered.empty()) << report();
    EXPECT_EQ(differing_bytes(filtered, plain(volume, [] {
                  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
                  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
                  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
              }, 1.3)),
              0u);
}

TEST_F(Volume, AVolumeAndA2DSamplerDoNotMix) {
    const char* flat = R"(#version 330 core
uniform sampler2D volume;
in vec2 v_uv;
out vec4 colour;
void main() { colour = texture(volume, v_uv); }
)";
    EXPECT_TRUE(tamarin("size = 8", 0.0, flat).empty());
    EXPECT_TRUE(reported(Severity::error, "but generated noise is a 3D volume; a sampler2D takes a 2D image")) << report();
    EXPECT_TRUE(render(pass_manifest(k_clip_quad, "uniforms = { u_r = 0 }\ntextures = { volume = { generate = \"checker\" } }\n"),
                       {{"p.vert", k_array_vert}, {"p.frag", k_volume_frag}})
                    .empty());
    EXPECT_TRUE(reported(Severity::error, "but generated checker is a 2D image; a sampler3D takes a volume: { volume = \"x.dds\" }, "
                                                  "{ slices = [\"…\"] } or { generate = \"noise\" }")) << report();
    EXPECT_TRUE(tamarin("size = 257", 0.0).empty());
    EXPECT_TRUE(reported(Severity::error, "'size' must be in 1..256, got 257")) << report();
}

// [SECTION] Constant attribute values (gap 8)

constexpr const char* k_two_triangles =
    "[scene.mesh.attributes]\nvertex = { type = \"vec2\", data = [[-1, -1], [1, -1], [1, 1], [-1, -1], [1, 1], [-1, 1]] }\n";

// A tangent set once for the whole draw, as legacy hosts did with glVertexAttrib3f; the
// normalize() of an unbound (0, 0, 0) input would be NaN.
const char* k_constant_vert = R"(#version 330 core
in vec2 vertex;
in vec3 Tangent;
in ivec2 a_ids;
out vec3 v_colour;
void main() {
    vec3 t = normalize(Tangent);
    v_colour = vec3(t.x, t.y, float(a_ids.y) / 8.0);
    gl_Position = vec4(vertex, 0.0, 1.0);
}
)";
const char* k_constant_frag = R"(#version 330 core
in vec3 v_colour;
out vec4 colour;
void main() { colour = vec4(v_colour, 1.0); }
)";
// The same through the legacy current values.
const char* k_constant_legacy_vert = R"(varying vec3 v_colour;
void main() {
    v_colour = vec3(gl_Normal.y, gl_Color.b, gl_MultiTexCoord2.w);
    gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0);
}
)";

TEST_F(CompatibilityProfile, AConstantAttributeIsWhatGlVertexAttribGivesTheShader) {
    const std::string manifest =
        pass_manifest(k_two_triangles, "attributes = { Tangent = [0.6, 0.8, 0], a_ids = [3, 2] }\n", "p.vert", "p.frag") +
        "[[technique]]\nname = \"legacy\"\ncolor = \"legacy\"\n"
        "attributes = { gl_Vertex = \"vertex\", gl_Normal = [0, 0.25, 0], gl_Color = [1, 1, 0.75, 1], "
        "gl_MultiTexCoord2 = [0, 0, 0, 0.375] }\n"
        "[[technique.pass]]\nvertex = \"legacy.vert\"\nfragment = \"legacy.frag\"\ncull = \"none\"\ndepth = \"off\"\n";
    const std::vector<std::pair<std::string, std::string>> files = {{"p.vert", k_constant_vert},
                                                                    {"p.frag", k_constant_frag},
                                                                    {"legacy.vert", k_constant_legacy_vert},
                                                                    {"legacy.frag", k_legacy_frag}};
    const Image generic = render(manifest, files, 0);
    ASSERT_FALSE(generic.empty()) << report();
    EXPECT_FALSE(reported(Severity::warning, "")) << report();
    {
        testing::PlainGl gl(k_size, k_size, k_clear);
        gl.use_program(k_constant_vert, k_constant_frag, {{0, "vertex"}, {1, "Tangent"}, {2, "a_ids"}});
        gl.attribute(0, 2, {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
        glVertexAttrib3f(1, 0.6f, 0.8f, 0.0f);
        glVertexAttribI4i(2, 3, 2, 0, 1);
        glDrawArrays(GL_TRIANGLES, 0, 6);
        EXPECT_EQ(differing_bytes(generic, gl.read()), 0u);
        glVertexAttrib4f(1, 0, 0, 0, 1);
        glVertexAttribI4i(2, 0, 0, 0, 1);
    }
    EXPECT_EQ(pixel(generic, 16, 16), (std::array<int, 3>{153, 204, 64}));  // 0.6, 0.8, 2/8

    const Image legacy = render(manifest, files, 1);
    ASSERT_FALSE(legacy.empty()) << report();
    EXPECT_FALSE(reported(Severity::warning, "")) << report();
    {
        testing::PlainGl gl(k_size, k_size, k_clear);
        gl.use_program(k_constant_legacy_vert, k_legacy_frag);
        gl.array_buffer({-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, nullptr);
        glNormal3f(0.0f, 0.25f, 0.0f);
        glColor4f(1.0f, 1.0f, 0.75f, 1.0f);
        glMultiTexCoord4f(GL_TEXTURE2, 0.0f, 0.0f, 0.0f, 0.375f);
        glDrawArrays(GL_TRIANGLES, 0, 6);
        EXPECT_EQ(differing_bytes(legacy, gl.read()), 0u);
        glDisableClientState(GL_VERTEX_ARRAY);
        glNormal3f(0, 0, 1);
        glColor4f(1, 1, 1, 1);
        glMultiTexCoord4f(GL_TEXTURE2, 0, 0, 0, 1);
    }
    EXPECT_EQ(pixel(legacy, 16, 16), (std::array<int, 3>{64, 191, 96}));  // 0.25, 0.75, 0.375
}

TEST_F(CompatibilityProfile, AConstantThatGlCannotHoldIsWarnedAbout) {
    const Image image =
        render(pass_manifest(k_two_triangles, "attributes = { Tangent = [1, 0, 0], a_ids = [0.5, 1] }\n"),
               {{"p.vert", k_constant_vert}, {"p.frag", k_constant_frag}});
    ASSERT_FALSE(image.empty()) << report();
    EXPECT_TRUE(reported(Severity::warning, "active input 'a_ids' is ivec2 but its constant is not integers")) << report();
}

// [SECTION] Two texture-coordinate sets of a model (gap 9)

const char* k_two_sets_vert = R"(varying vec3 v_colour;
void main() {
    v_colour = vec3(gl_MultiTexCoord0.x, gl_MultiTexCoord1.x, gl_MultiTexCoord1.y);
    gl_Position = ftransform();
}
)";

TEST_F(CompatibilityProfile, AModelsSecondTextureCoordinateSetFeedsGlMultiTexCoord1) {
    // A quad over clip space (drawn through the identity projection): set 0 is (u, v), set 1
    // is (1 − u, 0.25), so unit 1 reads other data than unit 0.
    Mesh quad;
    for (const glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        const glm::vec2 uv = (corner + 1.0f) * 0.5f;
        quad.vertices.push_back({glm::vec3(corner, 0.0f), glm::vec3(0, 0, 1), glm::vec4(1, 0, 0, 1), uv});
        quad.texcoords1.emplace_back(1.0f - uv.x, 0.25f);
    }
    quad.indices = {0, 1, 2, 0, 2, 3};
    testing::write_gltf(m_folder.path() / "quad.gltf", quad, {.second_texcoords = true});
    const Image tamarin = render(pass_manifest("[scene.camera]\nprojection = \"identity\"\n[scene.mesh]\nfile = \"quad.gltf\"\n", ""),
                                 {{"p.vert", k_two_sets_vert}, {"p.frag", k_legacy_frag}});
    ASSERT_FALSE(tamarin.empty()) << report();

    MeshDesc desc;
    desc.file = m_folder.path() / "quad.gltf";
    auto imported = import_model(desc);
    ASSERT_TRUE(imported.ok()) << format_diagnostic(imported.error());
    const Mesh& mesh = imported->mesh;
    ASSERT_EQ(mesh.texcoords1.size(), mesh.vertices.size()) << "the importer kept the second set";
    std::vector<float> positions, set0, set1;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        positions.insert(positions.end(), {mesh.vertices[i].position.x, mesh.vertices[i].position.y, mesh.vertices[i].position.z});
        set0.insert(set0.end(), {mesh.vertices[i].texcoord.x, mesh.vertices[i].texcoord.y});
        set1.insert(set1.end(), {mesh.texcoords1[i].x, mesh.texcoords1[i].y});
    }
    testing::PlainGl gl(k_size, k_size, k_clear);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gl.use_program(k_two_sets_vert, k_legacy_frag);
    gl.array_buffer(positions);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    for (const auto& [unit, data] : {std::pair<GLenum, const std::vector<float>*>{GL_TEXTURE0, &set0}, {GL_TEXTURE1, &set1}}) {
        gl.array_buffer(*data);
        glClientActiveTexture(unit);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, nullptr);
    }
    gl.element_buffer(mesh.indices);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
    EXPECT_EQ(differing_bytes(tamarin, gl.read()), 0u);
    for (GLenum unit : {GL_TEXTURE1, GL_TEXTURE0}) {
        glClientActiveTexture(unit);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    // Unit 1's v is 0.25 everywhere (unit 0's runs 0 … 1 up the frame), and its u is 1 − unit 0's.
    for (const auto& [x, y] : {std::pair{4, 4}, {16, 16}, {28, 28}}) {
        const auto p = pixel(tamarin, x, y);
        EXPECT_EQ(p[2], 64) << x << ", " << y;
        EXPECT_NEAR(p[0] + p[1], 255, 1) << x << ", " << y;
    }
}

// [SECTION] The identity projection (gap 10)

// ftransform() and gl_ModelViewProjectionMatrix under projection = "identity": the positions
// are clip coordinates, depth included (z = 0.5 is window depth 0.75).
const char* k_identity_vert = R"(void main() { gl_Position = ftransform(); }
)";
const char* k_depth_frag = R"(void main() { gl_FragColor = vec4(gl_FragCoord.z, gl_FragCoord.z, 1.0, 1.0); }
)";

TEST_F(CompatibilityProfile, AnIdentityProjectionLeavesClipCoordinatesAsGiven) {
    const Image tamarin = render(pass_manifest("[scene.camera]\nprojection = \"identity\"\n"
                                               "[scene.mesh.attributes]\nvertex = { type = \"vec3\", data = "
                                               "[[-1, -1, 0.5], [0, -1, 0.5], [0, 0, 0.5], [-1, -1, 0.5], [0, 0, 0.5], [-1, 0, 0.5]] }\n",
                                               "attributes = { gl_Vertex = \"vertex\" }\n"),
                                 {{"p.vert", k_identity_vert}, {"p.frag", k_depth_frag}});
    ASSERT_FALSE(tamarin.empty()) << report();
    testing::PlainGl gl(k_size, k_size, k_clear);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gl.use_program(k_identity_vert, k_depth_frag);
    gl.array_buffer({-1, -1, 0.5f, 0, -1, 0.5f, 0, 0, 0.5f, -1, -1, 0.5f, 0, 0, 0.5f, -1, 0, 0.5f});
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    EXPECT_EQ(differing_bytes(tamarin, gl.read()), 0u);
    glDisableClientState(GL_VERTEX_ARRAY);
    // The bottom-left quarter of the frame (rows counted from the top), at depth 0.75.
    EXPECT_EQ(pixel(tamarin, 4, 28), (std::array<int, 3>{191, 191, 255}));
    EXPECT_EQ(pixel(tamarin, 15, 16), (std::array<int, 3>{191, 191, 255}));
    EXPECT_EQ(pixel(tamarin, 16, 28), (std::array<int, 3>{0, 0, 0}));
    EXPECT_EQ(pixel(tamarin, 4, 15), (std::array<int, 3>{0, 0, 0}));
}

TEST_F(CompatibilityProfile, AnIdentityProjectionRefusesACameraPlacement) {
    EXPECT_FALSE(plan(pass_manifest("[scene.camera]\nprojection = \"identity\"\neye = [0, 0, 5]\n" +
                                        std::string(k_fullscreen),
                                    ""),
                      {{"p.vert", k_identity_vert}, {"p.frag", k_depth_frag}}));
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:5:7: error: 'eye' does not combine with projection = \"identity\""))
        << report();
}

}  // namespace
}  // namespace tamarin
