// Reading RenderMonkey and Shader Designer projects: what a real project holds arrives in the
// EffectProject, names resolve in RenderMonkey's scope order, and files that are not projects
// get one error at the right line. The sample projects (../shared/samples/rendermonkey, and
// MeshLab's .gdp files that test.sh unpacks from Debian's meshlab package) are read where
// present; the rest are written here.
#include <gtest/gtest.h>

#include <cstdlib>

#include "import/project_readers.h"
#include "temp_folder.h"

namespace fs = std::filesystem;
using namespace tamarin;
using namespace tamarin::import;
using tamarin::testing::TempFolder;

namespace {

fs::path render_monkey_samples() { return fs::path(TAMARIN_SOURCE_DIR).parent_path() / "shared/samples/rendermonkey"; }

fs::path shader_designer_samples() {
    if (const char* folder = std::getenv("TAMARIN_MESHLAB_SHADERS")) return folder;
    return fs::path(TAMARIN_SAMPLES_DIR) / "meshlab/usr/share/meshlab/shaders";
}

EffectProject read_sample(const std::string& name) {
    auto project = read_render_monkey_project(render_monkey_samples() / name);
    EXPECT_TRUE(project.ok()) << (project.ok() ? "" : format_diagnostic(project.error()));
    return project.ok() ? std::move(project).value() : EffectProject{};
}

#define SKIP_WITHOUT_RENDER_MONKEY_SAMPLES()                                                             \
    if (!fs::exists(render_monkey_samples() / "RenderToTexture.rfx"))                                    \
    GTEST_SKIP() << "the RenderMonkey samples (../shared/samples/rendermonkey) are not beside this checkout"

const Variable& variable_named(const Effect& effect, const std::string& name) {
    static const Variable none;
    const auto* variable = effect.find_variable(nullptr, name);
    EXPECT_NE(variable, nullptr) << name;
    return variable ? *variable : none;
}

const std::string rfx_head = R"(<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<!DOCTYPE RENDER_MONKEY [ <!ELEMENT RENDER_MONKEY (RmEffectWorkspace)?> ]>
<RENDER_MONKEY>
)";

}  // namespace

TEST(RenderMonkeyReader, ReadsTheRenderToTextureSampleWithItsTwoPassesInPassIndexOrder) {
    SKIP_WITHOUT_RENDER_MONKEY_SAMPLES();
    auto project = read_sample("RenderToTexture.rfx");
    EXPECT_EQ(project.version, "RenderMonkey 1.5");
    ASSERT_EQ(project.effects.size(), 1u);
    const auto& effect = project.effects[0];
    EXPECT_EQ(effect.name, "Render_To_Texture");
    EXPECT_TRUE(effect.opengl);
    ASSERT_EQ(effect.passes.size(), 2u);
    // The file lists "Final Render" (PASS_INDEX 1) first; RenderMonkey runs by index.
    EXPECT_EQ(effect.passes[0].name, "RenderToTexture");
    EXPECT_EQ(effect.passes[1].name, "Final Render");

    const auto& first = effect.passes[0];
    ASSERT_EQ(first.shaders.size(), 2u);
    for (const auto& shader : first.shaders) EXPECT_NE(shader.code.find("void main"), std::string::npos);
    ASSERT_TRUE(first.target.has_value());
    EXPECT_EQ(first.target->name, "renderTexture");
    EXPECT_FALSE(first.target->to_screen);
    // CLEAR_COLOR_VALUE="2979889" = 0x002D7831: D3DCOLOR's A R G B bytes.
    EXPECT_DOUBLE_EQ(first.target->color[0], 0x2D / 255.0);
    EXPECT_DOUBLE_EQ(first.target->color[1], 0x78 / 255.0);
    EXPECT_DOUBLE_EQ(first.target->color[2], 0x31 / 255.0);
    EXPECT_EQ(first.camera, "RenderToTexture Camera");
    EXPECT_EQ(first.model, "Teapot");
    ASSERT_EQ(first.textures.size(), 1u);
    EXPECT_EQ(first.textures[0].sampler, "Base");
    EXPECT_EQ(first.textures[0].texture, "Hatch Texture");

    const auto& second = effect.passes[1];
    ASSERT_EQ(second.textures.size(), 2u);
    EXPECT_EQ(second.textures[0].texture, "renderTexture");
    EXPECT_EQ(second.textures[1].unit, 1);

    const auto& target = variable_named(effect, "renderTexture");
    EXPECT_EQ(target.kind, VariableKind::renderable);
    EXPECT_EQ(target.width, 512u);
    EXPECT_EQ(target.height, 512u);
    EXPECT_TRUE(target.mipmaps);
    EXPECT_EQ(variable_named(effect, "Hatch Texture").file, "..\\textures\\hatch1.jpg");

    const auto* model = effect.find_model("Teapot");
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->file, "..\\Media\\Models\\Teapot.3ds");
    const auto* camera = effect.find_camera("RenderToTexture Camera");
    ASSERT_NE(camera, nullptr);
    EXPECT_DOUBLE_EQ(camera->position[1], 114.700813);
    EXPECT_DOUBLE_EQ(camera->fov_degrees, 45.0);
    const auto* streams = effect.find_stream_map("Stream Mapping");
    ASSERT_NE(streams, nullptr);
    ASSERT_EQ(streams->channels.size(), 3u);
    EXPECT_EQ(streams->channels[2].usage, 5);  // texture coordinates
}

TEST(RenderMonkeyReader, ResolvesNamesFromTheEffectOutwardThroughItsGroupToTheWorkspace) {
    SKIP_WITHOUT_RENDER_MONKEY_SAMPLES();
    auto project = read_sample("hatching.rfx");
    ASSERT_EQ(project.effects.size(), 1u);
    const auto& effect = project.effects[0];
    EXPECT_EQ(effect.name, "NPR Hatch.Hatching");
    ASSERT_EQ(effect.passes.size(), 1u);
    EXPECT_EQ(effect.passes[0].textures.size(), 6u);
    // lightDir is the group's, view_proj_matrix the workspace's, hatch0 the group's texture.
    const auto& light = variable_named(effect, "lightDir");
    EXPECT_EQ(light.kind, VariableKind::vector);
    EXPECT_EQ(light.values, (std::vector<double>{0, 0, 1, 0}));
    const auto& matrix = variable_named(effect, "view_proj_matrix");
    EXPECT_EQ(matrix.kind, VariableKind::matrix);
    EXPECT_EQ(matrix.semantic, "ViewProjection");
    EXPECT_EQ(matrix.values.size(), 16u);
    EXPECT_TRUE(variable_named(effect, "hatch0").artist_editable);
    ASSERT_NE(effect.find_model("Teapot"), nullptr);  // the workspace's model
}

// RmDynamicVariable (RenderMonkey 1.6 on) is a variable of any shape, each number an
// RmDynamicVariableValue at its row and column; at workspace and group level it is what
// light positions and texture-scale matrices are.
TEST(RenderMonkeyReader, DynamicVariablesAtWorkspaceGroupAndPassLevelAreRead) {
    auto value = [](int row, int column, const char* number) {
        return "<RmDynamicVariableValue ROW_INDEX=\"" + std::to_string(row) + "\" COLUMN_INDEX=\"" + std::to_string(column) +
               "\" VALUE=\"" + number + "\"/>";
    };
    auto dynamic = [](const std::string& name, const char* type, int rows, int columns, const std::string& values) {
        return "<RmDynamicVariable NAME=\"" + name + "\" API=\"\" ARTIST_EDITABLE=\"FALSE\" VARIABLE_SEMANTIC=\"\" VARIABLE_TYPE=\"" +
               type + "\" ROWS=\"" + std::to_string(rows) + "\" COLUMNS=\"" + std::to_string(columns) +
               "\" FIXED_SIZE=\"FALSE\" MIN=\"0\" MAX=\"1\" CLAMP=\"FALSE\" NORMALIZE=\"FALSE\">"
               "<RmDynamicVariableValueContainer>" + values + "</RmDynamicVariableValueContainer></RmDynamicVariable>\n";
    };
    TempFolder folder;
    auto file = folder.write("dynamic.rfx", rfx_head + "<RmEffectWorkspace NAME=\"W\" XML_VERSION=\"RenderMonkey 1.81\">\n" +
        dynamic("lightPos", "FLOAT", 1, 4, value(0, 0, "1.5") + value(0, 1, "2") + value(0, 2, "-3") + value(0, 3, "1")) +
        "<RmEffectGroup NAME=\"G\">\n" +
        dynamic("texScale", "FLOAT", 3, 3, value(0, 0, "2") + value(1, 1, "4") + value(2, 2, "1") + value(0, 2, "0.5")) +
        dynamic("size", "INTEGER", 1, 1, value(0, 0, "256")) +
        dynamic("huge", "FLOAT", 9, 9, "") +
        "<RmOpenGLEffect NAME=\"E\"><RmGLPass NAME=\"P\" PASS_INDEX=\"0\" ENABLED=\"TRUE\">\n" +
        dynamic("own", "BOOLEAN", 1, 1, value(0, 0, "TRUE") + value(5, 0, "1")) +
        "</RmGLPass></RmOpenGLEffect></RmEffectGroup></RmEffectWorkspace></RENDER_MONKEY>\n");
    auto project = read_render_monkey_project(file);
    ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
    ASSERT_EQ(project->effects.size(), 1u);
    const auto& effect = project->effects[0];
    const auto& light = variable_named(effect, "lightPos");
    EXPECT_EQ(light.kind, VariableKind::vector);
    EXPECT_EQ(light.values, (std::vector<double>{1.5, 2, -3, 1}));
    const auto& scale = variable_named(effect, "texScale");
    EXPECT_EQ(scale.kind, VariableKind::matrix);  // laid out as RmMatrixVariable's 4×4, row by row
    ASSERT_EQ(scale.values.size(), 16u);
    EXPECT_EQ(scale.values[0], 2.0);
    EXPECT_EQ(scale.values[2], 0.5);
    EXPECT_EQ(scale.values[5], 4.0);
    EXPECT_EQ(scale.values[10], 1.0);
    EXPECT_EQ(variable_named(effect, "size").kind, VariableKind::integer);
    EXPECT_EQ(variable_named(effect, "size").values, std::vector<double>{256});
    EXPECT_EQ(effect.find_variable(nullptr, "huge"), nullptr);
    const Variable* own = effect.find_variable(&effect.passes.at(0), "own");
    ASSERT_NE(own, nullptr);
    EXPECT_EQ(own->kind, VariableKind::boolean);
    EXPECT_EQ(own->values, std::vector<double>{1});
    // Said: the 9×9 one (line 9) and the value outside its 1×1 (line 11); nothing else.
    ASSERT_EQ(project->notes.items().size(), 2u) << format_diagnostic(project->notes.items()[0]);
    EXPECT_EQ(project->notes.items()[0].line, 9);
    EXPECT_EQ(project->notes.items()[1].line, 11);
    EXPECT_NE(project->notes.items()[0].message.find("9×9"), std::string::npos);
    EXPECT_NE(project->notes.items()[1].message.find("row 5"), std::string::npos);
}

TEST(RenderMonkeyReader, ReadsEveryShippedSampleWithoutWarnings) {
    SKIP_WITHOUT_RENDER_MONKEY_SAMPLES();
    int effects = 0;
    for (const char* name : {"cubeenvmap.rfx", "Plastic.rfx", "RenderToTexture.rfx", "NormalMapping.rfx", "hatching.rfx"}) {
        auto project = read_sample(name);
        for (const auto& note : project.notes) ADD_FAILURE() << format_diagnostic(note);
        for (const auto& effect : project.effects) {
            ++effects;
            EXPECT_FALSE(effect.passes.empty()) << name;
            for (const auto& pass : effect.passes) EXPECT_FALSE(pass.shaders.empty()) << name << " " << pass.name;
        }
    }
    EXPECT_EQ(effects, 5);
}

TEST(RenderMonkeyReader, ArtistRangesAndStreamAttributeNamesAreKept) {
    SKIP_WITHOUT_RENDER_MONKEY_SAMPLES();
    auto project = read_sample("NormalMapping.rfx");
    ASSERT_EQ(project.effects.size(), 1u);
    const auto& ke = variable_named(project.effects[0], "Ke");
    EXPECT_TRUE(ke.artist_editable);
    EXPECT_EQ(ke.min, 1.0);
    EXPECT_EQ(ke.max, 64.0);
    EXPECT_DOUBLE_EQ(ke.values.at(0), 35.84);
    const auto* streams = project.effects[0].find_stream_map("Stream Mapping");
    ASSERT_NE(streams, nullptr);
    EXPECT_EQ(streams->channels.at(0).attribute, "rm_Vertex");
}

TEST(RenderMonkeyReader, KeepsTheLineOfEveryElementAndOfEachShadersCode) {
    TempFolder folder;
    auto file = folder.write("lines.rfx", rfx_head + R"(<RmEffectWorkspace NAME="W" XML_VERSION="RenderMonkey 1.71">
 <RmOpenGLEffect NAME="E" ACTIVE_CAMERA="">
  <RmFloatVariable NAME="k" VALUE="0.5" MIN="0" MAX="2" CLAMP="TRUE" ARTIST_EDITABLE="TRUE" VARIABLE_SEMANTIC=""/>
  <RmGLPass NAME="P" PASS_INDEX="0" ENABLED="TRUE">
   <RmRenderStateBlock NAME="S">
    <RmState NAME="GL_CULL_FACE" API="OpenGL" STATE="2884" VALUE="0" USAGE="0"/>
   </RmRenderStateBlock>
   <RmGLShader NAME="V" PIXEL_SHADER="FALSE"><RmShaderCode TYPE="TEXT"><![CDATA[void main()
{ gl_Position = ftransform(); }]]></RmShaderCode></RmGLShader>
  </RmGLPass>
 </RmOpenGLEffect>
</RmEffectWorkspace>
</RENDER_MONKEY>
)");
    auto project = read_render_monkey_project(file);
    ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
    const auto& effect = project->effects.at(0);
    EXPECT_EQ(effect.line, 5);
    EXPECT_EQ(variable_named(effect, "k").line, 6);
    EXPECT_TRUE(variable_named(effect, "k").clamp);
    const auto& pass = effect.passes.at(0);
    EXPECT_EQ(pass.line, 7);
    ASSERT_EQ(pass.states.size(), 1u);
    EXPECT_EQ(pass.states[0].state, 2884u);
    EXPECT_EQ(pass.states[0].line, 9);
    ASSERT_EQ(pass.shaders.size(), 1u);
    EXPECT_EQ(pass.shaders[0].line, 11);  // the CDATA opens on the <RmGLShader> line
    EXPECT_EQ(pass.shaders[0].code, "void main()\n{ gl_Position = ftransform(); }");
}

TEST(RenderMonkeyReader, DirectXEffectsAreListedAndNotRead) {
    TempFolder folder;
    auto file = folder.write("dx.rfx", rfx_head + R"(<RmEffectWorkspace NAME="W" XML_VERSION="RenderMonkey 1.82">
 <RmDirectXEffect NAME="Hlsl"><RmPass NAME="P"/></RmDirectXEffect>
</RmEffectWorkspace></RENDER_MONKEY>)");
    auto project = read_render_monkey_project(file);
    ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
    ASSERT_EQ(project->effects.size(), 1u);
    EXPECT_FALSE(project->effects[0].opengl);
    EXPECT_TRUE(project->effects[0].passes.empty());
    EXPECT_TRUE(project->notes.empty());
}

TEST(RenderMonkeyReader, MalformedXmlIsOneErrorAtTheLineAndColumnWhereParsingStopped) {
    TempFolder folder;
    auto file = folder.write("broken.rfx", "<RENDER_MONKEY>\n <RmEffectWorkspace NAME=\"W\">\n  <RmOpenGLEffect NAME=\"E\">\n </RmEffectWorkspace>\n");
    auto project = read_render_monkey_project(file);
    ASSERT_FALSE(project.ok());
    EXPECT_EQ(project.error().file, file.string());
    EXPECT_EQ(project.error().line, 4);
    EXPECT_GT(project.error().column, 0);
    EXPECT_NE(project.error().message.find("malformed XML"), std::string::npos) << project.error().message;
}

TEST(RenderMonkeyReader, BinaryJunkEmptyFilesAndOtherXmlAreRefusedWithWhatWasExpected) {
    TempFolder folder;
    auto junk = folder.write("junk.rfx", std::string("\x7f" "ELF\x02\x01\x01\0\0\0\0", 12) + "\n\n");
    auto empty = folder.write("empty.rfx", "  \n");
    auto other = folder.write("other.rfx", "<?xml version=\"1.0\"?>\n<svg/>\n");
    auto missing = folder.path() / "missing.rfx";
    for (const auto& [file, expected] : std::vector<std::pair<fs::path, std::string>>{
             {junk, "binary data"}, {empty, "empty"}, {other, "found <svg>"}, {missing, "missing.rfx"}}) {
        auto project = read_render_monkey_project(file);
        ASSERT_FALSE(project.ok()) << file;
        EXPECT_NE(format_diagnostic(project.error()).find(expected), std::string::npos) << format_diagnostic(project.error());
    }
}

TEST(RenderMonkeyReader, AnUnknownRenderMonkeyVersionIsAnErrorNamingTheVersionsItReads) {
    TempFolder folder;
    for (const char* version : {"RenderMonkey 2.0", "RenderMonkey 1.4", "", "FX Composer 2.5"}) {
        auto file = folder.write("v.rfx", rfx_head + "<RmEffectWorkspace NAME=\"W\" XML_VERSION=\"" + version +
                                              "\"/></RENDER_MONKEY>");
        auto project = read_render_monkey_project(file);
        ASSERT_FALSE(project.ok()) << version;
        EXPECT_EQ(project.error().line, 4);
        EXPECT_NE(project.error().message.find("RenderMonkey 1.5"), std::string::npos) << project.error().message;
    }
}

TEST(RenderMonkeyReader, BadNumbersAndUnknownElementsAreWarningsAtTheirLines) {
    TempFolder folder;
    auto file = folder.write("warn.rfx", rfx_head + R"(<RmEffectWorkspace NAME="W" XML_VERSION="RenderMonkey 1.71">
 <RmOpenGLEffect NAME="E">
  <RmFloatVariable NAME="k" VALUE="zero point five"/>
  <RmHologram NAME="h"/>
  <RmGLPass NAME="P" PASS_INDEX="0"><RmGLShader NAME="V" PIXEL_SHADER="FALSE"><RmShaderCode><![CDATA[void main(){}]]></RmShaderCode></RmGLShader></RmGLPass>
 </RmOpenGLEffect>
</RmEffectWorkspace></RENDER_MONKEY>)");
    auto project = read_render_monkey_project(file);
    ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
    ASSERT_EQ(project->notes.items().size(), 2u);
    EXPECT_EQ(project->notes.items()[0].line, 6);
    EXPECT_NE(project->notes.items()[0].message.find("\"zero point five\" is not a number"), std::string::npos);
    EXPECT_EQ(project->notes.items()[1].line, 7);
    EXPECT_NE(project->notes.items()[1].message.find("<RmHologram>"), std::string::npos);
    EXPECT_EQ(project->notes.items()[1].severity, Severity::warning);
}

TEST(RenderMonkeyReader, GroupsNestedWithoutEndAreCutOffWithAWarningNotAStackOverflow) {
    TempFolder folder;
    std::string nested;
    for (int i = 0; i < 5000; ++i) nested += "<RmEffectGroup NAME=\"g\">";
    for (int i = 0; i < 5000; ++i) nested += "</RmEffectGroup>";
    auto file = folder.write("deep.rfx", rfx_head + "<RmEffectWorkspace NAME=\"W\" XML_VERSION=\"RenderMonkey 1.71\">" +
                                             nested + "</RmEffectWorkspace></RENDER_MONKEY>");
    auto project = read_render_monkey_project(file);
    ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
    ASSERT_EQ(project->notes.items().size(), 1u);
    EXPECT_NE(project->notes.items()[0].message.find("nested deeper than 16"), std::string::npos);
}

TEST(ShaderDesignerReader, ReadsFilesUniformsWidgetsTextureUnitsAndFixedFunctionState) {
    TempFolder folder;
    auto file = folder.write("glass.gdp", R"(<?xml version="1.0" encoding="utf-8" standalone="yes"?>
<GLSLang>
  <VPCount numero="1"><Filenames><Filename0 VertexProgram="glass.vert" /></Filenames></VPCount>
  <FPCount numero="1"><Filenames><Filename0 FragmentProgram="glass.frag" /></Filenames></FPCount>
  <TexturedUsed NumberUsedTU="1">
    <TextureUnit0 Filename="../textures/chrome.png" MinFilter="9729" MagFilter="9729" Target="3553" WrapS="10497" WrapT="33071" WrapR="10497" />
  </TexturedUsed>
  <UniformVariables NumberOfVariables="3">
    <Uniform0 Type="8" Name="GlassColor" ArraySize="1" Widget="1" Min="0" Max="1" Step="0.005"><Values Value0="0.5" Value1="0.5" Value2="0.6" Value3="0.15" /></Uniform0>
    <Uniform1 Type="5" Name="Factor" ArraySize="1" Widget="2" Min="0" Max="3" Step="0.001"><Values Value0="2" /></Uniform1>
    <Uniform2 Type="1" Name="EnvMap" ArraySize="1" Widget="0"><Values Value0="0" /></Uniform2>
  </UniformVariables>
  <VertexProcessor CullFace="True" PolygonModeBack="6914" PolygonModeFront="6913" />
  <FragmentProcessor Blending="True" BlendFuncSRC="770" BlendFuncDST="1" BlendEquation="32774" DepthTest="False" DepthFunc="515" ClearColorR="0.502" ClearColorG="0" ClearColorB="0" ClearColorA="1" />
  <MotionData Speed="0.05" Distance="4" Rotation="True" />
  <BuiltInStates>
    <ModelAmbient AmbientR="0.1" AmbientG="0.2" AmbientB="0.3" AmbientA="1" />
    <Light0 Enabled="True" PosX="0" PosY="0" PosZ="1" PosW="0" DifR="1" DifG="0.5" DifB="0.25" DifA="1" SpotCutoff="180" />
    <Light3 Enabled="True" PosX="1" PosY="2" PosZ="3" PosW="1" SpotCutoff="30" SpotQuadratic="0.5" />
  </BuiltInStates>
  <BackGround><BackGroundMode Mode="1" BackGround=".\Art\rag.jpg" /></BackGround>
</GLSLang>
)");
    auto project = read_shader_designer_project(file);
    ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
    EXPECT_TRUE(project->notes.empty());
    ASSERT_EQ(project->effects.size(), 1u);
    const auto& effect = project->effects[0];
    EXPECT_EQ(effect.name, "glass");
    ASSERT_EQ(effect.passes.size(), 1u);
    ASSERT_EQ(effect.passes[0].shaders.size(), 2u);
    EXPECT_EQ(effect.passes[0].shaders[0].file, folder.path() / "glass.vert");
    EXPECT_EQ(effect.passes[0].shaders[1].stage, ShaderStage::fragment);

    EXPECT_EQ(variable_named(effect, "GlassColor").kind, VariableKind::color);
    EXPECT_EQ(variable_named(effect, "GlassColor").values, (std::vector<double>{0.5, 0.5, 0.6, 0.15}));
    EXPECT_EQ(variable_named(effect, "Factor").max, 3.0);
    EXPECT_EQ(variable_named(effect, "Factor").step, 0.001);
    EXPECT_EQ(variable_named(effect, "EnvMap").kind, VariableKind::integer);

    ASSERT_EQ(effect.texture_units.size(), 1u);
    EXPECT_EQ(effect.texture_units[0].file, "../textures/chrome.png");
    EXPECT_EQ(effect.texture_units[0].wrap_t, 33071u);

    ASSERT_TRUE(effect.fixed_function.has_value());
    const auto& state = *effect.fixed_function;
    EXPECT_TRUE(state.cull_face);
    EXPECT_EQ(state.polygon_mode_front, 6913u);  // GL_LINE
    EXPECT_TRUE(state.blending);
    EXPECT_EQ(state.blend_dst, 1u);
    EXPECT_FALSE(state.depth_test);
    EXPECT_DOUBLE_EQ(state.clear_color[0], 0.502);
    EXPECT_TRUE(state.motion_rotation);
    EXPECT_EQ(state.background_image, ".\\Art\\rag.jpg");
    EXPECT_DOUBLE_EQ(state.light_model_ambient[2], 0.3);
    EXPECT_TRUE(state.lights[0].enabled);
    EXPECT_DOUBLE_EQ(state.lights[0].diffuse[1], 0.5);
    EXPECT_FALSE(state.lights[1].enabled);
    EXPECT_TRUE(state.lights[3].enabled);
    EXPECT_DOUBLE_EQ(state.lights[3].spot_cutoff, 30.0);
    EXPECT_DOUBLE_EQ(state.lights[3].quadratic_attenuation, 0.5);
}

TEST(ShaderDesignerReader, UnknownUniformTypesAndArraysAreReportedAtTheirLines) {
    TempFolder folder;
    auto file = folder.write("odd.gdp", R"(<GLSLang>
  <UniformVariables NumberOfVariables="2">
    <Uniform0 Type="42" Name="Strange" ArraySize="1"><Values Value0="1" /></Uniform0>
    <Uniform1 Type="6" Name="Offsets" ArraySize="9"><Values Value0="1" Value1="2" /></Uniform1>
  </UniformVariables>
</GLSLang>
)");
    auto project = read_shader_designer_project(file);
    ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
    ASSERT_EQ(project->notes.items().size(), 2u);
    EXPECT_EQ(project->notes.items()[0].line, 3);
    EXPECT_NE(project->notes.items()[0].message.find("type code 42"), std::string::npos);
    EXPECT_EQ(project->notes.items()[1].line, 4);
    EXPECT_NE(project->notes.items()[1].message.find("array of 9"), std::string::npos);
}

TEST(ShaderDesignerReader, ReadsEveryProjectMeshLabShips) {
    auto folder = shader_designer_samples();
    if (!fs::is_directory(folder))
        GTEST_SKIP() << "MeshLab's Shader Designer projects are not unpacked (test.sh unpacks Debian's meshlab package into "
                     << folder << ")";
    int projects = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().extension() != ".gdp") continue;
        ++projects;
        auto project = read_effect_project(entry.path());
        ASSERT_TRUE(project.ok()) << format_diagnostic(project.error());
        for (const auto& note : project->notes) ADD_FAILURE() << format_diagnostic(note);
        const auto& pass = project->effects.at(0).passes.at(0);
        EXPECT_FALSE(pass.shaders.empty()) << entry.path();
        for (const auto& shader : pass.shaders) EXPECT_TRUE(fs::exists(shader.file)) << shader.file;
    }
    EXPECT_EQ(projects, 19);
}

TEST(ProjectReader, ChoosesTheReaderByExtensionAndRefusesOthersNamingBoth) {
    TempFolder folder;
    auto file = folder.write("effect.fx", "technique T {}");
    auto project = read_effect_project(file);
    ASSERT_FALSE(project.ok());
    EXPECT_NE(project.error().message.find(".rfx"), std::string::npos);
    EXPECT_NE(project.error().message.find(".gdp"), std::string::npos);
    auto upper = folder.write("GLASS.GDP", "<GLSLang/>");
    EXPECT_TRUE(read_effect_project(upper).ok());
}
