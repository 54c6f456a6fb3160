// Issue 25: programs a GL driver takes, drawn as GL draws them. Each case is a workspace written
// as a user would (shaders and workspace.toml in a folder), rendered by Tamarin, and drawn again
// by a plain GL program in the same context (plain_gl.h); the bytes must be identical, and the
// values the case is about are checked too, so two identical wrong pictures do not pass. Every
// frame is legacy colour (the stored byte is what the shader wrote) and every value is
// constant over a primitive or exact at pixel centres, so no tolerance is needed.
//
// [SECTION] Fixture: a context of either profile, Tamarin's rendering
// [SECTION] Core-profile built-ins (bug 1)
// [SECTION] One-element arrays (bug 2)
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <memory>
#include <optional>

#include "plain_gl.h"
#include "temp_folder.h"
#include "manifest/load_workspace.h"
#include "platform/gl_backend.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

constexpr int k_size = 32;
constexpr float k_clear[4] = {0.0f, 0.0f, 0.0f, 1.0f};

// [SECTION] Fixture: a context of either profile, Tamarin's rendering

template <GlProfile Profile>
class Conformance : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        GlContextRequest request;
        request.profile = Profile;
        auto backend = create_headless_backend(request);
        ASSERT_TRUE(backend.ok()) << format_diagnostic(backend.error());
        backend_slot() = std::move(*backend);
    }
    static void TearDownTestSuite() { backend_slot().reset(); }
    void SetUp() override {
        ASSERT_NE(backend_slot(), nullptr);
        backend_slot()->make_current();
    }

    // Writes the files and plans the workspace; nullopt (and m_report says why) when it does not load or plan.
    std::optional<WorkspacePlan> plan(const std::string& manifest,
                                      const std::vector<std::pair<std::string, std::string>>& files) {
        for (const auto& [name, text] : files) m_folder.write(name, text);
        m_folder.write("workspace.toml", manifest);
        m_report = Diagnostics{};
        auto workspace = load_workspace(m_folder.path());
        if (!workspace) {
            m_report.add(workspace.error());
            return std::nullopt;
        }
        PluginRegistry plugins({}, nullptr);
        auto planned = plan_workspace(std::move(*workspace), plugins, ShaderLibrary::default_library(), "");
        if (!planned) {
            m_report.add(planned.error());
            return std::nullopt;
        }
        return std::move(*planned);
    }
    // Technique `technique`'s frame, RGB bytes top row first; empty (and m_report says why) on failure.
    Image render(const std::string& manifest, const std::vector<std::pair<std::string, std::string>>& files,
                 std::size_t technique = 0) {
        auto planned = plan(manifest, files);
        if (!planned) return {};
        auto renderer = WorkspaceRenderer::create(std::move(*planned), k_size, k_size, FramePrecision::srgb8, m_report);
        if (!renderer) return {};
        auto image = renderer->render_image(technique, {0, 0.0, 0.0});
        if (!image) {
            m_report.add(image.error());
            return {};
        }
        return *image;
    }
    std::string report() const {
        std::string text;
        for (const auto& d : m_report) text += format_diagnostic(d) + "\n";
        return text;
    }
    bool reported(Severity severity, const std::string& part) const {
        for (const auto& d : m_report)
            if (d.severity == severity && format_diagnostic(d).find(part) != std::string::npos) return true;
        return false;
    }
    static std::array<int, 3> pixel(const Image& image, int x, int y) {
        const std::size_t p = (static_cast<std::size_t>(y) * image.width + x) * image.channels;
        return {image.pixels[p], image.pixels[p + 1], image.pixels[p + 2]};
    }
    static std::size_t differing_bytes(const Image& a, const Image& b) {
        if (a.pixels.size() != b.pixels.size()) return std::max(a.pixels.size(), b.pixels.size());
        std::size_t n = 0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
        return n;
    }

    testing::TempFolder m_folder{"tamarin_conformance_"};
    Diagnostics m_report;

private:
    static std::unique_ptr<GlBackend>& backend_slot() {
        static std::unique_ptr<GlBackend> backend;
        return backend;
    }
};

using CoreProfile = Conformance<GlProfile::core>;
using CompatibilityProfile = Conformance<GlProfile::compatibility>;

// One pass over the frame, legacy colour, no depth or culling (what PlainGl sets).
std::string pass_manifest(const std::string& mesh, const std::string& technique_keys,
                          const char* vertex = "p.vert", const char* fragment = "p.frag") {
    return "[scene]\nclear_color = [0, 0, 0, 1]\n" + mesh + "\n[[technique]]\nname = \"t\"\ncolor = \"legacy\"\n" +
           technique_keys + "[[technique.pass]]\nvertex = \"" + vertex + "\"\nfragment = \"" + fragment +
           "\"\ncull = \"none\"\ndepth = \"off\"\n[replay]\nsize = [32, 32]\n";
}

constexpr const char* k_fullscreen = "[scene.mesh]\nkind = \"fullscreen\"\n";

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

const char* k_array_vert = R"(#version 330 core
in vec2 a_position;
out vec2 v_uv;
void main() { v_uv = a_position * 0.5 + 0.5; gl_Position = vec4(a_position, 0.0, 1.0); }
)";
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
constexpr const char* k_clip_quad = "[scene.mesh]\nkind = \"fullscreen_quad\"\n";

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

}  // namespace
}  // namespace tamarin
