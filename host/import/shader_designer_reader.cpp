// Shader Designer projects (.gdp, TyphoonLabs; MeshLab ships 19). One effect with one pass:
// shader files beside the project, uniforms with editor widgets, texture units, and the
// fixed-function state the shaders read through gl_LightSource, gl_FrontMaterial, … .
// Numbered children (Filename0, Uniform3, Light7) are read by name, so their order in the file
// does not matter.
#include <cstring>

#include "import/project_readers.h"
#include "import/xml_document.h"

namespace tamarin::import {

namespace {

// Shader Designer's uniform type codes (as MeshLab's reader knows them): 1–4 int and ivec2–4,
// 5–8 float and vec2–4.
struct UniformType {
    int code;
    VariableKind kind;
    int components;
};
constexpr UniformType uniform_types[] = {
    {1, VariableKind::integer, 1}, {2, VariableKind::integer, 2}, {3, VariableKind::integer, 3},
    {4, VariableKind::integer, 4}, {5, VariableKind::scalar, 1},  {6, VariableKind::vector, 2},
    {7, VariableKind::vector, 3},  {8, VariableKind::vector, 4},
};
constexpr int widget_color = 1;   // 0 none, 1 colour picker, 2 slider

// Projects hold at most a few dozen of each; the cap bounds a hostile NumberOfVariables.
constexpr int max_numbered_children = 256;

std::string numbered(const char* stem, int index) { return stem + std::to_string(index); }

class Reader {
public:
    Reader(const XmlDocument& xml, EffectProject& project, const std::filesystem::path& folder)
        : m_xml(xml), m_project(project), m_folder(folder) {}

    void read(pugi::xml_node root, Effect& effect);

private:
    Diagnostics& notes() { return m_project.notes; }
    std::array<double, 4> rgba(pugi::xml_node node, const char* r, const char* g, const char* b, const char* a,
                               std::array<double, 4> fallback);
    void read_shaders(pugi::xml_node block, const char* attribute, ShaderStage stage, Pass& pass);
    void read_uniforms(pugi::xml_node block, Effect& effect);
    void read_texture_units(pugi::xml_node block, Effect& effect);
    FixedFunctionState read_fixed_function(pugi::xml_node root);

    const XmlDocument& m_xml;
    EffectProject& m_project;
    std::filesystem::path m_folder;
};

std::array<double, 4> Reader::rgba(pugi::xml_node node, const char* r, const char* g, const char* b, const char* a,
                                   std::array<double, 4> fallback) {
    return {m_xml.number(node, r, fallback[0], notes()), m_xml.number(node, g, fallback[1], notes()),
            m_xml.number(node, b, fallback[2], notes()), m_xml.number(node, a, fallback[3], notes())};
}

void Reader::read_shaders(pugi::xml_node block, const char* attribute, ShaderStage stage, Pass& pass) {
    auto names = block.child("Filenames");
    for (int i = 0; i < max_numbered_children; ++i) {
        auto node = names.child(numbered("Filename", i).c_str());
        if (!node) break;
        ShaderCode shader;
        shader.stage = stage;
        shader.name = m_xml.text(node, attribute);
        shader.line = m_xml.line_of(node);
        if (shader.name.empty()) {
            notes().add(m_xml.warning(node, std::string("<Filename") + std::to_string(i) + "> has no " + attribute +
                                                "; it is skipped"));
            continue;
        }
        shader.file = m_folder / shader.name;
        pass.shaders.push_back(std::move(shader));
    }
}

void Reader::read_uniforms(pugi::xml_node block, Effect& effect) {
    for (int i = 0; i < max_numbered_children; ++i) {
        auto node = block.child(numbered("Uniform", i).c_str());
        if (!node) break;
        Variable variable;
        variable.name = m_xml.text(node, "Name");
        variable.line = m_xml.line_of(node);
        auto code = m_xml.integer(node, "Type", 0, notes());
        const UniformType* type = nullptr;
        for (const auto& candidate : uniform_types)
            if (candidate.code == code) type = &candidate;
        if (variable.name.empty() || type == nullptr) {
            notes().add(m_xml.warning(node, "uniform \"" + variable.name + "\" has type code " + std::to_string(code) +
                                                ", which Shader Designer's int/float/vec types do not include; it is skipped"));
            continue;
        }
        variable.kind = type->kind;
        auto array_size = m_xml.integer(node, "ArraySize", 1, notes());
        if (array_size != 1)
            notes().add(m_xml.warning(node, "uniform \"" + variable.name + "\" is an array of " +
                                                std::to_string(array_size) + "; only its first element is carried over"));
        auto widget = m_xml.integer(node, "Widget", 0, notes());
        if (widget == widget_color && type->kind == VariableKind::vector) variable.kind = VariableKind::color;
        variable.artist_editable = true;  // Shader Designer shows every uniform in its editor
        variable.min = m_xml.optional_number(node, "Min", notes());
        variable.max = m_xml.optional_number(node, "Max", notes());
        variable.step = m_xml.optional_number(node, "Step", notes());
        auto values = node.child("Values");
        for (int c = 0; c < type->components; ++c)
            variable.values.push_back(m_xml.number(values, numbered("Value", c).c_str(), 0.0, notes()));
        effect.variables.push_back(std::move(variable));
    }
}

void Reader::read_texture_units(pugi::xml_node block, Effect& effect) {
    static constexpr const char* face_attributes[] = {"FilenameX", "Filename_X", "FilenameY",
                                                      "Filename_Y", "FilenameZ", "Filename_Z"};
    for (int i = 0; i < max_numbered_children; ++i) {
        auto node = block.child(numbered("TextureUnit", i).c_str());
        if (!node) break;
        TextureUnit unit;
        unit.unit = i;
        unit.line = m_xml.line_of(node);
        unit.target = static_cast<uint32_t>(m_xml.integer(node, "Target", 0x0DE1, notes()));
        unit.file = m_xml.text(node, "Filename");
        for (std::size_t face = 0; face < 6; ++face) unit.faces[face] = m_xml.text(node, face_attributes[face]);
        unit.min_filter = static_cast<uint32_t>(m_xml.integer(node, "MinFilter", 0, notes()));
        unit.mag_filter = static_cast<uint32_t>(m_xml.integer(node, "MagFilter", 0, notes()));
        unit.wrap_s = static_cast<uint32_t>(m_xml.integer(node, "WrapS", 0, notes()));
        unit.wrap_t = static_cast<uint32_t>(m_xml.integer(node, "WrapT", 0, notes()));
        unit.wrap_r = static_cast<uint32_t>(m_xml.integer(node, "WrapR", 0, notes()));
        effect.texture_units.push_back(std::move(unit));
    }
}

FixedFunctionState Reader::read_fixed_function(pugi::xml_node root) {
    FixedFunctionState state;
    state.line = m_xml.line_of(root);
    auto vertex = root.child("VertexProcessor");
    state.cull_face = m_xml.boolean(vertex, "CullFace", state.cull_face, notes());
    state.polygon_mode_front = static_cast<uint32_t>(m_xml.integer(vertex, "PolygonModeFront", state.polygon_mode_front, notes()));
    state.polygon_mode_back = static_cast<uint32_t>(m_xml.integer(vertex, "PolygonModeBack", state.polygon_mode_back, notes()));

    auto fragment = root.child("FragmentProcessor");
    state.alpha_test = m_xml.boolean(fragment, "AlphaTest", state.alpha_test, notes());
    state.alpha_func = static_cast<uint32_t>(m_xml.integer(fragment, "AlphaFunc", state.alpha_func, notes()));
    state.alpha_ref = m_xml.number(fragment, "AlphaClamp", state.alpha_ref, notes());
    state.blending = m_xml.boolean(fragment, "Blending", state.blending, notes());
    state.blend_src = static_cast<uint32_t>(m_xml.integer(fragment, "BlendFuncSRC", state.blend_src, notes()));
    state.blend_dst = static_cast<uint32_t>(m_xml.integer(fragment, "BlendFuncDST", state.blend_dst, notes()));
    state.blend_equation = static_cast<uint32_t>(m_xml.integer(fragment, "BlendEquation", state.blend_equation, notes()));
    state.depth_test = m_xml.boolean(fragment, "DepthTest", state.depth_test, notes());
    state.depth_func = static_cast<uint32_t>(m_xml.integer(fragment, "DepthFunc", state.depth_func, notes()));
    state.clear_color = rgba(fragment, "ClearColorR", "ClearColorG", "ClearColorB", "ClearColorA", state.clear_color);

    auto motion = root.child("MotionData");
    state.motion_speed = m_xml.number(motion, "Speed", 0.0, notes());
    state.motion_rotation = m_xml.boolean(motion, "Rotation", false, notes());

    auto background = root.child("BackGround").child("BackGroundMode");
    if (m_xml.integer(background, "Mode", 0, notes()) == 1) state.background_image = m_xml.text(background, "BackGround");

    auto built_in = root.child("BuiltInStates");
    auto ambient = built_in.child("ModelAmbient");
    state.light_model_ambient = rgba(ambient, "AmbientR", "AmbientG", "AmbientB", "AmbientA", state.light_model_ambient);
    auto read_material = [&](pugi::xml_node node, FixedMaterial& material) {
        material.ambient = rgba(node, "AmbR", "AmbG", "AmbB", "AmbA", material.ambient);
        material.diffuse = rgba(node, "DifR", "DifG", "DifB", "DifA", material.diffuse);
        material.specular = rgba(node, "SpecR", "SpecG", "SpecB", "SpecA", material.specular);
        material.emission = rgba(node, "EmiR", "EmiG", "EmiB", "EmiA", material.emission);
        material.shininess = m_xml.number(node, "Shininess", material.shininess, notes());
    };
    read_material(built_in.child("FrontMaterial"), state.front);
    read_material(built_in.child("BackMaterial"), state.back);
    for (std::size_t i = 0; i < state.lights.size(); ++i) {
        auto node = built_in.child(numbered("Light", static_cast<int>(i)).c_str());
        auto& light = state.lights[i];
        if (!node) continue;
        light.enabled = m_xml.boolean(node, "Enabled", false, notes());
        light.position = rgba(node, "PosX", "PosY", "PosZ", "PosW", light.position);
        light.ambient = rgba(node, "AmbR", "AmbG", "AmbB", "AmbA", light.ambient);
        light.diffuse = rgba(node, "DifR", "DifG", "DifB", "DifA", light.diffuse);
        light.specular = rgba(node, "SpecR", "SpecG", "SpecB", "SpecA", light.specular);
        light.spot_direction = {m_xml.number(node, "SpotDirX", 0, notes()), m_xml.number(node, "SpotDirY", 0, notes()),
                                m_xml.number(node, "SpotDirZ", -1, notes())};
        light.spot_exponent = m_xml.number(node, "SpotExp", 0, notes());
        light.spot_cutoff = m_xml.number(node, "SpotCutoff", 180, notes());
        light.constant_attenuation = m_xml.number(node, "SpotConstant", 1, notes());
        light.linear_attenuation = m_xml.number(node, "SpotLinear", 0, notes());
        light.quadratic_attenuation = m_xml.number(node, "SpotQuadratic", 0, notes());
    }
    return state;
}

void Reader::read(pugi::xml_node root, Effect& effect) {
    Pass pass;
    pass.name = "main";
    pass.line = m_xml.line_of(root);
    read_shaders(root.child("VPCount"), "VertexProgram", ShaderStage::vertex, pass);
    read_shaders(root.child("FPCount"), "FragmentProgram", ShaderStage::fragment, pass);
    read_uniforms(root.child("UniformVariables"), effect);
    read_texture_units(root.child("TexturedUsed"), effect);
    if (root.child("TexturesPlugins").attribute("NumberOfPlugins").as_int() > 0)
        notes().add(m_xml.warning(root.child("TexturesPlugins"),
                                  "Shader Designer texture plug-ins (procedural textures) are not carried over"));
    effect.fixed_function = read_fixed_function(root);
    effect.passes.push_back(std::move(pass));
}

}  // namespace

Expected<EffectProject> read_shader_designer_project(const std::filesystem::path& file) {
    auto xml = XmlDocument::load(file);
    if (!xml) return xml.error();
    auto root = xml->root();
    if (std::strcmp(root.name(), "GLSLang") != 0)
        return xml->error(root, std::string("expected a Shader Designer project (root element <GLSLang>), found <") +
                                    root.name() + ">");
    EffectProject project;
    project.format = ProjectFormat::shader_designer;
    project.file = file;
    project.version = "Shader Designer";
    Effect effect;
    effect.name = file.stem().string();
    effect.line = xml->line_of(root);
    Reader(*xml, project, file.parent_path()).read(root, effect);
    project.effects.push_back(std::move(effect));
    return project;
}

Expected<EffectProject> read_effect_project(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".rfx") return read_render_monkey_project(file);
    if (extension == ".gdp") return read_shader_designer_project(file);
    return Diagnostic::error(file.string(), 0, 0,
                             "not a project Tamarin can import: expected a RenderMonkey .rfx or a Shader Designer .gdp file");
}

}  // namespace tamarin::import
