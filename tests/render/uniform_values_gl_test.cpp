// Values reach the shader exactly as written: every GLSL uniform type and array shape, integers
// above 2^24 through the integer calls, doubles as doubles, initializers kept where nothing sets
// a value, struct members by name; and the periodic reduction only where it is exact. Each
// probe shader turns one check into one band of pixels: green where the value arrived as written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "headless_gl.h"
#include "render/workspace_renderer.h"
#include "temp_folder.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_band = 4;  // pixels per check

class UniformValues : public testing::HeadlessGl {
protected:
    void write(const std::string& name, const std::string& text) { std::ofstream(m_dir / name) << text; }

    // Builds the workspace from `techniques` (test plugins, the test shader library); the
    // diagnostics of the build are kept in m_report.
    std::unique_ptr<WorkspaceRenderer> build(const std::string& techniques, int width = 128, int height = 8,
                                             FramePrecision precision = FramePrecision::srgb8) {
        write("workspace.toml", "[scene.mesh]\nkind = \"plane\"\n[scene.transform]\nrotate = [90, 0, 0]\n"
                                "[scene.camera]\neye = [0, 0, 2.5]\n" + techniques);
        m_report = {};
        auto workspace = load_workspace(m_dir);
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        if (!workspace) return nullptr;
        PluginRegistry plugins({fs::path(TAMARIN_TEST_PLUGIN_DIR), fs::path(TAMARIN_PLUGIN_DIR)}, nullptr);
        ShaderLibrary library{{fs::path(TAMARIN_SOURCE_DIR) / "tests/data/shaders", builtin_library()}};
        auto plan = plan_workspace(std::move(*workspace), plugins, library, "");
        if (!plan) {
            m_report.add(plan.error());
            return nullptr;
        }
        return WorkspaceRenderer::create(std::move(*plan), width, height, precision, m_report);
    }

    static fs::path builtin_library() { return ShaderLibrary::default_library().dirs.front(); }

    // The checks that came out red (or not drawn), by index.
    static std::vector<int> failing_bands(const Image& image, int count) {
        std::vector<int> failing;
        for (int band = 0; band < count; ++band) {
            const std::size_t p = static_cast<std::size_t>((4 * image.width + band * k_band + 1) * 3);
            if (!(image.pixels[p] < 10 && image.pixels[p + 1] > 245 && image.pixels[p + 2] < 10))
                failing.push_back(band);
        }
        return failing;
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

    testing::TempFolder m_folder{"tamarin_uniforms_"};
    const fs::path& m_dir = m_folder.path();
    Diagnostics m_report;
};

// Every type and shape; the names of the checks, in band order, for the failure message.
const char* const k_checks[] = {
    "bool", "bvec3", "int 1270617403", "ivec2 int32 limits", "uint 4294967295", "uvec3 > 2^24",
    "float, vec3", "double 0.1", "dvec2", "mat2 nested", "mat2x3 flat", "mat3x2 nested", "mat4x3",
    "mat3x4", "mat2x4", "mat4x2", "dmat3", "vec2 Offset[9] nested", "float[4] flat", "int[3] > 2^24",
    "mat2[2] nested", "vec4 initializer kept", "elem[1] alone, others keep initializer",
    "struct l.position, l.power", "lights[1].color, lights[2].power", "bvec2[2]", "double[2]",
    "int initializer kept",
};
constexpr int k_check_count = static_cast<int>(std::size(k_checks));

const char* const k_every_type_shader = R"(#version 450 core
uniform bool b;
uniform bvec3 bv;
uniform int i;
uniform ivec2 iv;
uniform uint u;
uniform uvec3 uv;
uniform float f;
uniform vec3 v3;
uniform double d;
uniform dvec2 dv;
uniform mat2 m2;
uniform mat2x3 m23;
uniform mat3x2 m32;
uniform mat4x3 m43;
uniform mat3x4 m34;
uniform mat2x4 m24;
uniform mat4x2 m42;
uniform dmat3 dm3;
uniform vec2 Offset[9];
uniform float flat_arr[4];
uniform int iarr[3];
uniform mat2 marr[2];
uniform vec4 kept = vec4(0.25, 0.5, 0.75, 1.0);
uniform float elem[3] = float[3](1.0, 2.0, 3.0);
struct Light { vec3 color; float power; vec3 position; };
uniform Light l;
uniform Light lights[3];
uniform bvec2 barr[2];
uniform double da[2];
uniform int kept_int = 7;
out vec4 frag_color;
void main() {
    bool offsets = true;
    for (int k = 0; k < 9; ++k) offsets = offsets && Offset[k] == vec2(float(k % 3 - 1), float(k / 3 - 1));
    bool c[28] = bool[28](
        b,
        bv == bvec3(true, false, true),
        i == 1270617403,
        iv == ivec2(-2147483647 - 1, 2147483647),
        u == 4294967295u,
        uv == uvec3(16777217u, 3000000000u, 0u),
        f == 0.5 && v3 == vec3(1.0, -2.0, 0.125),
        d == 0.1lf,
        dv == dvec2(0.2lf, 16777217.5lf),
        m2 == mat2(1.0, 2.0, 3.0, 4.0),
        m23 == mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0),
        m32 == mat3x2(1.0, 2.0, 3.0, 4.0, 5.0, 6.0),
        m43 == mat4x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0),
        m34 == mat3x4(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0),
        m24 == mat2x4(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0),
        m42 == mat4x2(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0),
        dm3 == dmat3(0.1lf, 1.0lf, 2.0lf, 3.0lf, 4.0lf, 5.0lf, 6.0lf, 7.0lf, 8.0lf),
        offsets,
        flat_arr[0] == 1.0 && flat_arr[1] == 2.0 && flat_arr[2] == 3.0 && flat_arr[3] == 4.0,
        iarr[0] == 16777217 && iarr[1] == -16777217 && iarr[2] == 2000000001,
        marr[0] == mat2(1.0) && marr[1] == mat2(2.0),
        kept == vec4(0.25, 0.5, 0.75, 1.0),
        elem[0] == 1.0 && elem[1] == 5.0 && elem[2] == 3.0,
        l.position == vec3(1.0, 2.0, 3.0) && l.power == 4.0,
        lights[0].color == vec3(1.0, 0.0, 0.0) && lights[1].color == vec3(0.0, 1.0, 0.0) &&
            lights[2].color == vec3(0.0, 0.0, 1.0) && lights[2].power == 8.0 && lights[0].power == 2.0,
        barr[0] == bvec2(true, false) && barr[1] == bvec2(false, true),
        da[0] == 0.1lf && da[1] == 0.3lf,
        kept_int == 7);
    int band = int(gl_FragCoord.x) / 4;
    frag_color = band < 28 ? (c[band] ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0)) : vec4(0.0, 0.0, 1.0, 1.0);
}
)";

const char* const k_every_type_values = R"([[technique]]
plugin = "uniform_probe"
fragment = "probe.frag"
[technique.uniforms]
b = true
bv = [true, false, true]
i = 1270617403
iv = [-2147483648, 2147483647]
u = 4294967295
uv = [16777217, 3000000000, 0]
f = 0.5
v3 = [1.0, -2.0, 0.125]
d = 0.1
dv = [0.2, 16777217.5]
m2 = [[1, 2], [3, 4]]
m23 = [1, 2, 3, 4, 5, 6]
m32 = [[1, 2], [3, 4], [5, 6]]
m43 = [[1, 2, 3], [4, 5, 6], [7, 8, 9], [10, 11, 12]]
m34 = [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12]]
m24 = [[1, 2, 3, 4], [5, 6, 7, 8]]
m42 = [[1, 2], [3, 4], [5, 6], [7, 8]]
dm3 = [[0.1, 1, 2], [3, 4, 5], [6, 7, 8]]
Offset = [[-1, -1], [0, -1], [1, -1], [-1, 0], [0, 0], [1, 0], [-1, 1], [0, 1], [1, 1]]
flat_arr = [1, 2, 3, 4]
iarr = [16777217, -16777217, 2000000001]
marr = [[[1, 0], [0, 1]], [[2, 0], [0, 2]]]
"elem[1]" = 5
l = { position = [1, 2, 3], power = 4 }
lights = [{ color = [1, 0, 0], power = 2 }, { color = [0, 1, 0], power = 4 }, { color = [0, 0, 1], power = 8 }]
barr = [[true, false], [false, true]]
da = [0.1, 0.3]
)";

TEST_F(UniformValues, EveryTypeAndArrayShapeArrivesExactlyAsWritten) {
    write("probe.frag", k_every_type_shader);
    auto renderer = build(k_every_type_values);
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_FALSE(reported(Severity::error, "")) << report_text();
    auto image = renderer->render_image(0, {0, 0.0, 0.0});
    ASSERT_TRUE(image.ok());
    std::string failed;
    for (int band : failing_bands(*image, k_check_count)) failed += std::string(" [") + k_checks[band] + "]";
    EXPECT_EQ(failed, "") << "checks that did not get their value:" << failed;
    // The warning for a value nobody gives says what the shader sees instead.
    EXPECT_TRUE(reported(Severity::warning, "'kept' has no source")) << report_text();
    EXPECT_TRUE(reported(Severity::warning, "keeps its initializer")) << report_text();
}

TEST_F(UniformValues, PluginDefaultsAndUpdateReachTheShaderExactly) {
    // The plugin's exact double default 1270617403, array defaults, and an update() that sets
    // a uvec2 of 4000000001 through set_doubles.
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\n");
    ASSERT_NE(renderer, nullptr) << report_text();
    auto image = renderer->render_image(0, {0, 0.0, 0.0});
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(failing_bands(*image, 5), std::vector<int>{}) << "bands: int default, float[3] default, vec2[3] default, "
                                                               "update() uvec2, (always green)";
}

TEST_F(UniformValues, AWorkspaceArrayOfTheWrongLengthNamesTheArrayAndTheShader) {
    write("probe.frag", "#version 450 core\nuniform vec2 Offset[9];\nout vec4 c;\n"
                        "void main() { vec2 s = vec2(0.0); for (int k = 0; k < 9; ++k) s += Offset[k]; c = vec4(s, 0.0, 1.0); }\n");
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\nfragment = \"probe.frag\"\n"
                          "[technique.uniforms]\nOffset = [[-1, -1], [0, -1], [1, -1]]\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:11:1: error: uniform 'Offset' is a vec2[9] in "))
        << report_text();
    EXPECT_TRUE(reported(Severity::error, "probe.frag; expected 18 numbers (9 elements of 2")) << report_text();
    EXPECT_TRUE(reported(Severity::error, "got 6")) << report_text();
}

TEST_F(UniformValues, AFractionForAnIntegerUniformIsAnError) {
    write("probe.frag", "#version 450 core\nuniform int count;\nout vec4 c;\nvoid main() { c = vec4(float(count)); }\n");
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\nfragment = \"probe.frag\"\n"
                          "[technique.uniforms]\ncount = 2.5\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "uniform 'count' is a int in ")) << report_text();
    EXPECT_TRUE(reported(Severity::error, "expected integers in [-2147483648, 2147483647], got 2.5")) << report_text();
}

TEST_F(UniformValues, AValueForAnUndeclaredNameSuggestsTheNearestActiveUniform) {
    write("probe.frag", "#version 450 core\nuniform vec2 Offset[9];\nuniform float u_gain;\nout vec4 c;\n"
                        "void main() { c = vec4(Offset[3], u_gain, 1.0); }\n");
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\nfragment = \"probe.frag\"\n"
                          "[technique.uniforms]\nOfset = [1, 2]\nu_gain = 1\n[technique.semantics]\nu_tiem = \"time\"\n");
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_TRUE(reported(Severity::warning, "workspace.toml:11:1: warning: uniform 'Ofset' is not active in any pass; "
                                            "did you mean 'Offset'?"))
        << report_text();
    // A semantic bound to a name no pass uses: a warning at its line in the manifest.
    EXPECT_TRUE(reported(Severity::warning, "workspace.toml:14:1: warning: semantic 'time' is bound to uniform "
                                            "'u_tiem', which is not active in any pass"))
        << report_text();
}

// The basic_texture checker (32 cells, nearest) shifted by (offset, 0) under `wrap`.
std::string offset_technique(const std::string& name, const std::string& wrap, const std::string& offset) {
    return "[[technique]]\nplugin = \"basic_texture\"\nname = \"" + name +
           "\"\n[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 32, filter = \"nearest\", "
           "wrap = \"" + wrap + "\" }\n[technique.uniforms]\nu_texcoord_offset = [" + offset + ", 0]\n";
}

std::uint64_t differing_pixels(const Image& a, const Image& b) {
    auto c = compare_images(a, b, 1.5 / 255.0);
    return c.ok() ? c->failing_pixels : ~0ull;
}

TEST_F(UniformValues, TextureOffsetsAreReducedOnlyWhereTheWrapRepeats) {
    // Repeat: 1.6 is 0.6. Mirror repeats every 2: 2.6 is 0.6 but 1.6 is the mirror image.
    // Clamp never repeats: 1.6 shows the clamped edge, unlike 0.6.
    auto renderer = build(offset_technique("repeat_06", "repeat", "0.6") + offset_technique("repeat_16", "repeat", "1.6") +
                          offset_technique("mirror_06", "mirror", "0.6") + offset_technique("mirror_16", "mirror", "1.6") +
                          offset_technique("mirror_26", "mirror", "2.6") + offset_technique("clamp_06", "clamp", "0.6") +
                          offset_technique("clamp_16", "clamp", "1.6"),
                          64, 64);
    ASSERT_NE(renderer, nullptr) << report_text();
    std::vector<Image> images;
    for (std::size_t i = 0; i < 7; ++i) {
        auto image = renderer->render_image(i, {0, 0.0, 0.0});
        ASSERT_TRUE(image.ok());
        images.push_back(std::move(*image));
    }
    const auto clamp_diff = differing_pixels(images[5], images[6]);
    std::printf("offset 1.6 against 0.6: repeat %llu, mirror %llu, clamp %llu differing pixels; mirror 2.6: %llu\n",
                static_cast<unsigned long long>(differing_pixels(images[0], images[1])),
                static_cast<unsigned long long>(differing_pixels(images[2], images[3])),
                static_cast<unsigned long long>(clamp_diff),
                static_cast<unsigned long long>(differing_pixels(images[2], images[4])));
    EXPECT_EQ(differing_pixels(images[0], images[1]), 0u);
    EXPECT_EQ(differing_pixels(images[2], images[4]), 0u);
    EXPECT_GT(differing_pixels(images[2], images[3]), 200u);
    EXPECT_GT(clamp_diff, 200u);
}

// The angle u_time reaches the shader as, read back from a float frame: (sin, cos) in (r, g).
double rendered_angle(WorkspaceRenderer& renderer, std::size_t technique, double time) {
    auto image = renderer.render_image(technique, {0, time, 0.0});
    EXPECT_TRUE(image.ok());
    if (!image) return 0.0;
    float rgb[3];
    std::memcpy(rgb, image->pixels.data() + (4 * image->width + 2) * 12, sizeof rgb);
    return std::atan2(static_cast<double>(rgb[0]), static_cast<double>(rgb[1]));
}

double angle_error(double measured, double exact) {
    const double two_pi = 2.0 * 3.14159265358979323846;
    double e = std::fmod(std::abs(measured - exact), two_pi);
    return std::min(e, two_pi - e);
}

TEST_F(UniformValues, LargeTimesKeepTheirPhaseThroughTheDoublePeriod) {
    // t = 1e5 + 0.0039 s: a float holds 1e5 only to 1/128 s, so the raw time arrives 0.0039
    // rad off. The plugin's u_time has a period of 2π in double: reduced first, it arrives
    // within a float's rounding of the exact phase.
    write("phase.frag", "#version 450 core\nuniform float u_time;\nout vec4 c;\n"
                        "void main() { c = vec4(sin(u_time), cos(u_time), 0.0, 1.0); }\n");
    write("raw.frag", "#version 450 core\nuniform float u_raw_time;\nout vec4 c;\n"
                      "void main() { c = vec4(sin(u_raw_time), cos(u_raw_time), 0.0, 1.0); }\n");
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\nname = \"reduced\"\nfragment = \"phase.frag\"\n"
                          "[[technique]]\nplugin = \"uniform_probe\"\nname = \"raw\"\nfragment = \"raw.frag\"\n"
                          "[technique.semantics]\nu_raw_time = \"time\"\n",
                          16, 8, FramePrecision::float32);
    ASSERT_NE(renderer, nullptr) << report_text();
    const double two_pi = 2.0 * 3.14159265358979323846;
    const double t = 1e5 + 0.0039;
    const double exact = std::fmod(t, two_pi);
    const double reduced = angle_error(rendered_angle(*renderer, 0, t), exact);
    const double raw = angle_error(rendered_angle(*renderer, 1, t), exact);
    // What the float period (6.2831855f) alone would give: 15915 periods, each 1.7e-7 too long.
    const double float_period = angle_error(std::fmod(t, static_cast<double>(6.2831855f)), exact);
    std::printf("phase error at t = 1e5 + 0.0039 s: %.3g rad reduced by the double period, %.3g rad raw float "
                "time, %.3g rad had the period been the float 2π\n", reduced, raw, float_period);
    EXPECT_LT(reduced, 1e-5);
    EXPECT_GT(raw, 1e-3);
}

}  // namespace
}  // namespace tamarin

namespace tamarin {
namespace {

// [SECTION] Shaders as GLSL allows them: several files per stage, any desktop #version assumed,
// sampler arrays, and messages that name the stage's file.

const char* const k_green_if = "  c = ok ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0);\n";

bool all_green(const Image& image) {
    for (std::size_t p = 0; p < image.pixels.size(); p += 3)
        if (!(image.pixels[p] < 10 && image.pixels[p + 1] > 245)) return false;
    return true;
}

TEST_F(UniformValues, SeveralFilesOfOneStageAreLinkedIntoOneProgram) {
    write("common.frag", "#version 450 core\nuniform uint u_large;\nbool big_is_right() { return u_large == 3000000000u; }\n");
    write("main.frag", std::string("#version 450 core\nbool big_is_right();\nout vec4 c;\nvoid main() {\n  bool ok = big_is_right();\n") +
                           k_green_if + "}\n");
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\nfragment = [\"common.frag\", \"main.frag\"]\n"
                          "[technique.uniforms]\nu_large = 3000000000\n");
    ASSERT_NE(renderer, nullptr) << report_text();
    auto image = renderer->render_image(0, {0, 0.0, 0.0});
    ASSERT_TRUE(image.ok());
    EXPECT_TRUE(all_green(*image));
}

TEST_F(UniformValues, AssumeVersionCoversEveryDesktopVersionAndItsProfile) {
    // Without a #version line: uint needs 1.30, double 4.00; gl_FragColor needs compatibility.
    write("uint.frag", std::string("uniform uint u;\nout vec4 c;\nvoid main() {\n  bool ok = u == 3000000000u;\n") + k_green_if + "}\n");
    write("double.frag", std::string("uniform double d;\nout vec4 c;\nvoid main() {\n  bool ok = d == 0.1lf;\n") + k_green_if + "}\n");
    write("legacy.frag", "uniform uint u;\nvoid main() { gl_FragColor = u == 3000000000u ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0); }\n");
    const auto technique = [](const std::string& name, const std::string& file, const std::string& version,
                              const std::string& value) {
        return "[[technique]]\nplugin = \"uniform_probe\"\nname = \"" + name + "\"\nfragment = \"" + file +
               "\"\nassume_version = " + version + "\n[technique.uniforms]\n" + value + "\n";
    };
    auto renderer = build(technique("v130", "uint.frag", "130", "u = 3000000000") +
                          technique("v330", "uint.frag", "330", "u = 3000000000") +
                          technique("v400", "double.frag", "400", "d = 0.1") +
                          technique("v450_core", "double.frag", "\"450 core\"", "d = 0.1") +
                          technique("v150_compatibility", "legacy.frag", "\"150 compatibility\"", "u = 3000000000"));
    ASSERT_NE(renderer, nullptr) << report_text();
    for (std::size_t i = 0; i < renderer->technique_count(); ++i) {
        auto image = renderer->render_image(i, {0, 0.0, 0.0});
        ASSERT_TRUE(image.ok());
        EXPECT_TRUE(all_green(*image)) << renderer->technique(i).name();
    }
    EXPECT_FALSE(renderer->technique(1).plan().needs_compatibility());  // 330: core
    EXPECT_TRUE(renderer->technique(0).plan().needs_compatibility());   // 130: before profiles
    EXPECT_TRUE(renderer->technique(4).plan().needs_compatibility());   // "150 compatibility"

    // 1.20 has no uint: the version assumed is the one the text is compiled as.
    auto old = build(technique("v120", "uint.frag", "120", "u = 3000000000"));
    EXPECT_EQ(old, nullptr);
    EXPECT_TRUE(reported(Severity::error, "uint.frag:1:")) << report_text();
}

TEST_F(UniformValues, AnUnknownAssumedVersionIsAnErrorListingTheVersions) {
    write("workspace.toml", "[[technique]]\nplugin = \"uniform_probe\"\nassume_version = 135\n");
    auto workspace = load_workspace(m_dir);
    ASSERT_FALSE(workspace.ok());
    EXPECT_NE(format_diagnostic(workspace.error()).find("workspace.toml:3:18: error: 'assume_version' must be a desktop "
                                                        "GLSL version (110, 120, 130, 140, 150, 330, 400 … 460)"),
              std::string::npos)
        << format_diagnostic(workspace.error());
    write("workspace.toml", "[[technique]]\nplugin = \"uniform_probe\"\nassume_version = \"120 compatibility\"\n");
    auto profiled = load_workspace(m_dir);
    ASSERT_FALSE(profiled.ok());
    EXPECT_NE(format_diagnostic(profiled.error()).find("GLSL 120 has no profiles (they start at 150)"), std::string::npos)
        << format_diagnostic(profiled.error());
}

TEST_F(UniformValues, AnErrorAboutAVertexUniformNamesTheVertexShader) {
    write("shift.vert", "#version 450 core\nin vec3 a_position;\nuniform vec3 u_shift;\n"
                        "void main() { gl_Position = vec4(a_position.xy + u_shift.xy, 0.0, 1.0); }\n");
    write("plain.frag", "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\nvertex = \"shift.vert\"\nfragment = \"plain.frag\"\n"
                          "[technique.uniforms]\nu_shift = [1, 2]\n");
    EXPECT_EQ(renderer, nullptr);
    EXPECT_TRUE(reported(Severity::error, "uniform 'u_shift' is a vec3 in " + (m_dir / "shift.vert").string()))
        << report_text();
}

TEST_F(UniformValues, EachElementOfASamplerArrayIsBoundByItsName) {
    // The left half reads texs[0], the right half texs[1]; each must show what a plain sampler
    // bound to the same image shows.
    write("two.frag", "#version 450 core\nuniform sampler2D texs[2];\nout vec4 c;\n"
                      "void main() { int k = gl_FragCoord.x < 64.0 ? 0 : 1;\n"
                      "  c = vec4(texture(texs[k], vec2(0.3, 0.7)).rgb, 1.0); }\n");
    write("one.frag", "#version 450 core\nuniform sampler2D one;\nout vec4 c;\n"
                      "void main() { c = vec4(texture(one, vec2(0.3, 0.7)).rgb, 1.0); }\n");
    auto renderer = build("[[technique]]\nplugin = \"uniform_probe\"\nname = \"array\"\nfragment = \"two.frag\"\n"
                          "[technique.textures]\n\"texs[0]\" = { generate = \"checker\" }\n\"texs[1]\" = { generate = \"gradient\" }\n"
                          "[[technique]]\nplugin = \"uniform_probe\"\nname = \"checker\"\nfragment = \"one.frag\"\n"
                          "[technique.textures]\none = { generate = \"checker\" }\n"
                          "[[technique]]\nplugin = \"uniform_probe\"\nname = \"gradient\"\nfragment = \"one.frag\"\n"
                          "[technique.textures]\none = { generate = \"gradient\" }\n");
    ASSERT_NE(renderer, nullptr) << report_text();
    EXPECT_FALSE(reported(Severity::warning, "has no texture")) << report_text();
    std::vector<Image> images;
    for (std::size_t i = 0; i < 3; ++i) {
        auto image = renderer->render_image(i, {0, 0.0, 0.0});
        ASSERT_TRUE(image.ok());
        images.push_back(std::move(*image));
    }
    const auto pixel = [](const Image& image, int x) {
        const std::size_t p = static_cast<std::size_t>((4 * image.width + x) * 3);
        return std::array<int, 3>{image.pixels[p], image.pixels[p + 1], image.pixels[p + 2]};
    };
    ASSERT_NE(pixel(images[1], 10), pixel(images[2], 10)) << "the two images must differ at the probe point";
    EXPECT_EQ(pixel(images[0], 10), pixel(images[1], 10)) << "texs[0] should read the checker";
    EXPECT_EQ(pixel(images[0], 100), pixel(images[2], 100)) << "texs[1] should read the gradient";
}

}  // namespace
}  // namespace tamarin
