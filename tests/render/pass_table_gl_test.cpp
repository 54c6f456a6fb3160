// Passes, render state and render targets written as workspace data (workspaces/effects), each
// checked against what the feature must do to the pixels: the same technique with the one
// feature taken out (a pass removed, blending off, the target drawn directly) renders the
// parts, and the full technique must be their composition. Golden images of the same
// workspace are compared by replay_golden_test.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "headless_gl.h"
#include "temp_folder.h"
#include "render/workspace_renderer.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_size = 128;

// One 8-bit step of sRGB near mid grey is about 0.004 in linear light; blending and the
// float target add no more than another step.
constexpr double k_step = 2.5 / 255.0;

class PassTable : public testing::HeadlessGl {
protected:
    static Workspace effects() {
        auto workspace = load_workspace(fs::path(TAMARIN_SOURCE_DIR) / "workspaces/effects");
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        return workspace.ok() ? *workspace : Workspace{};
    }
    static TechniqueDesc& technique(Workspace& w, const std::string& name) {
        for (auto& t : w.techniques)
            if (t.name == name) return t;
        ADD_FAILURE() << "no technique " << name;
        return w.techniques.front();
    }
    // Renders technique `name` of `w` (after `edit`), with every diagnostic in m_report.
    Image render(Workspace w, const std::string& name, const std::function<void(TechniqueDesc&)>& edit = {}) {
        if (edit) edit(technique(w, name));
        PluginRegistry plugins({}, nullptr);  // no plugins: these techniques need none
        auto plan = plan_workspace(std::move(w), plugins, ShaderLibrary::default_library(), name);
        EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format_diagnostic(plan.error()));
        if (!plan) return {};
        m_report = Diagnostics{};
        auto renderer = WorkspaceRenderer::create(std::move(*plan), k_size, k_size, FramePrecision::srgb8, m_report);
        for (const auto& d : m_report) EXPECT_NE(d.severity, Severity::error) << format_diagnostic(d);
        if (!renderer) return {};
        auto image = renderer->render_image(0, {0, 0.0, 0.0});
        EXPECT_TRUE(image.ok());
        return image.ok() ? *image : Image{};
    }
    static glm::dvec3 linear(const Image& image, int x, int y) {
        const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 3];
        return {srgb_to_linear(p[0] / 255.0f), srgb_to_linear(p[1] / 255.0f), srgb_to_linear(p[2] / 255.0f)};
    }
    static glm::ivec3 bytes(const Image& image, int x, int y) {
        const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 3];
        return {p[0], p[1], p[2]};
    }
    static double distance(const glm::dvec3& a, const glm::dvec3& b) {
        const glm::dvec3 d = glm::abs(a - b);
        return std::max({d.x, d.y, d.z});
    }
    Diagnostics m_report;
};

TEST_F(PassTable, TwoPassesCompositeIntoOneFrameByTheirBlendState) {
    const Workspace w = effects();
    const Image both = render(w, "reflect_refract");
    // The parts: the refraction alone, and the reflection drawn opaque over it.
    const Image refraction = render(w, "reflect_refract", [](TechniqueDesc& t) { t.passes.pop_back(); });
    const Image reflection = render(w, "reflect_refract", [](TechniqueDesc& t) { t.passes[1].blend = BlendState{}; });
    ASSERT_FALSE(both.empty() || refraction.empty() || reflection.empty());
    std::size_t mesh = 0, composed = 0, differs = 0;
    for (int y = 0; y < k_size; ++y)
        for (int x = 0; x < k_size; ++x) {
            const glm::dvec3 a = linear(reflection, x, y), b = linear(refraction, x, y);
            if (bytes(reflection, x, y) == bytes(refraction, x, y)) continue;  // background, or alike
            ++mesh;
            const glm::dvec3 expected = 0.35 * a + 0.65 * b;  // u_reflectivity = 0.35, src_alpha over
            if (distance(linear(both, x, y), expected) <= k_step) ++composed;
            if (distance(linear(both, x, y), a) > 0.02 && distance(linear(both, x, y), b) > 0.02) ++differs;
        }
    std::printf("reflect_refract: %zu mesh pixels, %zu composed as 0.35·reflect + 0.65·refract, %zu unlike either part\n",
                mesh, composed, differs);
    EXPECT_GT(mesh, static_cast<std::size_t>(k_size * k_size / 5));
    EXPECT_GE(composed, mesh * 99 / 100);
    EXPECT_GT(differs, mesh / 2);  // the composite is neither pass alone
}

TEST_F(PassTable, ASecondPassOnTheSameMeshSamplesTheFirstPassesTarget) {
    const Workspace w = effects();
    const Image composed = render(w, "render_to_texture");
    // The first pass drawn straight into the frame: what the target holds.
    const Image direct = render(w, "render_to_texture", [](TechniqueDesc& t) {
        t.passes[0].target = Located<std::string>{"", {}};
        t.passes.pop_back();
    });
    ASSERT_FALSE(composed.empty() || direct.empty());
    const glm::ivec3 clear = bytes(direct, 0, 0);
    std::size_t mesh = 0, swapped = 0, coloured = 0;
    for (int y = 0; y < k_size; ++y)
        for (int x = 0; x < k_size; ++x) {
            const glm::ivec3 d = bytes(direct, x, y);
            if (d == clear) continue;
            ++mesh;
            const glm::ivec3 c = bytes(composed, x, y);
            if (std::abs(c.r - d.b) <= 1 && std::abs(c.g - d.g) <= 1 && std::abs(c.b - d.r) <= 1) ++swapped;
            if (d.r != d.b) ++coloured;
        }
    std::printf("render_to_texture: %zu mesh pixels, %zu read back red/blue swapped, %zu with red != blue\n", mesh,
                swapped, coloured);
    EXPECT_GT(mesh, static_cast<std::size_t>(k_size * k_size / 5));
    EXPECT_GE(swapped, mesh * 99 / 100);
    EXPECT_GT(coloured, mesh / 4);  // the swap is visible, so reading the wrong image would show
}

TEST_F(PassTable, GlassBlendsBothWallsOverTheBackgroundWithDepthWritesOff) {
    const Workspace w = effects();
    const Image glass = render(w, "glass");
    const Image background = render(w, "glass", [](TechniqueDesc& t) { t.passes.pop_back(); });
    ASSERT_FALSE(glass.empty() || background.empty());
    const glm::dvec3 pane(0.30, 0.60, 0.90);  // glass.frag writes linear values; the sRGB target blends in linear
    std::size_t covered = 0, two_walls = 0;
    for (int y = 0; y < k_size; ++y)
        for (int x = 0; x < k_size; ++x) {
            if (bytes(glass, x, y) == bytes(background, x, y)) continue;
            ++covered;
            // Two layers of 30 % over the backdrop, in linear light: 0.51·pane + 0.49·backdrop.
            const glm::dvec3 expected = 0.51 * pane + 0.49 * linear(background, x, y);
            if (distance(linear(glass, x, y), expected) <= k_step) ++two_walls;
        }
    std::printf("glass: %zu covered pixels, %zu show both walls over the backdrop\n", covered, two_walls);
    EXPECT_GT(covered, static_cast<std::size_t>(k_size * k_size / 5));
    EXPECT_GE(two_walls, covered * 97 / 100);  // the silhouette's edge pixels cover one wall only
}

TEST_F(PassTable, WireframeDrawsTheEdgesOnly) {
    const Workspace w = effects();
    const Image wire = render(w, "wireframe");
    const Image filled = render(w, "wireframe", [](TechniqueDesc& t) { t.passes[0].polygon = TAM_POLYGON_FILL; });
    ASSERT_FALSE(wire.empty() || filled.empty());
    const glm::ivec3 clear = bytes(filled, 0, 0);
    std::size_t inside = 0, lines = 0;
    for (int y = 0; y < k_size; ++y)
        for (int x = 0; x < k_size; ++x) {
            if (bytes(filled, x, y) == clear) continue;
            ++inside;
            if (bytes(wire, x, y) != clear) ++lines;
        }
    std::printf("wireframe: %zu pixels inside the silhouette, %zu on an edge\n", inside, lines);
    EXPECT_GT(inside, static_cast<std::size_t>(k_size * k_size / 5));
    EXPECT_GT(lines, inside / 20);
    EXPECT_LT(lines, inside / 2);
}

TEST_F(PassTable, CullingAndWindingDecideWhichWallShows) {
    const Workspace w = effects();
    const auto centre = [&](const std::function<void(TechniqueDesc&)>& edit) {
        const Image image = render(w, "culling", edit);
        return image.empty() ? glm::ivec3(-1) : bytes(image, k_size / 2, k_size / 2);
    };
    const glm::ivec3 green(89, 231, 124), red(243, 89, 89);  // facing.frag's colours, sRGB-encoded
    EXPECT_EQ(centre({}), red);  // front faces culled: the inside, seen from its back
    EXPECT_EQ(centre([](TechniqueDesc& t) { t.passes[0].cull = TAM_CULL_BACK; }), green);
    EXPECT_EQ(centre([](TechniqueDesc& t) { t.passes[0].cull = TAM_CULL_NONE; }), green);
    EXPECT_EQ(centre([](TechniqueDesc& t) {
                  t.passes[0].cull = TAM_CULL_NONE;
                  t.passes[0].front_face = TAM_FRONT_CW;  // the outside now counts as its back
              }),
              red);
}

// Two colour attachments written by one pass, each read back by its own pass into its own
// viewport of the frame: attachment 0 (red) on the left half, attachment 1 (blue) on the right.
TEST_F(PassTable, ColourAttachmentsAreReadByNameAndViewportsSplitTheFrame) {
    testing::TempFolder folder{"tamarin_pass_table_"};
    folder.write("full.vert", "#version 450 core\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position.xy, 0.0, 1.0); }\n");
    folder.write("two.frag", "#version 450 core\nlayout(location = 0) out vec4 a;\nlayout(location = 1) out vec4 b;\n"
                             "void main() { a = vec4(1.0, 0.0, 0.0, 1.0); b = vec4(0.0, 0.0, 1.0, 1.0); }\n");
    folder.write("show.frag", "#version 450 core\nuniform sampler2D u_in;\nout vec4 c;\n"
                              "void main() { c = vec4(texelFetch(u_in, ivec2(0), 0).rgb, 1.0); }\n");
    const std::string pass = "vertex = \"full.vert\"\ngeometry = \"fullscreen\"\ndepth = \"off\"\n";
    folder.write("workspace.toml", "[[technique]]\nname = \"mrt\"\n"
                                   "[[technique.target]]\nname = \"gbuf\"\nsize = [4, 4]\nattachments = 2\nformat = \"rgba8\"\n"
                                   "[[technique.pass]]\nfragment = \"two.frag\"\ntarget = \"gbuf\"\n" + pass +
                                   "[[technique.pass]]\nfragment = \"show.frag\"\nviewport = [0, 0, 64, 128]\n"
                                   "samplers = { u_in = \"gbuf\" }\n" + pass +
                                   "[[technique.pass]]\nfragment = \"show.frag\"\nviewport = [64, 0, 64, 128]\n"
                                   "samplers = { u_in = \"gbuf.1\" }\n" + pass);
    auto workspace = load_workspace(folder.path());
    ASSERT_TRUE(workspace.ok()) << format_diagnostic(workspace.error());
    const Image image = render(*workspace, "mrt");
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(bytes(image, 10, 64), glm::ivec3(255, 0, 0));
    EXPECT_EQ(bytes(image, 63, 64), glm::ivec3(255, 0, 0));
    EXPECT_EQ(bytes(image, 64, 64), glm::ivec3(0, 0, 255));
    EXPECT_EQ(bytes(image, 120, 64), glm::ivec3(0, 0, 255));
}

TEST_F(PassTable, ASamplerNothingFeedsIsAnErrorNamingSamplerPassAndShader) {
    Workspace w = effects();
    technique(w, "render_to_texture").passes[1].samplers.clear();
    const int line = technique(w, "render_to_texture").passes[1].where.line;
    PluginRegistry plugins({}, nullptr);
    auto plan = plan_workspace(std::move(w), plugins, ShaderLibrary::default_library(), "render_to_texture");
    ASSERT_TRUE(plan.ok()) << format_diagnostic(plan.error());
    Diagnostics report;
    auto renderer = WorkspaceRenderer::create(std::move(*plan), k_size, k_size, FramePrecision::srgb8, report);
    EXPECT_EQ(renderer, nullptr);  // never drawn reading whatever another unit holds
    std::string errors;
    for (const auto& d : report)
        if (d.severity == Severity::error) errors += format_diagnostic(d) + "\n";
    EXPECT_NE(errors.find("workspace.toml:" + std::to_string(line) + ":1: error: sampler 'scene' of pass 'composite' ("),
              std::string::npos)
        << errors;
    EXPECT_NE(errors.find("swizzle_scene.frag) has no texture: no image or render target feeds it"), std::string::npos)
        << errors;
}

// One pass over the fullscreen triangle, drawn by a shader that shrinks it into the frame: its
// vertices land at window (48, 56), (112, 56) and (48, 88) of the 128² frame, at clip depth
// u_z. The bottom edge runs along row 56, the long one is x-major.
class PassStatePixels : public PassTable {
protected:
    Image draw(const std::string& pass_keys, const std::string& clear = "clear = { color = [0, 0, 0, 1], depth = 1.0 }\n") {
        testing::TempFolder folder{"tamarin_pass_state_"};
        folder.write("small.vert", "#version 450 core\nin vec3 a_position;\nuniform float u_z;\n"
                                   "void main() { gl_Position = vec4(a_position.x * 0.25, a_position.y * 0.125, u_z, 1.0); }\n");
        folder.write("white.frag", "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
        folder.write("workspace.toml", "[[technique]]\nname = \"state\"\ncolor = \"legacy\"\nuniforms = { u_z = 0.2 }\n"
                                       "[[technique.pass]]\nvertex = \"small.vert\"\nfragment = \"white.frag\"\n"
                                       "geometry = \"fullscreen\"\ncull = \"none\"\n" + clear + pass_keys);
        auto workspace = load_workspace(folder.path());
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        return workspace ? render(*workspace, "state") : Image{};
    }
    // Window coordinates (row 0 at the bottom, as GL counts) into the top-first image.
    static glm::ivec3 at(const Image& image, int x, int window_y) { return bytes(image, x, image.height - 1 - window_y); }
    static int lit_in_column(const Image& image, int x) {
        int lit = 0;
        for (int y = 0; y < image.height; ++y) lit += bytes(image, x, y) != glm::ivec3(0);
        return lit;
    }
    static int lit(const Image& image) {
        int n = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) n += bytes(image, x, y) != glm::ivec3(0);
        return n;
    }
};

TEST_F(PassStatePixels, AColourMaskKeepsTheMaskedChannelsOfTheTarget) {
    const Image all = draw("");
    const Image masked = draw("color_mask = [true, false, true, true]\n");
    ASSERT_FALSE(all.empty() || masked.empty());
    EXPECT_EQ(at(all, 70, 60), glm::ivec3(255, 255, 255));     // inside the triangle
    EXPECT_EQ(at(masked, 70, 60), glm::ivec3(255, 0, 255));    // green kept at its clear value
    EXPECT_EQ(at(masked, 5, 5), glm::ivec3(0, 0, 0));          // outside: the clear
}

TEST_F(PassStatePixels, PointsAreDrawnAtTheirSizeCentredOnTheVertex) {
    const Image one = draw("polygon = \"point\"\n");
    const Image eight = draw("polygon = \"point\"\npoint_size = 8\n");
    ASSERT_FALSE(one.empty() || eight.empty());
    EXPECT_EQ(lit(one), 3);
    // An 8-pixel point covers the pixels whose centres lie within 4 of its vertex.
    EXPECT_EQ(lit(eight), 3 * 64);
    int inside = 0;
    for (const glm::ivec2 vertex : {glm::ivec2(48, 56), glm::ivec2(112, 56), glm::ivec2(48, 88)})
        for (int y = vertex.y - 4; y < vertex.y + 4; ++y)
            for (int x = vertex.x - 4; x < vertex.x + 4; ++x) inside += at(eight, x, y) == glm::ivec3(255);
    EXPECT_EQ(inside, 3 * 64);
}

TEST_F(PassStatePixels, LinesAreDrawnAtTheirWidth) {
    const Image thin = draw("polygon = \"line\"\n");
    const Image wide = draw("polygon = \"line\"\nline_width = 5\n");
    ASSERT_FALSE(thin.empty() || wide.empty());
    // Column 80 crosses two x-major edges (rows 56 and 72): one pixel each thin, and five each
    // wide (GL's wide x-major lines span `width` pixels in each column).
    EXPECT_EQ(lit_in_column(thin, 80), 2);
    EXPECT_EQ(lit_in_column(wide, 80), 10);
}

// GL's own depth convention, as a plain context has it: clip z 0.2 is window depth
// (0.2 + 1) / 2 = 0.6, tested with "less" against the pass's clear depth.
TEST_F(PassStatePixels, TheClearDepthIsWhatTheDepthTestComparesAgainst) {
    const Image behind = draw("", "clear = { color = [0, 0, 0, 1], depth = 0.55 }\n");
    const Image in_front = draw("", "clear = { color = [0, 0, 0, 1], depth = 0.65 }\n");
    ASSERT_FALSE(behind.empty() || in_front.empty());
    EXPECT_EQ(lit(behind), 0);
    EXPECT_EQ(at(in_front, 70, 60), glm::ivec3(255));
}

}  // namespace
}  // namespace tamarin
