// The round trip a user makes: `tamarin import` a project, then `tamarin replay` the folder as it
// was written, no edits. Every OpenGL effect of the RenderMonkey samples and of MeshLab's 19
// Shader Designer projects must build (its programs link) and render; the samples' frames are
// compared with committed goldens (1.5/255 per channel, the tolerance of every golden here:
// one-step rounding differences of other llvmpipe builds, nothing more).
#include "../replay/run_tamarin.h"

#include "image/image.h"
#include "model_files.h"

namespace tamarin::testing {
namespace {

const fs::path k_source_dir = TAMARIN_SOURCE_DIR;
const fs::path k_render_monkey = k_source_dir.parent_path() / "shared/samples/rendermonkey";

fs::path shader_designer_samples() {
    if (const char* folder = std::getenv("TAMARIN_MESHLAB_SHADERS")) return folder;
    return fs::path(TAMARIN_SAMPLES_DIR) / "meshlab/usr/share/meshlab/shaders";
}

class ImportReplay : public ScratchFolder, public ::testing::WithParamInterface<std::string> {
protected:
    RunResult import_and_replay(const fs::path& project, const std::string& extra = "") {
        const auto imported = run_tamarin("import " + quoted(project) + " --out " + quoted(m_dir / "ws"));
        EXPECT_EQ(imported.exit_code, 0) << imported.output;
        return run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "out") + " --size 96x96 " + extra);
    }
};

TEST_P(ImportReplay, EachRenderMonkeySampleImportsAndReplaysToItsGoldenWithoutEdits) {
    const fs::path project = k_render_monkey / (GetParam() + ".rfx");
    if (!fs::exists(project)) GTEST_SKIP() << "no ../shared/samples/rendermonkey beside this checkout";
    const auto r = import_and_replay(project, "--compare " + quoted(k_source_dir / "tests/golden/import" / GetParam()));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("error:"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("MISMATCH"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Samples, ImportReplay,
                         ::testing::Values("RenderToTexture", "Plastic", "cubeenvmap", "NormalMapping", "hatching"));

using ImportReplayAll = ScratchFolder;

// slicingplane.frag is not GLSL: it tests ints as conditions (`if (useXslice)`), adds an int
// to a float and assigns to a varying in the fragment shader, which NVIDIA's compiler of the
// time let through and Mesa's (rightly) refuses. Its workspace imports; its replay must show the
// compiler's errors at the lines of the copied shader, so the user can fix them there.
TEST_F(ImportReplayAll, EveryShaderDesignerProjectMeshLabShipsImportsAndItsProgramLinks) {
    const auto folder = shader_designer_samples();
    if (!fs::is_directory(folder)) GTEST_SKIP() << "MeshLab's Shader Designer projects are not unpacked in " << folder;
    int linked = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().extension() != ".gdp") continue;
        const fs::path ws = m_dir / entry.path().stem();
        const auto imported = run_tamarin("import " + quoted(entry.path()) + " --out " + quoted(ws));
        ASSERT_EQ(imported.exit_code, 0) << entry.path() << "\n" << imported.output;
        const auto r = run_tamarin("replay " + quoted(ws) + " --out " + quoted(m_dir / "out") + " --size 64x64");
        if (entry.path().stem() == "slicingplane") {
            EXPECT_EQ(r.exit_code, 2) << r.output;
            EXPECT_NE(r.output.find("slicingplane/slicingplane.frag:47:5: error: if-statement condition must be scalar boolean"),
                      std::string::npos) << r.output;
            continue;
        }
        EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
        EXPECT_EQ(r.output.find("error:"), std::string::npos) << entry.path() << "\n" << r.output;
        ++linked;
    }
    EXPECT_EQ(linked, 18);
}

TEST_F(ImportReplayAll, RenderToTexturesFinalPassShowsWhatItsFirstPassDrewIntoTheTarget) {
    const fs::path project = k_render_monkey / "RenderToTexture.rfx";
    if (!fs::exists(project)) GTEST_SKIP() << "no ../shared/samples/rendermonkey beside this checkout";
    const auto imported = run_tamarin("import " + quoted(project) + " --out " + quoted(m_dir / "ws"));
    ASSERT_EQ(imported.exit_code, 0) << imported.output;
    const auto r = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "out") + " --size 96x96");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto frame = load_image(m_dir / "out/Render_To_Texture/frame_0000.png");
    ASSERT_TRUE(frame.ok()) << r.output;
    // The first pass clears its target to RenderMonkey's green (0x2D7831) and draws the teapot's
    // stand-in over it; the second pass samples that target on the same mesh. So green must
    // reach the frame: no pixel of it comes from anywhere else.
    int greenish = 0;
    for (std::size_t i = 0; i + 3 < frame->pixels.size(); i += frame->bytes_per_pixel()) {
        int red = frame->pixels[i], green = frame->pixels[i + 1], blue = frame->pixels[i + 2];
        if (green > red + 20 && green > blue + 20) ++greenish;
    }
    EXPECT_GT(greenish, 50) << "the render target's content does not reach the final pass";
}

TEST_F(ImportReplayAll, AShaderDesignerBackgroundImageIsDrawnBehindTheModelTheRightWayUp) {
    // Top half red, bottom half blue; the model (a sphere, framed) covers the middle only.
    Image picture = make_image(32, 32, 3, PixelType::u8, ColorEncoding::srgb);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            std::uint8_t* p = &picture.pixels[(static_cast<std::size_t>(y) * 32 + x) * 3];
            p[0] = y < 16 ? 255 : 0;
            p[2] = y < 16 ? 0 : 255;
        }
    fs::create_directories(m_dir / "sd/Art");
    ASSERT_TRUE(save_image(picture, m_dir / "sd/Art/sky.png").ok());
    write("sd/plain.vert", "void main() { gl_Position = ftransform(); }\n");
    write("sd/plain.frag", "void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }\n");
    write("sd/back.gdp", R"(<GLSLang>
  <VPCount numero="1"><Filenames><Filename0 VertexProgram="plain.vert" /></Filenames></VPCount>
  <FPCount numero="1"><Filenames><Filename0 FragmentProgram="plain.frag" /></Filenames></FPCount>
  <FragmentProcessor DepthTest="True" DepthFunc="513" ClearColorR="1" ClearColorG="1" ClearColorB="1" ClearColorA="1" />
  <BackGround><BackGroundMode Mode="1" BackGround=".\Art\sky.png" /></BackGround>
</GLSLang>
)");
    const auto imported = run_tamarin("import " + quoted(m_dir / "sd/back.gdp") + " --out " + quoted(m_dir / "ws"));
    ASSERT_EQ(imported.exit_code, 0) << imported.output;
    EXPECT_EQ(imported.output.find(": warning:"), std::string::npos) << imported.output;
    const auto r = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "out") + " --size 64x64");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto frame = load_image(m_dir / "out/back/frame_0000.png");
    ASSERT_TRUE(frame.ok()) << r.output;
    auto pixel = [&](int x, int y) { return &frame->pixels[(static_cast<std::size_t>(y) * 64 + x) * frame->bytes_per_pixel()]; };
    EXPECT_GT(pixel(1, 1)[0], 200);    // top-left: the image's red top, not the white clear colour
    EXPECT_LT(pixel(1, 1)[1], 60);
    EXPECT_GT(pixel(1, 62)[2], 200);   // bottom-left: its blue bottom
    EXPECT_LT(pixel(1, 62)[0], 60);
    EXPECT_GT(pixel(32, 32)[1], 200);  // the model over it, drawn by the project's own shader
}

// A RenderMonkey project for the pixel tests below: one effect, one pass drawing `model` with
// the given shaders and RmRenderStateBlock, workspace-level entries first.
std::string render_monkey_project(const std::string& workspace_entries, const std::string& fragment,
                                  const std::string& states = "") {
    return R"(<?xml version="1.0" encoding="UTF-8"?>
<RENDER_MONKEY>
<RmEffectWorkspace NAME="W" XML_VERSION="RenderMonkey 1.81">
)" + workspace_entries + R"(<RmModelData NAME="Quad" FILE_NAME="..\Models\ScreenAlignedQuad.3ds" ORIENTATION="0"/>
<RmOpenGLEffect NAME="Post">
<RmGLPass NAME="P" PASS_INDEX="0" ENABLED="TRUE">
<RmModelReference NAME="Quad"/>
<RmRenderTarget NAME="frame" RENDER_TO_SCREEN="TRUE" COLOR_CLEAR="TRUE" DEPTH_CLEAR="TRUE" CLEAR_COLOR_VALUE="-16777216" DEPTH_CLEAR_VALUE="1.0"/>
)" + states + R"(<RmGLShader NAME="V" PIXEL_SHADER="FALSE"><RmShaderCode><![CDATA[attribute vec4 rm_Vertex;
void main() { gl_Position = vec4(rm_Vertex.xy, 0.0, 1.0); }]]></RmShaderCode></RmGLShader>
<RmGLShader NAME="F" PIXEL_SHADER="TRUE"><RmShaderCode><![CDATA[)" + fragment + R"(]]></RmShaderCode></RmGLShader>
</RmGLPass>
</RmOpenGLEffect>
</RmEffectWorkspace>
</RENDER_MONKEY>
)";
}

// The square x, y in [-half, half] at z = 0, as RenderMonkey's ScreenAlignedQuad.3ds stores it.
void write_quad_3ds(const fs::path& file, float half) {
    Mesh quad;
    for (auto [x, y] : {std::pair{-half, -half}, {half, -half}, {half, half}, {-half, half}}) {
        Vertex v;
        v.position = {x, y, 0.f};
        quad.vertices.push_back(v);
    }
    quad.indices = {0, 1, 2, 0, 2, 3};
    fs::create_directories(file.parent_path());
    write_3ds(file, quad);
}

class ImportReplayPixels : public ScratchFolder {
protected:
    // Imports proj/post.rfx (with `import_flags`) and replays it at 64×64: its frame, empty if
    // either failed (said as a test failure). The import's output is kept in m_import.
    Image import_and_render(const std::string& import_flags = "") {
        m_import = run_tamarin("import " + quoted(m_dir / "proj/post.rfx") + " --out " + quoted(m_dir / "ws") + import_flags);
        EXPECT_EQ(m_import.exit_code, 0) << m_import.output;
        const auto r = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "out") + " --size 64x64");
        EXPECT_EQ(r.exit_code, 0) << r.output;
        auto frame = load_image(m_dir / "out/Post/frame_0000.png");
        EXPECT_TRUE(frame.ok()) << r.output;
        return frame.ok() ? std::move(frame).value() : Image{};
    }
    RunResult m_import;
};

// Three of the issue's causes at once, each enough to spoil the picture: the quad is found only
// under --media (the project names "..\Models\…" from another layout), it covers the frame
// only if drawn Y-up as stored, and its colour is a workspace-level RmDynamicVariable.
TEST_F(ImportReplayPixels, AScreenAlignedQuadFromMediaCoversTheFrameInAWorkspaceDynamicVariablesColour) {
    write_quad_3ds(m_dir / "Media/Models/ScreenAlignedQuad.3ds", 1.0f);
    write("proj/post.rfx", render_monkey_project(
                               R"(<RmDynamicVariable NAME="tint" VARIABLE_SEMANTIC="" VARIABLE_TYPE="FLOAT" ROWS="1" COLUMNS="4"><RmDynamicVariableValueContainer>
<RmDynamicVariableValue ROW_INDEX="0" COLUMN_INDEX="0" VALUE="0.0"/><RmDynamicVariableValue ROW_INDEX="0" COLUMN_INDEX="1" VALUE="1.0"/>
<RmDynamicVariableValue ROW_INDEX="0" COLUMN_INDEX="2" VALUE="0.0"/><RmDynamicVariableValue ROW_INDEX="0" COLUMN_INDEX="3" VALUE="1.0"/>
</RmDynamicVariableValueContainer></RmDynamicVariable>
)",
                               "uniform vec4 tint;\nvoid main() { gl_FragColor = tint; }"));
    const Image frame = import_and_render(" --media " + quoted(m_dir / "Media"));
    EXPECT_EQ(m_import.output.find("warning:"), std::string::npos) << m_import.output;
    int green = 0;
    for (std::size_t i = 0; i + 2 < frame.pixels.size(); i += frame.bytes_per_pixel())
        if (frame.pixels[i] < 10 && frame.pixels[i + 1] > 245 && frame.pixels[i + 2] < 10) ++green;
    EXPECT_EQ(green, 64 * 64) << "the quad does not cover the frame in the variable's green";
}

// An outline pass as RenderMonkey stores it: GL_PolyFrontMode and GL_PolyBackMode (states 28
// and 29) = 2, line; GL_LineWidth (26) = 3.0 as IEEE bits. The quad's edges are drawn, its
// middle is not.
TEST_F(ImportReplayPixels, RenderMonkeysPolygonModeStateNumbersDrawTheQuadsOutlineOnly) {
    write_quad_3ds(m_dir / "Models/ScreenAlignedQuad.3ds", 0.5f);
    write("proj/post.rfx", render_monkey_project("", "void main() { gl_FragColor = vec4(1.0); }",
                                                 R"(<RmRenderStateBlock NAME="S">
<RmState NAME="GL_PolyFrontMode" STATE="28" VALUE="2" USAGE="0"/>
<RmState NAME="GL_PolyBackMode" STATE="29" VALUE="2" USAGE="0"/>
<RmState NAME="GL_LineWidth" STATE="26" VALUE="1077936128" USAGE="0"/>
</RmRenderStateBlock>
)"));
    // The media one folder up is read only when named (--media): the import reads no folder
    // beside the project's of its own accord.
    const Image frame = import_and_render(" --media " + quoted(m_dir));
    ASSERT_FALSE(frame.pixels.empty());
    EXPECT_EQ(m_import.output.find("warning:"), std::string::npos) << m_import.output;
    auto white = [&](int x, int y) { return frame.pixels[(static_cast<std::size_t>(y) * 64 + x) * frame.bytes_per_pixel()] > 200; };
    EXPECT_FALSE(white(32, 32)) << "the quad's middle is filled: the polygon mode was not applied";
    EXPECT_FALSE(white(2, 2));  // outside the quad
    // The left and right edges (x = ±0.5: pixel columns 16 and 48) are lines 3 pixels wide.
    int edge = 0;
    for (int y = 20; y < 44; ++y) edge += (white(15, y) || white(16, y)) + (white(47, y) || white(48, y));
    EXPECT_EQ(edge, 48);
}

// RenderMonkey's drivers took "2 * 0.5" (an int times a float) in a shader without #version;
// strict GLSL 1.10, Mesa's, refuses it. The import compiles such an effect as 1.20 and says so.
TEST_F(ImportReplayPixels, AShaderWithIntTimesFloatBuildsAsRenderMonkeysDriversBuiltIt) {
    write_quad_3ds(m_dir / "Models/ScreenAlignedQuad.3ds", 1.0f);
    write("proj/post.rfx", render_monkey_project("", "void main() { gl_FragColor = vec4(0.0, 2 * 0.5, 0.0, 1.0); }"));
    const Image frame = import_and_render(" --media " + quoted(m_dir));
    EXPECT_NE(m_import.output.find("note: an int literal meets arithmetic here"), std::string::npos) << m_import.output;
    ASSERT_FALSE(frame.pixels.empty());
    EXPECT_GT(frame.pixels[1], 245);  // green: the program built and drew
}

}  // namespace
}  // namespace tamarin::testing
