// The semantics and the lights, through the shader: every semantic against a double-precision
// value computed here with GLM from the workspace's own numbers (not with the host's
// functions), eight mixed lights against a reference lighting sum, GL's fixed-function defaults
// through gl_LightSource / gl_LightModel / gl_FrontMaterial when a workspace declares none, and
// the warnings for a light placed where it lights nothing visible.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "headless_gl.h"
#include "plugin/technique_description.h"
#include "render/workspace_renderer.h"
#include "temp_folder.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_band = 4;  // pixels per check

class Semantics : public testing::HeadlessGl {
protected:
    void write(const std::string& name, const std::string& text) { std::ofstream(m_dir / name) << text; }

    std::unique_ptr<WorkspaceRenderer> build(const std::string& manifest, int width, int height,
                                             FramePrecision precision = FramePrecision::srgb8) {
        write("workspace.toml", manifest);
        m_report = {};
        auto workspace = load_workspace(m_dir);
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        if (!workspace) return nullptr;
        PluginRegistry plugins({fs::path(TAMARIN_TEST_PLUGIN_DIR), fs::path(TAMARIN_PLUGIN_DIR)}, nullptr);
        ShaderLibrary library{{fs::path(TAMARIN_SOURCE_DIR) / "tests/data/shaders",
                               ShaderLibrary::default_library().dirs.front()}};
        auto plan = plan_workspace(std::move(*workspace), plugins, library, "");
        if (!plan) {
            m_report.add(plan.error());
            return nullptr;
        }
        return WorkspaceRenderer::create(std::move(*plan), width, height, precision, m_report);
    }

    static bool green(const Image& image, int band) {
        const std::size_t p = (static_cast<std::size_t>(image.width) + static_cast<std::size_t>(band * k_band + 1)) *
                              image.bytes_per_pixel();
        return image.pixels[p] < 10 && image.pixels[p + 1] > 245 && image.pixels[p + 2] < 10;
    }
    // RGB of a float frame at the centre of a band, row 1.
    static glm::dvec3 colour(const Image& image, int band) {
        float rgb[3];
        const std::size_t p = (static_cast<std::size_t>(image.width) + static_cast<std::size_t>(band * k_band + 1)) *
                              image.bytes_per_pixel();
        std::memcpy(rgb, image.pixels.data() + p, sizeof rgb);
        return {rgb[0], rgb[1], rgb[2]};
    }

    bool reported(Severity severity, const std::string& text) const {
        for (const auto& d : m_report)
            if (d.severity == severity && format_diagnostic(d).find(text) != std::string::npos) return true;
        return false;
    }
    std::string report_text() const {
        std::string text;
        for (const auto& d : m_report) text += format_diagnostic(d) + "\n";
        return text;
    }

    testing::TempFolder m_folder{"tamarin_semantics_"};
    const fs::path& m_dir = m_folder.path();
    Diagnostics m_report;
};

std::string number(double x) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

std::string toml_values(const double* v, int n) {
    std::string text = "[";
    for (int i = 0; i < n; ++i) text += (i ? ", " : "") + number(v[i]);
    return text + "]";
}

// [[c0], [c1], …]: columns, as the workspace writes matrices.
template <int C, int R>
std::string toml_matrix(const glm::mat<C, R, double>& m) {
    std::string text = "[";
    for (int c = 0; c < C; ++c) text += (c ? ", " : "") + toml_values(&m[c][0], R);
    return text + "]";
}

// The scene of the semantic checks, and its matrices as this test computes them: GLM's lookAt
// and perspective, the model T · Rz · Ry · Rx · S the README documents, and the [0, 1] depth
// remap the host gives the GPU (README: "depth").
constexpr double k_fov = 50.0, k_near = 0.5, k_far = 40.0;
const glm::dvec3 k_eye(1.5, 2.0, 4.0), k_target(0.0, 0.25, -0.5), k_up(0.0, 1.0, 0.0);
const glm::dvec3 k_translate(0.25, -0.5, 0.75), k_rotate(20.0, 35.0, -10.0), k_scale(1.5, 0.75, 2.0);
constexpr int k_width = 320, k_height = 4;

glm::dmat4 test_model() {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), k_translate);
    m = glm::rotate(m, glm::radians(k_rotate.z), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(k_rotate.y), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(k_rotate.x), glm::dvec3(1, 0, 0));
    return glm::scale(m, k_scale);
}
glm::dmat4 test_view() { return glm::lookAt(k_eye, k_target, k_up); }
// GL's own projection, depth to [−1, 1], as a plain context gives it (standard depth).
glm::dmat4 test_projection() {
    return glm::perspective(glm::radians(k_fov), double(k_width) / k_height, k_near, k_far);
}

struct Check {
    std::string semantic;
    std::string type;      // GLSL
    std::string expected;  // TOML
};

// Matrix semantics: the matrix, inverse, transpose, inverse-transpose, as mat4 and (some) mat3.
std::vector<Check> matrix_checks() {
    const glm::dmat4 W = test_model(), V = test_view(), P = test_projection();
    const std::pair<const char*, glm::dmat4> bases[] = {
        {"model", W}, {"view", V}, {"projection", P}, {"model_view", V * W}, {"view_projection", P * V},
        {"model_view_projection", P * V * W}};
    std::vector<Check> checks;
    for (const auto& [name, M] : bases) {
        const std::string n = name;
        checks.push_back({n, "mat4", toml_matrix(M)});
        checks.push_back({"inverse_" + n, "mat4", toml_matrix(glm::inverse(M))});
        checks.push_back({"transpose_" + n, "mat4", toml_matrix(glm::transpose(M))});
        checks.push_back({"inverse_transpose_" + n, "mat4", toml_matrix(glm::transpose(glm::inverse(M)))});
        checks.push_back({"inverse_transpose_" + n, "mat3", toml_matrix(glm::dmat3(glm::transpose(glm::inverse(M))))});
    }
    checks.push_back({"inverse_view", "mat3", toml_matrix(glm::dmat3(glm::inverse(V)))});
    checks.push_back({"model", "mat3", toml_matrix(glm::dmat3(W))});
    checks.push_back({"normal_matrix", "mat3", toml_matrix(glm::transpose(glm::inverse(glm::dmat3(V * W))))});
    checks.push_back({"model_normal_matrix", "mat3", toml_matrix(glm::transpose(glm::inverse(glm::dmat3(W))))});
    return checks;
}

std::vector<Check> vector_and_scalar_checks(std::uint32_t frame, double time, double delta, double cycle) {
    const glm::dvec3 forward = glm::normalize(k_target - k_eye);
    const glm::dvec3 side = glm::normalize(glm::cross(forward, k_up));
    const glm::dvec3 up = glm::cross(side, forward);
    const auto v3 = [](const glm::dvec3& v) { return toml_values(&v[0], 3); };
    const double t01 = std::fmod(time, cycle) / cycle, two_pi = 2.0 * std::acos(-1.0);
    return {
        {"camera_position", "vec3", v3(k_eye)},
        {"camera_position", "vec4", "[" + number(k_eye.x) + ", " + number(k_eye.y) + ", " + number(k_eye.z) + ", 1]"},
        {"camera_direction", "vec3", v3(forward)},
        {"camera_up", "vec3", v3(up)},
        {"camera_side", "vec3", v3(side)},
        {"camera_position_eye", "vec4", "[0, 0, 0, 1]"},
        {"camera_direction_eye", "vec3", "[0, 0, -1]"},
        {"camera_up_eye", "vec3", "[0, 1, 0]"},
        {"viewport_width", "float", number(k_width)},
        {"viewport_height", "float", number(k_height)},
        {"viewport_width_inverse", "float", number(1.0 / k_width)},
        {"viewport_height_inverse", "float", number(1.0 / k_height)},
        {"resolution", "vec2", "[" + number(k_width) + ", " + number(k_height) + "]"},
        {"resolution_inverse", "vec2", "[" + number(1.0 / k_width) + ", " + number(1.0 / k_height) + "]"},
        {"time", "float", number(time)},
        {"time_delta", "float", number(delta)},
        {"frame", "int", std::to_string(frame)},
        {"frame", "float", std::to_string(frame)},
        {"time_cycle", "float", number(t01)},
        {"time_cycle_2pi", "float", number(t01 * two_pi)},
        {"time_cycle_period", "float", number(cycle)},
        {"sin_time", "float", number(std::sin(time))},
        {"cos_time", "float", number(std::cos(time))},
        {"tan_time", "float", number(std::tan(time))},
        {"sin_time_cycle", "float", number(std::sin(t01))},
        {"cos_time_cycle", "float", number(std::cos(t01))},
        {"tan_time_cycle", "float", number(std::tan(t01))},
        {"sin_time_cycle_2pi", "float", number(std::sin(t01 * two_pi))},
        {"cos_time_cycle_2pi", "float", number(std::cos(t01 * two_pi))},
        {"tan_time_cycle_2pi", "float", number(std::tan(t01 * two_pi))},
        {"pass_index", "int", "0"},
        {"far_depth", "float", "1"},
    };
}

// A probe technique: uniform s_K fed by the semantic, e_K the expected value; band K is green
// when they agree to 2e-6 relative (float rounding of values and of the matrix products; a wrong
// matrix or a transposed one is off by far more).
struct Probe {
    std::string shader;
    std::string manifest;
};

const char* const k_full_vert =
    "#version 450 core\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position.xy, 0.0, 1.0); }\n";

// The test scene; `transformed` = false keeps the model matrix the identity.
std::string scene_manifest(const std::string& scene_extra, bool transformed = true) {
    const std::string transform = "[scene.transform]\ntranslate = " + toml_values(&k_translate[0], 3) + "\nrotate = " +
                                  toml_values(&k_rotate[0], 3) + "\nscale = " + toml_values(&k_scale[0], 3) + "\n";
    return "[scene]\n" + scene_extra + "[scene.mesh]\nkind = \"plane\"\n" + (transformed ? transform : "") +
           "[scene.camera]\neye = " + toml_values(&k_eye[0], 3) +
           "\ntarget = " + toml_values(&k_target[0], 3) + "\nup = " + toml_values(&k_up[0], 3) + "\nfov_y = " +
           number(k_fov) + "\nnear = " + number(k_near) + "\nfar = " + number(k_far) + "\n";
}

Probe probe(const std::vector<Check>& checks, const std::string& scene_extra) {
    std::string shader = "#version 450 core\nout vec4 frag_color;\n"
                         "bool near(float a, float b) { return abs(a - b) <= 2e-6 * max(1.0, abs(b)); }\n"
                         "bool near(vec2 a, vec2 b) { return near(a.x, b.x) && near(a.y, b.y); }\n"
                         "bool near(vec3 a, vec3 b) { return near(a.xy, b.xy) && near(a.z, b.z); }\n"
                         "bool near(vec4 a, vec4 b) { return near(a.xyz, b.xyz) && near(a.w, b.w); }\n"
                         "bool near(mat3 a, mat3 b) { return near(a[0], b[0]) && near(a[1], b[1]) && near(a[2], b[2]); }\n"
                         "bool near(mat4 a, mat4 b) { return near(a[0], b[0]) && near(a[1], b[1]) && near(a[2], b[2]) && near(a[3], b[3]); }\n"
                         "bool near(int a, int b) { return a == b; }\n";
    std::string semantics = "[technique.semantics]\n", uniforms = "[technique.uniforms]\n", body;
    for (std::size_t k = 0; k < checks.size(); ++k) {
        const std::string i = std::to_string(k);
        shader += "uniform " + checks[k].type + " s" + i + ";\nuniform " + checks[k].type + " e" + i + ";\n";
        semantics += "s" + i + " = \"" + checks[k].semantic + "\"\n";
        uniforms += "e" + i + " = " + checks[k].expected + "\n";
        body += "    c[" + i + "] = near(s" + i + ", e" + i + ");\n";
    }
    const std::string n = std::to_string(checks.size());
    shader += "void main() {\n    bool c[" + n + "];\n" + body + "    int band = int(gl_FragCoord.x) / 4;\n"
              "    frag_color = band < " + n + " ? (c[band] ? vec4(0, 1, 0, 1) : vec4(1, 0, 0, 1)) : vec4(0, 0, 1, 1);\n}\n";
    return {shader, scene_manifest(scene_extra) +
                        "[[technique]]\nname = \"probe\"\n[[technique.pass]]\nname = \"probe\"\nvertex = \"full.vert\"\n"
                        "fragment = \"probe.frag\"\ngeometry = \"fullscreen\"\ndepth = \"off\"\n" + semantics + uniforms};
}

}  // namespace

TEST_F(Semantics, EverySemanticMatchesAnIndependentDoublePrecisionComputation) {
    const std::uint32_t frame = 7;
    const double time = 250.3, delta = 0.04, cycle = 100.0;
    std::vector<Check> checks = matrix_checks();
    for (auto& c : vector_and_scalar_checks(frame, time, delta, cycle)) checks.push_back(c);
    ASSERT_LE(static_cast<int>(checks.size()) * k_band, k_width);
    const Probe p = probe(checks, "time_cycle = " + number(cycle) + "\n");
    write("full.vert", k_full_vert);
    write("probe.frag", p.shader);
    auto renderer = build(p.manifest, k_width, k_height);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_FALSE(reported(Severity::error, "")) << report_text();
    auto image = renderer->render_image(0, {frame, time, delta});
    ASSERT_TRUE(image.ok());
    std::string failed;
    for (std::size_t k = 0; k < checks.size(); ++k)
        if (!green(*image, static_cast<int>(k))) failed += " [" + checks[k].semantic + " as " + checks[k].type + "]";
    EXPECT_EQ(failed, "") << "semantics that differ from the double-precision value:" << failed;
}

TEST_F(Semantics, EveryRenderMonkeyNameFindsItsSemantic) {
    // A few names users know, each to the semantic that computes it; an unknown name to none.
    EXPECT_EQ(semantic_from_render_monkey("WorldInverseTranspose"), TAM_SEMANTIC_INVERSE_TRANSPOSE_MODEL);
    EXPECT_EQ(semantic_from_render_monkey("ViewProjectionInverse"), TAM_SEMANTIC_INVERSE_VIEW_PROJECTION);
    EXPECT_EQ(semantic_from_render_monkey("Time0_1"), TAM_SEMANTIC_TIME_CYCLE);
    EXPECT_EQ(semantic_from_render_monkey("RandomFraction3PerPass"), TAM_SEMANTIC_RANDOM);
    EXPECT_EQ(semantic_from_render_monkey("ViewportWidthInverse"), TAM_SEMANTIC_VIEWPORT_WIDTH_INVERSE);
    EXPECT_EQ(semantic_from_render_monkey("World"), TAM_SEMANTIC_MODEL);
    EXPECT_FALSE(semantic_from_render_monkey("Wrold").has_value());
    // Every name maps back to a semantic that lists it: the table is the one source.
    for (const auto& name : semantic_names()) {
        const auto semantic = semantic_from_name(name);
        ASSERT_TRUE(semantic.has_value()) << name;
        for (const auto& rm : semantic_render_monkey_names(*semantic))
            EXPECT_EQ(semantic_from_render_monkey(rm), semantic) << rm;
    }
}

// The README's table is what the lookup does: each RenderMonkey name of a row finds the Tamarin
// semantic beside it (one for the row, or the one in the same place), a "not computed" name
// finds none, and every RenderMonkey name the table of semantics knows is in a row.
TEST_F(Semantics, TheReadmeRenderMonkeyTableIsTheLookup) {
    std::ifstream readme(fs::path(TAMARIN_SOURCE_DIR) / "README.md");
    ASSERT_TRUE(readme) << "README.md";
    const auto quoted = [](const std::string& cell) {
        std::vector<std::string> names;
        for (std::size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open + 1)) {
            const std::size_t close = cell.find('`', open + 1);
            if (close == std::string::npos) break;
            names.push_back(cell.substr(open + 1, close - open - 1));
            open = close;
        }
        return names;
    };
    std::string line;
    bool in_table = false;
    std::set<std::string> listed;
    int rows = 0;
    while (std::getline(readme, line)) {
        if (line.rfind("### RenderMonkey's predefined variables", 0) == 0) in_table = true;
        else if (in_table && line.rfind("#", 0) == 0) break;
        if (!in_table || line.rfind("| `", 0) != 0) continue;
        const std::size_t middle = line.find(" | ");
        ASSERT_NE(middle, std::string::npos) << line;
        const auto left = quoted(line.substr(0, middle)), right = quoted(line.substr(middle + 3));
        ++rows;
        for (std::size_t i = 0; i < left.size(); ++i) {
            listed.insert(left[i]);
            const auto found = semantic_from_render_monkey(left[i]);
            if (right.empty()) {
                EXPECT_FALSE(found.has_value()) << left[i] << " is listed as not computed";
                continue;
            }
            ASSERT_TRUE(right.size() == 1 || right.size() == left.size()) << line;
            const std::string& expected = right.size() == 1 ? right[0] : right[i];
            ASSERT_TRUE(found.has_value()) << left[i] << " (README: " << expected << ")";
            EXPECT_EQ(semantic_name(*found), expected) << left[i];
        }
    }
    EXPECT_GT(rows, 10);
    for (const auto& name : semantic_names())
        for (const auto& rm : semantic_render_monkey_names(*semantic_from_name(name)))
            EXPECT_TRUE(listed.count(rm)) << rm << " (" << name << ") is missing from the README's table";
}

TEST_F(Semantics, PassIndexCountsThePassesInOrder) {
    // Two passes, each drawing its own 4-pixel column; green where pass_index is the column.
    write("full.vert", k_full_vert);
    write("pass.frag", "#version 450 core\nuniform int u_pass;\nout vec4 c;\nvoid main() {\n"
                       "    c = u_pass == int(gl_FragCoord.x) / 4 ? vec4(0, 1, 0, 1) : vec4(1, 0, 0, 1);\n}\n");
    const std::string pass = "vertex = \"full.vert\"\nfragment = \"pass.frag\"\ngeometry = \"fullscreen\"\ndepth = \"off\"\n";
    auto renderer = build(scene_manifest("") + "[[technique]]\nname = \"passes\"\n[[technique.pass]]\nname = \"a\"\n" + pass +
                              "viewport = [0, 0, 4, 4]\n[[technique.pass]]\nname = \"b\"\n" + pass +
                              "viewport = [4, 0, 4, 4]\nclear = \"none\"\n[technique.semantics]\nu_pass = \"pass_index\"\n",
                          8, 4);
    ASSERT_NE(renderer, nullptr) << report_text();
    auto image = renderer->render_image(0, {0, 0.0, 0.0});
    ASSERT_TRUE(image.ok());
    EXPECT_TRUE(green(*image, 0)) << "pass 0";
    EXPECT_TRUE(green(*image, 1)) << "pass 1";
}

TEST_F(Semantics, RandomValuesAreReplayableAndNewEachFrameAndPass) {
    // Pass a writes its random and the technique's random, pass b the same into the next pixels:
    // per pass they differ, per technique they agree; a frame rendered again gives the same.
    write("full.vert", k_full_vert);
    write("rand.frag", "#version 450 core\nuniform vec4 u_pass_random;\nuniform vec4 u_technique_random;\nout vec4 c;\n"
                       "void main() { c = int(gl_FragCoord.x) % 8 < 4 ? u_pass_random : u_technique_random; }\n");
    const std::string p = "vertex = \"full.vert\"\nfragment = \"rand.frag\"\ngeometry = \"fullscreen\"\ndepth = \"off\"\n";
    auto renderer = build(scene_manifest("") + "[[technique]]\nname = \"random\"\ncolor = \"linear\"\n"
                              "[[technique.pass]]\nname = \"a\"\n" + p + "viewport = [0, 0, 8, 4]\n"
                              "[[technique.pass]]\nname = \"b\"\n" + p + "viewport = [8, 0, 8, 4]\nclear = \"none\"\n"
                              "[technique.semantics]\nu_pass_random = \"random\"\nu_technique_random = \"random_per_technique\"\n",
                          16, 4, FramePrecision::float32);
    ASSERT_NE(renderer, nullptr) << report_text();
    const auto values = [&](std::uint32_t frame) {
        auto image = renderer->render_image(0, {frame, frame / 60.0, 1 / 60.0});
        EXPECT_TRUE(image.ok());
        std::vector<glm::dvec3> v;
        for (int band = 0; band < 4; ++band) v.push_back(colour(*image, band));
        return v;  // pass a, technique (in a), pass b, technique (in b)
    };
    const auto f3 = values(3), f4 = values(4), f3_again = values(3);
    EXPECT_EQ(f3, f3_again) << "the same frame must get the same numbers";
    EXPECT_NE(f3[0], f4[0]) << "a new frame gets new numbers";
    EXPECT_NE(f3[0], f3[2]) << "each pass gets its own";
    EXPECT_EQ(f3[1], f3[3]) << "random_per_technique is one value for every pass of the frame";
    for (const auto& v : f3)
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(v[k], 0.0);
            EXPECT_LT(v[k], 1.0);
        }
    EXPECT_NE(f3[0].x, f3[0].y) << "components differ";
}


TEST_F(Semantics, TextureMatricesAreSetFromTheWorkspaceAndAnimate) {
    // gl_TextureMatrix[1] animated (scale, offset, rotate, scroll, spin), [3] written out, the
    // others the identity; the expected matrices computed here with GLM at t = 2.5 s.
    const double t = 2.5;
    glm::dmat4 animated = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0.25, 0.0) + t * glm::dvec3(0.1, -0.2, 0.0));
    animated = glm::rotate(animated, glm::radians(30.0 + 45.0 * t), glm::dvec3(0, 0, 1));
    animated = glm::scale(animated, glm::dvec3(2.0, 3.0, 1.0));
    glm::dmat4 written(1.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) written[c][r] = 1 + c * 4 + r;
    write("full.vert", k_full_vert);
    write("tm.frag", "#version 110\nuniform mat4 e1;\nuniform mat4 e3;\n"
                     "bool near(mat4 a, mat4 b) { for (int c = 0; c < 4; ++c) if (any(greaterThan(abs(a[c] - b[c]), "
                     "vec4(1e-5)))) return false; return true; }\n"
                     "void main() {\n    int band = int(gl_FragCoord.x) / 4;\n    bool ok = band == 0 ? near(gl_TextureMatrix[0], mat4(1.0))"
                     " : band == 1 ? near(gl_TextureMatrix[1], e1) : band == 2 ? near(gl_TextureMatrix[2], mat4(1.0))"
                     " : near(gl_TextureMatrix[3], e3);\n"
                     "    gl_FragColor = ok ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0);\n}\n");
    auto renderer = build(scene_manifest("") + "[[technique]]\nname = \"tm\"\n[[technique.pass]]\nname = \"p\"\n"
                              "vertex = \"full.vert\"\nfragment = \"tm.frag\"\ngeometry = \"fullscreen\"\ndepth = \"off\"\n"
                              "[technique.texture_matrices]\n"
                              "1 = { scale = [2, 3], offset = [0.5, 0.25], rotate = 30, scroll = [0.1, -0.2], spin = 45 }\n"
                              "3 = " + toml_matrix(written) + "\n[technique.uniforms]\ne1 = " + toml_matrix(animated) +
                              "\ne3 = " + toml_matrix(written) + "\n",
                          16, 4);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(renderer->technique(0).is_time_dependent()) << "a spinning texture matrix animates the frames";
    auto image = renderer->render_image(0, {150, t, 1 / 60.0});
    ASSERT_TRUE(image.ok());
    const char* names[] = {"unit 0 identity", "unit 1 animated", "unit 2 identity", "unit 3 as written"};
    for (int band = 0; band < 4; ++band) EXPECT_TRUE(green(*image, band)) << names[band];
}

// [SECTION] Lights

struct TestLight {
    std::string type, space;
    glm::dvec3 position, ambient, diffuse, specular, attenuation{1, 0, 0}, spot_direction{0, 0, -1};
    double exponent = 0, cutoff = 180;
};

// Eight mixed lights: point, directional and spot, in world and in eye space.
std::vector<TestLight> eight_lights() {
    return {
        {"point", "world", {2, 3, 1}, {0.02, 0.02, 0.02}, {0.3, 0.2, 0.1}, {0.2, 0.2, 0.2}, {1, 0.1, 0.02}},
        {"directional", "world", {-1, 2, 0.5}, {0, 0, 0}, {0.1, 0.2, 0.3}, {0.1, 0.1, 0.1}},
        {"spot", "world", {0, 3, 0}, {0, 0, 0}, {0.4, 0.4, 0.1}, {0.3, 0.3, 0.3}, {1, 0, 0}, {0, -1, 0}, 4, 40},
        {"point", "eye", {0.5, 0.25, 0.5}, {0, 0, 0}, {0.1, 0.3, 0.1}, {0.1, 0.1, 0.1}, {1, 0.2, 0}},
        {"directional", "eye", {0, 0, 1}, {0.01, 0.01, 0.01}, {0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}},
        {"spot", "eye", {0.25, 0.25, 0}, {0, 0, 0}, {0.2, 0.1, 0.3}, {0.2, 0.2, 0.2}, {1, 0, 0.05}, {0, 0, -1}, 10, 25},
        {"point", "world", {-2, 1, 2}, {0, 0, 0}, {0.2, 0.05, 0.05}, {0.1, 0, 0}, {0.5, 0, 0.1}},
        {"directional", "world", {0, 1, -1}, {0.03, 0.02, 0.01}, {0.05, 0.1, 0.05}, {0, 0, 0}},
    };
}

std::string lights_manifest(const std::vector<TestLight>& lights) {
    std::string text;
    const auto v3 = [](const glm::dvec3& v) { return toml_values(&v[0], 3); };
    for (const auto& l : lights) {
        text += "[[scene.lights]]\ntype = \"" + l.type + "\"\nspace = \"" + l.space + "\"\n" +
                (l.type == "directional" ? "direction = " : "position = ") + v3(l.position) + "\nambient = " +
                v3(l.ambient) + "\ndiffuse = " + v3(l.diffuse) + "\nspecular = " + v3(l.specular) +
                "\nattenuation = " + v3(l.attenuation) + "\n";
        if (l.type == "spot")
            text += "spot_direction = " + v3(l.spot_direction) + "\nspot_exponent = " + number(l.exponent) +
                    "\nspot_cutoff = " + number(l.cutoff) + "\n";
    }
    return text;
}

// The sample points, on the camera's side of the scene, each with its normal (world space);
// the shaders hold the same numbers, exact in float.
glm::dvec3 sample_point(int k) { return {(k % 4) * 0.5 - 0.75, 0.125 * (k % 3), (k / 4) * 0.5 - 0.75}; }
glm::dvec3 sample_normal(int k) { return glm::normalize(glm::dvec3((k % 3 - 1) * 0.25, 1.0, (k % 2) * 0.25 - 0.125)); }
constexpr int k_samples = 16;
const glm::dvec3 k_mat_ambient(0.5, 0.6, 0.7), k_mat_diffuse(0.9, 0.8, 0.7), k_mat_specular(0.5, 0.5, 0.5);
constexpr double k_shininess = 16, k_model_ambient = 0.05;
const glm::dvec3 k_model_ambient_rgb(k_model_ambient);

// The lighting sum of the probes' shaders, in double and in eye space, from the lights as the
// manifest writes them: world-space ones moved by this test's view matrix.
glm::dvec3 reference_lighting(const std::vector<TestLight>& lights, int k) {
    const glm::dmat4 view = test_view();
    const glm::dvec3 P(view * glm::dvec4(sample_point(k), 1.0));
    const glm::dvec3 N = glm::normalize(glm::dmat3(view) * sample_normal(k));  // the view has no scale
    const glm::dvec3 V = glm::normalize(-P);
    glm::dvec3 sum = glm::dvec3(k_model_ambient) * k_mat_ambient;
    for (const auto& l : lights) {
        const bool directional = l.type == "directional", world = l.space == "world";
        glm::dvec4 position(l.position, directional ? 0.0 : 1.0);
        if (world) position = view * position;
        const glm::dvec3 spot_direction = world ? glm::dmat3(view) * l.spot_direction : l.spot_direction;
        glm::dvec3 L = directional ? glm::dvec3(position) : glm::dvec3(position) - P;
        const double d = glm::length(L);
        L = glm::normalize(L);
        double attenuation = directional ? 1.0 : 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
        if (l.type == "spot") {
            const double c = glm::dot(-L, glm::normalize(spot_direction));
            attenuation *= c < std::cos(glm::radians(l.cutoff)) ? 0.0 : std::pow(std::max(c, 0.0), l.exponent);
        }
        const double ndl = std::max(glm::dot(N, L), 0.0);
        const double ndh = std::max(glm::dot(N, glm::normalize(L + V)), 0.0);
        const double specular = ndl > 0.0 ? std::pow(ndh, k_shininess) : 0.0;
        sum += attenuation * (l.ambient * k_mat_ambient + l.diffuse * k_mat_diffuse * ndl + l.specular * k_mat_specular * specular);
    }
    return sum;
}

// The shaders' common part: the sample of this band and the lighting sum over eight lights.
const char* const k_lighting_common = R"(
out vec4 frag_color;
vec3 sample_point(int k) { return vec3(float(k % 4) * 0.5 - 0.75, 0.125 * float(k % 3), float(k / 4) * 0.5 - 0.75); }
vec3 sample_normal(int k) { return normalize(vec3(float(k % 3 - 1) * 0.25, 1.0, float(k % 2) * 0.25 - 0.125)); }
vec3 light_term(vec3 P, vec3 N, vec4 position, vec3 spot_direction, float cos_cutoff, float exponent, vec3 att,
                vec3 ambient, vec3 diffuse, vec3 specular, vec3 ma, vec3 md, vec3 ms, float shininess) {
    vec3 V = normalize(-P);
    vec3 L = position.w == 0.0 ? position.xyz : position.xyz - P;
    float d = length(L);
    L = normalize(L);
    float a = position.w == 0.0 ? 1.0 : 1.0 / (att.x + att.y * d + att.z * d * d);
    if (cos_cutoff > -1.0) {
        float c = dot(-L, normalize(spot_direction));
        a *= c < cos_cutoff ? 0.0 : pow(max(c, 0.0), exponent);
    }
    float ndl = max(dot(N, L), 0.0);
    float ndh = max(dot(N, normalize(L + V)), 0.0);
    float s = ndl > 0.0 ? pow(ndh, shininess) : 0.0;
    return a * (ambient * ma + diffuse * md * ndl + specular * ms * s);
}
)";

// gl_LightSource, gl_LightModel and gl_FrontMaterial, in a compatibility context.
const char* const k_legacy_lighting = R"(#version 450 compatibility
%COMMON%
void main() {
    int k = int(gl_FragCoord.x) / 4;
    vec3 P = (gl_ModelViewMatrix * vec4(sample_point(k), 1.0)).xyz;
    vec3 N = normalize(gl_NormalMatrix * sample_normal(k));
    vec3 sum = gl_LightModel.ambient.rgb * gl_FrontMaterial.ambient.rgb;
    for (int i = 0; i < 8; ++i)
        // GL's spotCosCutoff for 180 (not a spot) is not exactly −1 on every driver.
        sum += light_term(P, N, gl_LightSource[i].position, gl_LightSource[i].spotDirection,
                          gl_LightSource[i].spotCutoff == 180.0 ? -1.0 : gl_LightSource[i].spotCosCutoff,
                          gl_LightSource[i].spotExponent,
                          vec3(gl_LightSource[i].constantAttenuation, gl_LightSource[i].linearAttenuation,
                               gl_LightSource[i].quadraticAttenuation),
                          gl_LightSource[i].ambient.rgb, gl_LightSource[i].diffuse.rgb, gl_LightSource[i].specular.rgb,
                          gl_FrontMaterial.ambient.rgb, gl_FrontMaterial.diffuse.rgb, gl_FrontMaterial.specular.rgb,
                          gl_FrontMaterial.shininess);
    frag_color = vec4(sum, 1.0);
}
)";

// The light_* semantics as arrays of eight (eye-space positions; spot directions moved to eye
// space by the view semantic).
const char* const k_modern_lighting = R"(#version 450 core
%COMMON%
uniform mat4 u_view;
uniform vec4 u_position[8];
uniform vec3 u_spot_direction[8];
uniform float u_cos_cutoff[8];
uniform float u_exponent[8];
uniform vec3 u_attenuation[8];
uniform vec3 u_ambient[8];
uniform vec3 u_diffuse[8];
uniform vec3 u_specular[8];
uniform vec3 u_ma, u_md, u_ms;
uniform float u_shininess;
uniform vec3 u_model_ambient;
void main() {
    int k = int(gl_FragCoord.x) / 4;
    vec3 P = (u_view * vec4(sample_point(k), 1.0)).xyz;
    vec3 N = normalize(mat3(u_view) * sample_normal(k));
    vec3 sum = u_model_ambient * u_ma;
    for (int i = 0; i < 8; ++i)
        sum += light_term(P, N, u_position[i], mat3(u_view) * u_spot_direction[i], u_cos_cutoff[i], u_exponent[i],
                          u_attenuation[i], u_ambient[i], u_diffuse[i], u_specular[i], u_ma, u_md, u_ms, u_shininess);
    frag_color = vec4(sum, 1.0);
}
)";

std::string with_common(std::string shader) {
    shader.replace(shader.find("%COMMON%"), 8, k_lighting_common);
    return shader;
}

std::string lit_technique(const std::string& name, const std::string& fragment) {
    const auto v3 = [](const glm::dvec3& v) { return toml_values(&v[0], 3); };
    return "[[technique]]\nname = \"" + name + "\"\ncolor = \"linear\"\n[[technique.pass]]\nname = \"lit\"\n"
           "vertex = \"full.vert\"\nfragment = \"" + fragment + "\"\ngeometry = \"fullscreen\"\ndepth = \"off\"\n"
           "[technique.material]\nambient = " + v3(k_mat_ambient) + "\ndiffuse = " + v3(k_mat_diffuse) +
           "\nspecular = " + v3(k_mat_specular) + "\nshininess = " + number(k_shininess) + "\n";
}

TEST_F(Semantics, EightMixedLightsMatchAReferenceThroughGlLightSourceAndTheLightSemantics) {
    const auto lights = eight_lights();
    write("full.vert", k_full_vert);
    write("legacy.frag", with_common(k_legacy_lighting));
    write("modern.frag", with_common(k_modern_lighting));
    const std::string modern_bindings =
        "[technique.semantics]\nu_view = \"view\"\nu_position = \"light_position_eye\"\n"
        "u_spot_direction = \"light_spot_direction\"\nu_cos_cutoff = \"light_spot_cos_cutoff\"\n"
        "u_exponent = \"light_spot_exponent\"\nu_attenuation = \"light_attenuation\"\nu_ambient = \"light_ambient\"\n"
        "u_diffuse = \"light_diffuse\"\nu_specular = \"light_specular\"\nu_ma = \"material_ambient\"\n"
        "u_md = \"material_diffuse\"\nu_ms = \"material_specular\"\nu_shininess = \"material_shininess\"\n"
        "[technique.uniforms]\nu_model_ambient = " + toml_values(&k_model_ambient_rgb[0], 3) + "\n";
    // No scene transform: the samples are world-space points, so the modelview is the view.
    const std::string manifest = scene_manifest("light_model_ambient = " + number(k_model_ambient) + "\n", false) +
                                 lights_manifest(lights) + lit_technique("legacy", "legacy.frag") +
                                 lit_technique("modern", "modern.frag") + modern_bindings;
    auto renderer = build(manifest, k_samples * k_band, 4, FramePrecision::float32);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_FALSE(reported(Severity::error, "")) << report_text();
    EXPECT_FALSE(reported(Severity::warning, "light ")) << report_text();
    // The shader works in float from float inputs; pow(·, 16) and pow(·, 10) of cosines near 1
    // amplify their relative error ~2e-7 about twenty-fold: 1e-4 absolute is far below any
    // misplaced light (a light in the wrong space moves these sums by 0.01 and more).
    constexpr double tolerance = 1e-4;
    for (std::size_t t = 0; t < 2; ++t) {
        auto image = renderer->render_image(t, {0, 0.0, 0.0});
        ASSERT_TRUE(image.ok());
        for (int k = 0; k < k_samples; ++k) {
            const glm::dvec3 expected = reference_lighting(lights, k), got = colour(*image, k);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(got[c], expected[c], tolerance)
                    << renderer->technique(t).name() << " sample " << k << " channel " << c;
        }
    }
}

TEST_F(Semantics, AWorkspaceWithoutLightsReadsGlFixedFunctionDefaults) {
    // What every legacy shader's author assumed: light 0 white, towards the viewer; lights 1–7
    // black; light-model ambient 0.2; gl_FrontMaterial's defaults.
    write("full.vert", k_full_vert);
    write("defaults.frag", R"(#version 110
bool near(vec4 a, vec4 b) { return all(lessThan(abs(a - b), vec4(1e-6))); }
void main() {
    bool c[12];
    c[0] = near(gl_LightSource[0].diffuse, vec4(1.0)) && near(gl_LightSource[0].specular, vec4(1.0));
    c[1] = near(gl_LightSource[0].position, vec4(0.0, 0.0, 1.0, 0.0));
    c[2] = near(gl_LightSource[0].ambient, vec4(0.0, 0.0, 0.0, 1.0));
    bool black = true;
    for (int i = 1; i < 8; ++i)
        black = black && near(gl_LightSource[i].diffuse, vec4(0.0, 0.0, 0.0, 1.0)) &&
                near(gl_LightSource[i].specular, vec4(0.0, 0.0, 0.0, 1.0)) &&
                near(gl_LightSource[i].position, vec4(0.0, 0.0, 1.0, 0.0));
    c[3] = black;
    c[4] = near(gl_LightModel.ambient, vec4(0.2, 0.2, 0.2, 1.0));
    c[5] = near(gl_FrontMaterial.ambient, vec4(0.2, 0.2, 0.2, 1.0));
    c[6] = near(gl_FrontMaterial.diffuse, vec4(0.8, 0.8, 0.8, 1.0));
    c[7] = near(gl_FrontMaterial.specular, vec4(0.0, 0.0, 0.0, 1.0)) && gl_FrontMaterial.shininess == 0.0;
    c[8] = gl_LightSource[0].spotCutoff == 180.0;
    c[9] = gl_LightSource[3].constantAttenuation == 1.0 && gl_LightSource[3].linearAttenuation == 0.0 &&
           gl_LightSource[3].quadraticAttenuation == 0.0;
    c[10] = near(gl_LightSource[5].spotDirection.xyzz, vec4(0.0, 0.0, -1.0, -1.0));
    c[11] = near(gl_FrontMaterial.emission, vec4(0.0, 0.0, 0.0, 1.0));
    int band = int(gl_FragCoord.x) / 4;
    bool ok = false;
    for (int i = 0; i < 12; ++i) if (i == band) ok = c[i];
    gl_FragColor = ok ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0);
}
)");
    auto renderer = build(scene_manifest("") + "[[technique]]\nname = \"defaults\"\n[[technique.pass]]\nname = \"p\"\n"
                                               "vertex = \"full.vert\"\nfragment = \"defaults.frag\"\n"
                                               "geometry = \"fullscreen\"\ndepth = \"off\"\n",
                          48, 4);
    ASSERT_NE(renderer, nullptr) << report_text();
    auto image = renderer->render_image(0, {0, 0.0, 0.0});
    ASSERT_TRUE(image.ok());
    const char* names[] = {"light 0 diffuse, specular", "light 0 position", "light 0 ambient", "lights 1-7 black",
                           "light model ambient", "material ambient", "material diffuse", "material specular, shininess",
                           "spot cutoff", "attenuation", "spot direction", "material emission"};
    for (int band = 0; band < 12; ++band) EXPECT_TRUE(green(*image, band)) << names[band];
}

TEST_F(Semantics, ALightAtTheEyeOrInsideTheMeshIsAWarningAtItsTable) {
    write("full.vert", k_full_vert);
    write("flat.frag", "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    const std::string technique = "[[technique]]\nname = \"t\"\n[[technique.pass]]\nname = \"p\"\nvertex = \"full.vert\"\n"
                                  "fragment = \"flat.frag\"\ngeometry = \"fullscreen\"\n";
    // The camera's own place, written in world space: the toon shader's black.
    auto renderer = build("[scene.camera]\neye = [0, 0.5, 3]\n[[scene.lights]]\nposition = [0, 0.5, 3]\n" + technique, 4, 4);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(reported(Severity::warning, "workspace.toml:3:1: warning: light 0 sits at the eye")) << report_text();
    // And in eye space, as light 1.
    renderer = build("[[scene.lights]]\ntype = \"directional\"\n[[scene.lights]]\nspace = \"eye\"\nposition = [0, 0, 0]\n" +
                         technique, 4, 4);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(reported(Severity::warning, "light 1 sits at the eye")) << report_text();
    EXPECT_FALSE(reported(Severity::warning, "light 0")) << report_text();
    // Inside the default uv_sphere of radius 1.
    renderer = build("[scene.light]\nposition = [0.2, 0.1, 0]\n" + technique, 4, 4);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(reported(Severity::warning, "light 0 at (0.2, 0.1, 0) (world space) is inside the mesh")) << report_text();
    // A light outside, as the seed workspaces place it, says nothing.
    renderer = build("[scene.light]\nposition = [3, 4, 5]\n" + technique, 4, 4);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_FALSE(reported(Severity::warning, "light 0")) << report_text();
}

}  // namespace tamarin
