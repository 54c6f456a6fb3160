// RenderMonkey 1.5–1.82 workspaces (.rfx). The file is a tree of scopes: the workspace holds
// variables, models, stream maps and effect groups; groups hold effects and variables; effects
// hold passes and their own variables. A pass names what it uses (RmTextureReference,
// RmModelReference, …) and RenderMonkey resolves each name in the nearest scope: pass, effect,
// group, workspace. The reader keeps that order in Effect's lists.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <string_view>

#include "import/project_readers.h"
#include "import/xml_document.h"

namespace tamarin::import {

namespace {

// Groups nest in the DTD only one deep; a hostile file could nest them without end.
constexpr int max_group_depth = 16;

struct Scope {  // what one level of the tree contributes, innermost levels first when combined
    std::vector<Variable> variables;
    std::vector<Model> models;
    std::vector<Camera> cameras;
    std::vector<StreamMap> stream_maps;
};

bool is(pugi::xml_node node, const char* name) { return std::strcmp(node.name(), name) == 0; }

// Editor state and plug-in blobs: nothing a render needs.
bool is_editor_only(pugi::xml_node node) {
    return is(node, "RmRegistryBranch") || is(node, "RmPlugInData") || is(node, "RmStringVariable") ||
           is(node, "RmShaderConstant") || is(node, "RmSampler") || is(node, "RmClipboardNode");
}

class Reader {
public:
    Reader(const XmlDocument& xml, EffectProject& project) : m_xml(xml), m_project(project) {}

    void read_scope_children(pugi::xml_node parent, std::vector<Scope>& scopes, const std::string& prefix, int depth);

private:
    Diagnostics& notes() { return m_project.notes; }

    std::optional<Variable> read_variable(pugi::xml_node node);
    std::optional<Variable> read_dynamic_variable(pugi::xml_node node);
    std::optional<Variable> read_variable_header(pugi::xml_node node);
    void read_values(pugi::xml_node node, Variable& variable, int count);
    Model read_model(pugi::xml_node node);
    Camera read_camera(pugi::xml_node node);
    StreamMap read_stream_map(pugi::xml_node node);
    std::vector<StateValue> read_states(pugi::xml_node parent);
    Pass read_pass(pugi::xml_node node);
    void read_effect(pugi::xml_node node, const std::vector<Scope>& scopes, const std::string& prefix, bool opengl);
    bool read_into_scope(pugi::xml_node child, Scope& scope);

    const XmlDocument& m_xml;
    EffectProject& m_project;
};

std::optional<VariableKind> variable_kind(pugi::xml_node node) {
    static constexpr std::pair<const char*, VariableKind> kinds[] = {
        {"RmBooleanVariable", VariableKind::boolean},    {"RmIntegerVariable", VariableKind::integer},
        {"RmFloatVariable", VariableKind::scalar},       {"RmVectorVariable", VariableKind::vector},
        {"RmColorVariable", VariableKind::color},        {"RmMatrixVariable", VariableKind::matrix},
        {"Rm2DTextureVariable", VariableKind::texture_2d}, {"RmCubemapVariable", VariableKind::texture_cube},
        {"Rm3DTextureVariable", VariableKind::texture_3d}, {"RmRenderableTexture", VariableKind::renderable},
    };
    for (auto [name, kind] : kinds)
        if (is(node, name)) return kind;
    return std::nullopt;
}

void Reader::read_values(pugi::xml_node node, Variable& variable, int count) {
    for (int i = 0; i < count; ++i) {
        std::string attribute = "VALUE_" + std::to_string(i);
        variable.values.push_back(m_xml.number(node, attribute.c_str(), 0.0, notes()));
    }
}

// <RmDynamicVariable VARIABLE_TYPE ROWS COLUMNS>: RenderMonkey 1.6's variable of any shape, its
// numbers one <RmDynamicVariableValue ROW_INDEX COLUMN_INDEX VALUE> each. One row or one column
// is a vector (or a scalar); more is a matrix, laid out as RmMatrixVariable's 4×4 row by row.
std::optional<Variable> Reader::read_dynamic_variable(pugi::xml_node node) {
    auto named = read_variable_header(node);
    if (!named) return std::nullopt;
    Variable& variable = *named;
    variable.normalize = m_xml.boolean(node, "NORMALIZE", false, notes());
    long long rows = m_xml.integer(node, "ROWS", 1, notes()), columns = m_xml.integer(node, "COLUMNS", 1, notes());
    if (rows < 1 || rows > 4 || columns < 1 || columns > 4) {
        notes().add(m_xml.warning(node, "<RmDynamicVariable> \"" + variable.name + "\" is " + std::to_string(rows) + "×" +
                                            std::to_string(columns) + "; only 1 to 4 rows and columns are carried over"));
        return std::nullopt;
    }
    std::string type = m_xml.text(node, "VARIABLE_TYPE");
    bool one_line = rows == 1 || columns == 1;
    variable.kind = !one_line ? VariableKind::matrix
                    : rows * columns > 1 ? VariableKind::vector
                    : type == "INTEGER"  ? VariableKind::integer
                    : type == "BOOLEAN"  ? VariableKind::boolean
                                         : VariableKind::scalar;
    variable.values.assign(one_line ? static_cast<std::size_t>(rows * columns) : 16u, 0.0);
    for (auto value : node.child("RmDynamicVariableValueContainer").children("RmDynamicVariableValue")) {
        long long row = m_xml.integer(value, "ROW_INDEX", -1, notes()), column = m_xml.integer(value, "COLUMN_INDEX", -1, notes());
        if (row < 0 || row >= rows || column < 0 || column >= columns) {
            notes().add(m_xml.warning(value, "value at row " + std::to_string(row) + ", column " + std::to_string(column) +
                                                 " is outside \"" + variable.name + "\"'s " + std::to_string(rows) + "×" +
                                                 std::to_string(columns) + "; it is skipped"));
            continue;
        }
        std::string text = m_xml.text(value, "VALUE");
        double number = text == "TRUE" ? 1.0 : text == "FALSE" ? 0.0 : m_xml.number(value, "VALUE", 0.0, notes());
        auto at = one_line ? static_cast<std::size_t>(row * columns + column) : static_cast<std::size_t>(row * 4 + column);
        variable.values[at] = number;
    }
    return named;
}

// What every variable element has: NAME (without it, the variable is reported and skipped),
// its line, semantic and the artist's range.
std::optional<Variable> Reader::read_variable_header(pugi::xml_node node) {
    Variable variable;
    variable.name = m_xml.text(node, "NAME");
    variable.line = m_xml.line_of(node);
    if (variable.name.empty()) {
        notes().add(m_xml.warning(node, std::string("<") + node.name() + "> has no NAME; it is skipped"));
        return std::nullopt;
    }
    variable.semantic = m_xml.text(node, "VARIABLE_SEMANTIC");
    variable.artist_editable = m_xml.boolean(node, "ARTIST_EDITABLE", false, notes());
    variable.min = m_xml.optional_number(node, "MIN", notes());
    variable.max = m_xml.optional_number(node, "MAX", notes());
    variable.clamp = m_xml.boolean(node, "CLAMP", false, notes());
    return variable;
}

std::optional<Variable> Reader::read_variable(pugi::xml_node node) {
    if (is(node, "RmDynamicVariable")) return read_dynamic_variable(node);
    auto kind = variable_kind(node);
    if (!kind) return std::nullopt;
    auto named = read_variable_header(node);
    if (!named) return std::nullopt;
    Variable& variable = *named;
    variable.kind = *kind;
    switch (*kind) {
    case VariableKind::boolean:
        variable.values.push_back(m_xml.boolean(node, "VALUE", false, notes()) ? 1.0 : 0.0);
        break;
    case VariableKind::integer:
        variable.values.push_back(static_cast<double>(m_xml.integer(node, "VALUE", 0, notes())));
        break;
    case VariableKind::scalar:
        variable.values.push_back(m_xml.number(node, "VALUE", 0.0, notes()));
        break;
    case VariableKind::vector:
        read_values(node, variable, 4);
        variable.normalize = m_xml.boolean(node, "NORMALIZE", false, notes());
        break;
    case VariableKind::color:
        read_values(node, variable, 4);
        break;
    case VariableKind::matrix:
        read_values(node, variable, 16);
        break;
    case VariableKind::renderable:
        variable.width = static_cast<uint32_t>(std::clamp<long long>(m_xml.integer(node, "WIDTH", 0, notes()), 0, 16384));
        variable.height = static_cast<uint32_t>(std::clamp<long long>(m_xml.integer(node, "HEIGHT", 0, notes()), 0, 16384));
        variable.format = static_cast<uint32_t>(m_xml.integer(node, "FORMAT", 0, notes()));
        variable.use_viewport_size = m_xml.boolean(node, "USE_VIEWPORT_DIMENSIONS", false, notes());
        variable.mipmaps = m_xml.boolean(node, "GENERATE_MIPMAPS", false, notes());
        [[fallthrough]];
    case VariableKind::texture_2d:
    case VariableKind::texture_cube:
    case VariableKind::texture_3d:
        variable.file = m_xml.text(node, "FILE_NAME");
        variable.origin = static_cast<int>(m_xml.integer(node, "ORIGIN", 0, notes()));
        break;
    case VariableKind::string:
        break;
    }
    return named;
}

Model Reader::read_model(pugi::xml_node node) {
    Model model;
    model.name = m_xml.text(node, "NAME");
    model.file = m_xml.text(node, "FILE_NAME");
    model.orientation = static_cast<int>(m_xml.integer(node, "ORIENTATION", 0, notes()));
    model.line = m_xml.line_of(node);
    return model;
}

Camera Reader::read_camera(pugi::xml_node node) {
    Camera camera;
    camera.name = m_xml.text(node, "NAME");
    camera.line = m_xml.line_of(node);
    const char* axes[] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
        camera.position[static_cast<std::size_t>(i)] =
            m_xml.number(node, (std::string("CAMERA_POSITION_") + axes[i]).c_str(), camera.position[static_cast<std::size_t>(i)], notes());
        camera.look_at[static_cast<std::size_t>(i)] =
            m_xml.number(node, (std::string("LOOK_AT_VECTOR_") + axes[i]).c_str(), camera.look_at[static_cast<std::size_t>(i)], notes());
        camera.up[static_cast<std::size_t>(i)] =
            m_xml.number(node, (std::string("UP_VECTOR_") + axes[i]).c_str(), camera.up[static_cast<std::size_t>(i)], notes());
    }
    camera.fov_degrees = m_xml.number(node, "FOV", camera.fov_degrees, notes());
    camera.near_plane = m_xml.number(node, "NEAR_CLIP_PLANE", camera.near_plane, notes());
    camera.far_plane = m_xml.number(node, "FAR_CLIP_PLANE", camera.far_plane, notes());
    return camera;
}

StreamMap Reader::read_stream_map(pugi::xml_node node) {
    StreamMap map;
    map.name = m_xml.text(node, "NAME");
    map.line = m_xml.line_of(node);
    for (auto stream : node.children("RmStream"))
        for (auto channel_node : stream.children("RmStreamChannel")) {
            StreamChannel channel;
            channel.name = m_xml.text(channel_node, "NAME");
            channel.attribute = m_xml.text(channel_node, "ATTRIBUTE_NAME");
            channel.usage = static_cast<int>(m_xml.integer(channel_node, "USAGE", 0, notes()));
            channel.usage_index = static_cast<int>(m_xml.integer(channel_node, "USAGE_INDEX", 0, notes()));
            channel.data_type = static_cast<int>(m_xml.integer(channel_node, "DATA_TYPE", 0, notes()));
            channel.data_size = static_cast<int>(m_xml.integer(channel_node, "DATA_SIZE", 0, notes()));
            channel.line = m_xml.line_of(channel_node);
            map.channels.push_back(std::move(channel));
        }
    return map;
}

std::vector<StateValue> Reader::read_states(pugi::xml_node parent) {
    std::vector<StateValue> states;
    for (auto node : parent.children("RmState")) {
        StateValue state;
        state.name = m_xml.text(node, "NAME");
        // GL enums and IEEE bits are unsigned 32-bit; RenderMonkey writes some as negative ints.
        state.state = static_cast<uint32_t>(m_xml.integer(node, "STATE", 0, notes()));
        state.value = static_cast<uint32_t>(m_xml.integer(node, "VALUE", 0, notes()));
        state.line = m_xml.line_of(node);
        states.push_back(std::move(state));
    }
    return states;
}

// RenderMonkey stores a clear colour as one 32-bit integer in Direct3D's D3DCOLOR layout,
// 0xAARRGGBB, for OpenGL effects too.
std::array<double, 4> unpack_color(uint32_t packed) {
    auto channel = [&](int shift) { return static_cast<double>((packed >> shift) & 0xFFu) / 255.0; };
    return {channel(16), channel(8), channel(0), channel(24)};
}

Pass Reader::read_pass(pugi::xml_node node) {
    Pass pass;
    pass.name = m_xml.text(node, "NAME");
    pass.line = m_xml.line_of(node);
    pass.index = static_cast<int>(m_xml.integer(node, "PASS_INDEX", 0, notes()));
    pass.enabled = m_xml.boolean(node, "ENABLED", true, notes());
    for (auto child : node.children()) {
        if (child.type() != pugi::node_element || is_editor_only(child)) continue;
        if (is(child, "RmGLShader")) {
            ShaderCode shader;
            shader.name = m_xml.text(child, "NAME");
            shader.stage = m_xml.boolean(child, "PIXEL_SHADER", false, notes()) ? ShaderStage::fragment : ShaderStage::vertex;
            auto code = child.child("RmShaderCode");
            shader.code = code.first_child().value();
            shader.line = code ? m_xml.content_line_of(code) : m_xml.line_of(child);
            if (!code) {
                notes().add(m_xml.warning(child, "<RmGLShader> \"" + shader.name + "\" has no <RmShaderCode>; it is skipped"));
                continue;
            }
            pass.shaders.push_back(std::move(shader));
        } else if (is(child, "RmModelReference")) {
            pass.model = m_xml.text(child, "NAME");
        } else if (is(child, "RmCameraReference")) {
            if (!m_xml.boolean(child, "USE_ACTIVE_CAMERA", false, notes())) pass.camera = m_xml.text(child, "NAME");
        } else if (is(child, "RmStreamMapReference")) {
            pass.stream_map = m_xml.text(child, "NAME");
        } else if (is(child, "RmRenderStateBlock")) {
            auto states = read_states(child);
            pass.states.insert(pass.states.end(), states.begin(), states.end());
        } else if (is(child, "RmRenderTarget")) {
            RenderTargetUse target;
            target.name = m_xml.text(child, "NAME");
            target.to_screen = m_xml.boolean(child, "RENDER_TO_SCREEN", false, notes());
            target.clear_color = m_xml.boolean(child, "COLOR_CLEAR", true, notes());
            target.clear_depth = m_xml.boolean(child, "DEPTH_CLEAR", true, notes());
            target.color = unpack_color(static_cast<uint32_t>(m_xml.integer(child, "CLEAR_COLOR_VALUE", 0, notes())));
            target.depth = m_xml.number(child, "DEPTH_CLEAR_VALUE", 1.0, notes());
            target.line = m_xml.line_of(child);
            pass.target = std::move(target);
        } else if (is(child, "RmTextureObject")) {
            TextureObject texture;
            texture.sampler = m_xml.text(child, "NAME");
            texture.unit = static_cast<int>(m_xml.integer(child, "STATE_INDEX", 0, notes()));
            texture.texture = m_xml.text(child.child("RmTextureReference"), "NAME");
            texture.states = read_states(child);
            texture.line = m_xml.line_of(child);
            pass.textures.push_back(std::move(texture));
        } else if (auto variable = read_variable(child)) {
            pass.variables.push_back(std::move(*variable));
        } else if (variable_kind(child) || is(child, "RmDynamicVariable")) {
            continue;  // a variable without NAME, or of a shape not carried over: already reported
        } else if (is(child, "RmLightObject") || is(child, "RmMaterialObject") || is(child, "RmLightVariable") ||
                   is(child, "RmMaterialVariable")) {
            notes().add(m_xml.warning(child, std::string("<") + child.name() + "> in pass \"" + pass.name +
                                                 "\" is not carried over (RenderMonkey's OpenGL effects ignore it)"));
        } else {
            notes().add(m_xml.warning(child, std::string("unknown element <") + child.name() + "> in pass \"" +
                                                 pass.name + "\" is skipped"));
        }
    }
    return pass;
}

bool Reader::read_into_scope(pugi::xml_node child, Scope& scope) {
    if (auto variable = read_variable(child)) {
        scope.variables.push_back(std::move(*variable));
    } else if (is(child, "RmModelData")) {
        scope.models.push_back(read_model(child));
    } else if (is(child, "RmCamera")) {
        scope.cameras.push_back(read_camera(child));
    } else if (is(child, "RmStreamMap")) {
        scope.stream_maps.push_back(read_stream_map(child));
    } else {
        return variable_kind(child).has_value() || is(child, "RmDynamicVariable");  // without NAME: already reported
    }
    return true;
}

template <class T>
void append_scopes(std::vector<T>& out, const std::vector<Scope>& scopes, std::vector<T> Scope::*member) {
    for (auto scope = scopes.rbegin(); scope != scopes.rend(); ++scope)
        out.insert(out.end(), ((*scope).*member).begin(), ((*scope).*member).end());
}

void Reader::read_effect(pugi::xml_node node, const std::vector<Scope>& outer, const std::string& prefix, bool opengl) {
    Effect effect;
    effect.name = prefix + m_xml.text(node, "NAME");
    effect.opengl = opengl;
    effect.line = m_xml.line_of(node);
    effect.active_camera = m_xml.text(node, "ACTIVE_CAMERA");
    if (!opengl) {
        m_project.effects.push_back(std::move(effect));
        return;
    }
    Scope own;
    for (auto child : node.children()) {
        if (child.type() != pugi::node_element || is_editor_only(child)) continue;
        if (is(child, "RmGLPass")) {
            effect.passes.push_back(read_pass(child));
        } else if (!read_into_scope(child, own)) {
            notes().add(m_xml.warning(child, std::string("unknown element <") + child.name() + "> in effect \"" +
                                                 effect.name + "\" is skipped"));
        }
    }
    std::stable_sort(effect.passes.begin(), effect.passes.end(),
                     [](const Pass& a, const Pass& b) { return a.index < b.index; });
    std::vector<Scope> scopes = outer;
    scopes.push_back(std::move(own));
    append_scopes(effect.variables, scopes, &Scope::variables);
    append_scopes(effect.models, scopes, &Scope::models);
    append_scopes(effect.cameras, scopes, &Scope::cameras);
    append_scopes(effect.stream_maps, scopes, &Scope::stream_maps);
    m_project.effects.push_back(std::move(effect));
}

// Scope entries (variables, models, …) may follow the effects that use them, so each level is
// read in two sweeps: its own entries first, then its effects and groups.
void Reader::read_scope_children(pugi::xml_node parent, std::vector<Scope>& scopes, const std::string& prefix, int depth) {
    Scope own;
    for (auto child : parent.children()) {
        if (child.type() != pugi::node_element || is_editor_only(child)) continue;
        if (is(child, "RmOpenGLEffect") || is(child, "RmDirectXEffect") || is(child, "RmEffectGroup")) continue;
        if (!read_into_scope(child, own))
            notes().add(m_xml.warning(child, std::string("unknown element <") + child.name() + "> is skipped"));
    }
    scopes.push_back(std::move(own));
    for (auto child : parent.children()) {
        if (is(child, "RmOpenGLEffect")) {
            read_effect(child, scopes, prefix, true);
        } else if (is(child, "RmDirectXEffect")) {
            read_effect(child, scopes, prefix, false);
        } else if (is(child, "RmEffectGroup")) {
            if (depth >= max_group_depth) {
                notes().add(m_xml.warning(child, "effect groups nested deeper than " + std::to_string(max_group_depth) +
                                                     " levels: this group and its effects are skipped"));
                continue;
            }
            read_scope_children(child, scopes, prefix + m_xml.text(child, "NAME") + ".", depth + 1);
        }
    }
    scopes.pop_back();
}

// "RenderMonkey 1.5" … "RenderMonkey 1.82": the XML layout read here is the same across them.
bool known_version(std::string_view version) {
    constexpr std::string_view prefix = "RenderMonkey 1.";
    if (version.substr(0, prefix.size()) != prefix) return false;
    auto minor = version.substr(prefix.size());
    int value = 0;
    auto [end, error] = std::from_chars(minor.data(), minor.data() + minor.size(), value);
    if (error != std::errc{} || end != minor.data() + minor.size() || minor.empty()) return false;
    // 1.5 to 1.82 (minor versions are written 5, 6, 62, 7, 71, 8, 81, 82).
    int scaled = minor.size() == 1 ? value * 10 : value;
    return scaled >= 50 && scaled <= 82;
}

}  // namespace

Expected<EffectProject> read_render_monkey_project(const std::filesystem::path& file) {
    auto xml = XmlDocument::load(file);
    if (!xml) return xml.error();
    auto root = xml->root();
    if (!is(root, "RENDER_MONKEY"))
        return xml->error(root, std::string("expected a RenderMonkey project (root element <RENDER_MONKEY>), found <") +
                                    root.name() + ">");
    auto workspace = root.child("RmEffectWorkspace");
    if (!workspace)
        return xml->error(root, "<RENDER_MONKEY> holds no <RmEffectWorkspace>: nothing to import");
    EffectProject project;
    project.format = ProjectFormat::render_monkey;
    project.file = file;
    project.version = xml->text(workspace, "XML_VERSION");
    if (!known_version(project.version))
        return xml->error(workspace, "unknown RenderMonkey version \"" + project.version +
                                         "\" in XML_VERSION: expected \"RenderMonkey 1.5\" to \"RenderMonkey 1.82\"");
    Reader reader(*xml, project);
    std::vector<Scope> scopes;
    reader.read_scope_children(workspace, scopes, "", 0);
    return project;
}

const Variable* Effect::find_variable(const Pass* pass, const std::string& wanted) const {
    if (pass)
        for (const auto& variable : pass->variables)
            if (variable.name == wanted) return &variable;
    for (const auto& variable : variables)
        if (variable.name == wanted) return &variable;
    return nullptr;
}

const Model* Effect::find_model(const std::string& wanted) const {
    for (const auto& model : models)
        if (model.name == wanted) return &model;
    return nullptr;
}

const Camera* Effect::find_camera(const std::string& wanted) const {
    for (const auto& camera : cameras)
        if (camera.name == wanted) return &camera;
    return nullptr;
}

const StreamMap* Effect::find_stream_map(const std::string& wanted) const {
    for (const auto& map : stream_maps)
        if (map.name == wanted) return &map;
    return nullptr;
}

}  // namespace tamarin::import
