// Reads workspace.toml into a Workspace. Each problem becomes a Diagnostic at the offending
// TOML node; the reader keeps going after one so that it can return the problem nearest the top
// of the file, which is the one the user meets first when reading the manifest.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "workspace/workspace.h"

#include "core/file_access.h"
#include "workspace/cube_face_names.h"
#include "workspace/manifest_limits.h"
#include "workspace/pass_table_reader.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

// gl_LightSource[0..7]: the lights a scene may declare.
constexpr std::size_t k_workspace_max_lights = 8;

struct Pos {
    int line = 0;
    int column = 0;
};

Pos pos_of(const toml::source_region& region) {
    return {static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

const char* type_name(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string: return "string";
        case toml::node_type::integer: return "integer";
        case toml::node_type::floating_point: return "float";
        case toml::node_type::boolean: return "boolean";
        case toml::node_type::table: return "table";
        case toml::node_type::array: return "array";
        case toml::node_type::date: return "date";
        case toml::node_type::time: return "time";
        case toml::node_type::date_time: return "date-time";
        case toml::node_type::none: break;
    }
    return "nothing";
}

// Shortest text that reads back as the same double: "0.1", not "0.100000".
std::string format_number(double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (ec != std::errc{}) return std::to_string(value);
    return std::string(buffer, end);
}

// A number node as the user wrote it, for "got …" in messages.
std::string number_text(const toml::node& node) {
    if (const auto* i = node.as_integer()) return std::to_string(i->get());
    if (const auto* f = node.as_floating_point()) return format_number(f->get());
    return type_name(node);
}

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& word : words) {
        if (!out.empty()) out += ", ";
        out += word;
    }
    return out;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string nearest = nearest_word(word, candidates);
    return nearest.empty() ? std::string{} : "; did you mean '" + nearest + "'?";
}

bool matches(std::string_view text, bool (*allowed)(char)) {
    return !text.empty() && std::all_of(text.begin(), text.end(), allowed);
}

bool plugin_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }
bool name_char(char c) { return plugin_char(c) || (c >= 'A' && c <= 'Z') || c == '-'; }

struct Entry {
    const toml::key* key;
    const toml::node* node;
};

// toml::table is ordered by key; the manifest's own order is what users expect for lists
// (textures, uniforms) and for which unknown key is reported first.
std::vector<Entry> in_file_order(const toml::table& table) {
    std::vector<Entry> entries;
    for (auto&& [key, node] : table) entries.push_back({&key, &node});
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        const Pos pa = pos_of(a.key->source());
        const Pos pb = pos_of(b.key->source());
        return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
    });
    return entries;
}

template <class E>
using Choices = std::initializer_list<std::pair<std::string_view, E>>;

// TOML text of a manifest or a vertices file, its nesting bounded first (toml++ recurses).
Expected<toml::table> parse_toml(const std::string& text, const std::string& file) {
    if (auto nesting = check_manifest_nesting(text, file); !nesting) return nesting.error();
#if TOML_EXCEPTIONS
    try {
        return toml::parse(std::string_view(text), std::string_view(file));
    } catch (const toml::parse_error& e) {
        const Pos at = pos_of(e.source());
        return Diagnostic::error(file, at.line, at.column, "malformed TOML: " + std::string(e.description()));
    }
#else
    toml::parse_result result = toml::parse(std::string_view(text), std::string_view(file));
    if (!result) {
        const Pos at = pos_of(result.error().source());
        return Diagnostic::error(file, at.line, at.column,
                                 "malformed TOML: " + std::string(result.error().description()));
    }
    return std::move(result).table();
#endif
}

class ManifestReader {
public:
    ManifestReader(std::string file, fs::path root) : m_file(std::move(file)), m_root(std::move(root)) {}

    void read(const toml::table& document, Workspace& workspace);

    // The problem nearest the top of the file; problems without a position come last.
    std::optional<Diagnostic> first_error() const {
        const auto key = [](const Diagnostic& d) {
            return std::pair(d.line > 0 ? d.line : INT_MAX, d.column);
        };
        const auto it = std::min_element(m_errors.begin(), m_errors.end(),
            [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
        if (it == m_errors.end()) return std::nullopt;
        return *it;
    }

private:
    SourceLocation location(Pos at) const { return {m_file, at.line, at.column}; }
    void error(Pos at, std::string message) {
        m_errors.push_back(Diagnostic::error(m_file, at.line, at.column, std::move(message)));
    }
    void error(const toml::node& node, std::string message) { error(pos_of(node.source()), std::move(message)); }
    void error(const toml::key& key, std::string message) { error(pos_of(key.source()), std::move(message)); }

    void check_keys(const toml::table& table, const std::string& context,
                    const std::vector<std::string>& known);
    const toml::table* table_value(const toml::node& node, std::string_view key);

    std::optional<std::string> string_value(const toml::node& node, std::string_view key);
    std::optional<bool> boolean_value(const toml::node& node, std::string_view key);
    std::optional<int> integer_in(const toml::node& node, std::string_view key, int low, int high);
    std::optional<double> number_value(const toml::node& node, std::string_view key);
    std::optional<double> positive(const toml::node& node, std::string_view key);
    bool fits_single_precision(const toml::node& node, std::string_view key, double value);
    std::optional<std::vector<double>> numbers(const toml::node& node, std::string_view key,
                                               std::size_t min_count, std::size_t max_count,
                                               bool booleans = false);
    std::optional<glm::dvec3> vec3(const toml::node& node, std::string_view key);
    template <class E>
    std::optional<E> choice(const toml::node& node, std::string_view key, Choices<E> choices);
    std::optional<fs::path> existing_file(const toml::node& node, std::string_view key);
    // A texture or model: inside the workspace or one of its asset folders.
    std::optional<fs::path> existing_asset(const toml::node& node, std::string_view key);
    std::optional<fs::path> existing_path(const toml::node& node, std::string_view key,
                                          const std::vector<fs::path>& assets);
    void read_cube(const toml::node& cube, TextureBinding& binding);
    void read_workspace_table(const toml::table& table, Workspace& workspace);

    void read_scene(const toml::table& table, SceneDesc& scene);
    void read_mesh(const toml::table& table, MeshDesc& mesh);
    void read_inline_mesh(const toml::table& mesh_table, const toml::table& attributes, MeshDesc& mesh);
    void read_vertices_file(const toml::node& node, const fs::path& file, MeshDesc& mesh);
    std::optional<InlineAttribute> read_inline_attribute(const toml::key& key, const toml::node& node);
    void read_transform(const toml::table& table, TransformDesc& transform);
    void read_camera(const toml::table& table, CameraDesc& camera);
    void read_lights(const toml::table& table, SceneDesc& scene);
    void read_light(const toml::table& table, LightDesc& light, const std::string& context);
    void read_material(const toml::table& table, MaterialDesc& material);
    void read_texture_matrices(const toml::table& table, std::vector<TextureMatrixDesc>& matrices);
    std::optional<glm::dvec3> colour(const toml::node& node, std::string_view key);
    void read_techniques(const toml::node& node, std::vector<TechniqueDesc>& techniques);
    bool read_technique(const toml::table& table, TechniqueDesc& technique, const toml::node*& name_node);
    void read_textures(const toml::table& table, std::vector<TextureBinding>& textures);
    void read_texture(const toml::key& key, const toml::node& node, TextureBinding& binding);
    void read_uniforms(const toml::table& table, std::vector<UniformSetting>& uniforms);
    void read_semantics(const toml::table& table, std::vector<SemanticBinding>& semantics);
    void read_widgets(const toml::table& table, std::vector<WidgetSetting>& widgets);
    void read_replay(const toml::table& table, ReplayDesc& replay);
    void read_size(const toml::node& node, ReplayDesc& replay);

    std::string m_file;
    fs::path m_root;
    std::vector<fs::path> m_assets;  // [workspace] assets, read first
    std::vector<std::string> m_inline_attributes;  // [scene.mesh.attributes], for [technique.attributes]
    std::vector<Diagnostic> m_errors;
};

void ManifestReader::check_keys(const toml::table& table, const std::string& context,
                                const std::vector<std::string>& known) {
    for (const auto& [key, node] : in_file_order(table)) {
        const std::string word(key->str());
        if (std::find(known.begin(), known.end(), word) != known.end()) continue;
        std::string hint = suggestion(word, known);
        if (hint.empty()) hint = "; expected one of " + join(known);
        error(*key, "unknown key '" + word + "' " + context + hint);
    }
}

const toml::table* ManifestReader::table_value(const toml::node& node, std::string_view key) {
    if (const auto* table = node.as_table()) return table;
    error(node, "'" + std::string(key) + "' must be a table, got " + type_name(node));
    return nullptr;
}

std::optional<std::string> ManifestReader::string_value(const toml::node& node, std::string_view key) {
    if (const auto* s = node.as_string()) return s->get();
    error(node, "'" + std::string(key) + "' must be a string, got " + type_name(node));
    return std::nullopt;
}

std::optional<bool> ManifestReader::boolean_value(const toml::node& node, std::string_view key) {
    if (const auto* b = node.as_boolean()) return b->get();
    error(node, "'" + std::string(key) + "' must be true or false, got " + type_name(node));
    return std::nullopt;
}

std::optional<int> ManifestReader::integer_in(const toml::node& node, std::string_view key, int low,
                                              int high) {
    const auto* i = node.as_integer();
    if (!i) {
        error(node, "'" + std::string(key) + "' must be an integer, got " + type_name(node));
        return std::nullopt;
    }
    if (i->get() < low || i->get() > high) {
        error(node, "'" + std::string(key) + "' must be in " + std::to_string(low) + ".." +
                        std::to_string(high) + ", got " + std::to_string(i->get()));
        return std::nullopt;
    }
    return static_cast<int>(i->get());
}

std::optional<double> ManifestReader::number_value(const toml::node& node, std::string_view key) {
    std::optional<double> value;
    if (const auto* i = node.as_integer()) value = static_cast<double>(i->get());
    if (const auto* f = node.as_floating_point()) value = f->get();
    if (!value) {
        error(node, "'" + std::string(key) + "' must be a number, got " + type_name(node));
        return std::nullopt;
    }
    // TOML spells inf and nan; neither makes sense anywhere in a scene.
    if (!std::isfinite(*value)) {
        error(node, "'" + std::string(key) + "' must be a finite number, got " + number_text(node));
        return std::nullopt;
    }
    return value;
}

std::optional<double> ManifestReader::positive(const toml::node& node, std::string_view key) {
    const auto value = number_value(node, key);
    if (value && *value <= 0.0) {
        error(node, "'" + std::string(key) + "' must be > 0, got " + number_text(node));
        return std::nullopt;
    }
    if (value && !fits_single_precision(node, key, *value)) return std::nullopt;
    return value;
}

// The scene's numbers reach the GPU as floats: one that is 0 or infinite there (1e-320, 1e300)
// would give a blank frame with nothing said, so it is refused at its line.
bool ManifestReader::fits_single_precision(const toml::node& node, std::string_view key, double value) {
    const double magnitude = std::abs(value);
    if (magnitude == 0.0 || (magnitude >= std::numeric_limits<float>::min() && magnitude <= std::numeric_limits<float>::max()))
        return true;
    error(node, "'" + std::string(key) + "' = " + number_text(node) + " is " +
                    (magnitude > 1.0 ? "infinite" : "zero or denormal") +
                    " in single precision, which the GPU computes in, and the frame would be blank; "
                    "magnitudes from 1.2e-38 to 3.4e38 are representable");
    return false;
}

std::optional<std::vector<double>> ManifestReader::numbers(const toml::node& node, std::string_view key,
                                                           std::size_t min_count, std::size_t max_count,
                                                           bool booleans) {
    std::string expected = "'" + std::string(key) + "' must be an array of " + std::to_string(min_count);
    if (max_count == min_count + 1) expected += " or " + std::to_string(max_count);
    else if (max_count > min_count) expected += " to " + std::to_string(max_count);
    expected += " numbers";

    const auto* array = node.as_array();
    if (!array) {
        error(node, expected + ", got " + type_name(node));
        return std::nullopt;
    }
    if (array->size() < min_count || array->size() > max_count) {
        error(node, expected + ", got " + std::to_string(array->size()));
        return std::nullopt;
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& element = *array->get(i);
        const std::string at = " at element " + std::to_string(i + 1);
        if (const auto* n = element.as_integer()) values.push_back(static_cast<double>(n->get()));
        else if (const auto* f = element.as_floating_point()) values.push_back(f->get());
        else if (const auto* b = element.as_boolean(); b && booleans) values.push_back(b->get() ? 1.0 : 0.0);
        else {
            error(element, expected + "; got " + type_name(element) + at);
            return std::nullopt;
        }
        if (!std::isfinite(values.back())) {
            error(element, expected + "; got " + number_text(element) + at);
            return std::nullopt;
        }
    }
    return values;
}

std::optional<glm::dvec3> ManifestReader::vec3(const toml::node& node, std::string_view key) {
    const auto values = numbers(node, key, 3, 3);
    if (!values) return std::nullopt;
    for (std::size_t i = 0; i < 3; ++i)
        if (!fits_single_precision(*node.as_array()->get(i), key, (*values)[i])) return std::nullopt;
    return glm::dvec3((*values)[0], (*values)[1], (*values)[2]);
}

template <class E>
std::optional<E> ManifestReader::choice(const toml::node& node, std::string_view key, Choices<E> choices) {
    std::vector<std::string> names;
    for (const auto& option : choices) names.emplace_back(option.first);
    const std::string expected = "'" + std::string(key) + "' must be one of " + join(names);
    const auto* s = node.as_string();
    if (!s) {
        error(node, expected + "; got " + type_name(node));
        return std::nullopt;
    }
    for (const auto& [name, value] : choices)
        if (name == s->get()) return value;
    error(node, expected + "; got '" + s->get() + "'" + suggestion(s->get(), names));
    return std::nullopt;
}

std::optional<fs::path> ManifestReader::existing_file(const toml::node& node, std::string_view key) {
    return existing_path(node, key, {});
}

std::optional<fs::path> ManifestReader::existing_asset(const toml::node& node, std::string_view key) {
    return existing_path(node, key, m_assets);
}

std::optional<fs::path> ManifestReader::existing_path(const toml::node& node, std::string_view key,
                                                      const std::vector<fs::path>& assets) {
    const auto relative = string_value(node, key);
    if (!relative) return std::nullopt;
    auto resolved = resolve_asset(m_root, assets, *relative, location(pos_of(node.source())));
    if (!resolved) {
        m_errors.push_back(resolved.error());
        return std::nullopt;
    }
    std::error_code ec;
    const auto status = fs::status(*resolved, ec);
    if (!fs::exists(status)) {
        error(node, "file '" + *relative + "' does not exist");
        return std::nullopt;
    }
    if (fs::is_directory(status)) {
        error(node, "'" + *relative + "' is a folder, not a file");
        return std::nullopt;
    }
    return std::move(resolved).value();
}

void ManifestReader::read(const toml::table& document, Workspace& workspace) {
    check_keys(document, "at the top level", {"workspace", "scene", "technique", "replay"});
    // First: the asset folders decide where the textures and models below are found.
    if (const auto* node = document.get("workspace"))
        if (const auto* table = table_value(*node, "workspace")) read_workspace_table(*table, workspace);
    if (const auto* node = document.get("scene"))
        if (const auto* table = table_value(*node, "scene")) read_scene(*table, workspace.scene);
    if (const auto* node = document.get("technique")) read_techniques(*node, workspace.techniques);
    if (const auto* node = document.get("replay"))
        if (const auto* table = table_value(*node, "replay")) read_replay(*table, workspace.replay);

    // Only worth saying when nothing more precise was found.
    if (workspace.techniques.empty() && m_errors.empty()) {
        const auto* node = document.get("technique");
        error(node ? pos_of(node->source()) : Pos{1, 1},
              "expected at least one [[technique]] with a 'plugin' key");
    }
}

// `assets = ["../shared-media", "~/RenderMonkey/Examples/Media"]`: each relative to the
// workspace folder, absolute, or from the home folder; each must be an existing folder.
void ManifestReader::read_workspace_table(const toml::table& table, Workspace& workspace) {
    check_keys(table, "in [workspace]", {"assets"});
    const auto* node = table.get("assets");
    if (!node) return;
    const auto* array = node->as_array();
    if (!array) {
        error(*node, std::string("'assets' must be an array of folders, e.g. [\"../shared-media\"], got ") +
                         type_name(*node));
        return;
    }
    if (array->size() > 64) {
        error(*node, "'assets' must list at most 64 folders, got " + std::to_string(array->size()));
        return;
    }
    for (const auto& element : *array) {
        const auto text = string_value(element, "assets");
        if (!text) continue;
        if (text->empty() || text->find('\0') != std::string::npos) {
            error(element, "'assets' entries must be folder paths, got '" + *text + "'");
            continue;
        }
        fs::path folder(*text);
        if (*text == "~" || text->rfind("~/", 0) == 0) {
            const char* home = std::getenv("HOME");
            if (!home || !*home) {
                error(element, "'" + *text + "' starts with '~' but HOME is not set");
                continue;
            }
            folder = fs::path(home) / text->substr(std::min<std::size_t>(2, text->size()));
        } else if (folder.is_relative()) {
            folder = m_root / folder;
        }
        std::error_code ec;
        const fs::path canonical = fs::canonical(folder, ec);
        if (ec) {
            error(element, "asset folder '" + *text + "' does not exist (" + folder.lexically_normal().string() + ")");
            continue;
        }
        if (!fs::is_directory(canonical, ec)) {
            error(element, "asset folder '" + *text + "' is a file, not a folder");
            continue;
        }
        m_assets.push_back(canonical);
    }
    workspace.asset_roots = m_assets;
}

void ManifestReader::read_scene(const toml::table& table, SceneDesc& scene) {
    check_keys(table, "in [scene]", {"clear_color", "mesh", "transform", "camera", "light", "lights",
                                     "light_model_ambient", "time_cycle"});
    if (const auto* node = table.get("clear_color")) {
        if (const auto values = numbers(*node, "clear_color", 3, 4))
            scene.clear_color = glm::dvec4((*values)[0], (*values)[1], (*values)[2],
                                           values->size() == 4 ? (*values)[3] : 1.0);
    }
    if (const auto* node = table.get("mesh"))
        if (const auto* t = table_value(*node, "mesh")) read_mesh(*t, scene.mesh);
    if (const auto* node = table.get("transform"))
        if (const auto* t = table_value(*node, "transform")) read_transform(*t, scene.transform);
    if (const auto* node = table.get("camera"))
        if (const auto* t = table_value(*node, "camera")) read_camera(*t, scene.camera);
    read_lights(table, scene);
    if (const auto* node = table.get("light_model_ambient"))
        if (const auto v = colour(*node, "light_model_ambient")) scene.light_model_ambient = *v;
    if (const auto* node = table.get("time_cycle"))
        if (const auto v = positive(*node, "time_cycle")) scene.time_cycle = *v;
}

// [scene.light] is light 0 (what workspaces have always written); [[scene.lights]] lists up to
// eight. Both at once would leave it unclear which is light 0, so that is an error.
void ManifestReader::read_lights(const toml::table& table, SceneDesc& scene) {
    const auto* single = table.get("light");
    const auto* list = table.get("lights");
    if (single && list) {
        error(*list, "[scene.light] and [[scene.lights]] both given: write light 0 as the first [[scene.lights]]");
        return;
    }
    if (single) {
        if (const auto* t = table_value(*single, "light")) {
            LightDesc light;
            read_light(*t, light, "[scene.light]");
            scene.lights.push_back(light);
            scene.single_light = true;
        }
    } else if (list) {
        const auto* array = list->as_array();
        if (!array || !array->is_array_of_tables()) {
            error(*list, "'lights' must be an array of tables ([[scene.lights]]), one per light");
            return;
        }
        if (array->size() > k_workspace_max_lights) {
            error(*list, "[[scene.lights]] lists " + std::to_string(array->size()) + " lights; at most " +
                             std::to_string(k_workspace_max_lights) + " (gl_LightSource[0..7])");
            return;
        }
        for (const auto& element : *array) {
            LightDesc light;
            read_light(*element.as_table(), light, "[[scene.lights]]");
            scene.lights.push_back(light);
        }
    }
    if (!scene.lights.empty()) scene.light = scene.lights.front();
}

// A colour: one number (grey) or three.
std::optional<glm::dvec3> ManifestReader::colour(const toml::node& node, std::string_view key) {
    if (node.is_number()) {
        const auto grey = number_value(node, key);
        return grey ? std::optional(glm::dvec3(*grey)) : std::nullopt;
    }
    const auto values = numbers(node, key, 1, 3);
    if (!values) return std::nullopt;
    if (values->size() == 2) {
        error(node, "'" + std::string(key) + "' must be a number or an array of 3 numbers, got 2 numbers");
        return std::nullopt;
    }
    if (values->size() == 1) return glm::dvec3((*values)[0]);
    return glm::dvec3((*values)[0], (*values)[1], (*values)[2]);
}

void ManifestReader::read_light(const toml::table& table, LightDesc& light, const std::string& context) {
    check_keys(table, "in " + context, {"type", "space", "position", "direction", "ambient", "diffuse", "specular",
                                        "attenuation", "spot_direction", "spot_exponent", "spot_cutoff"});
    light.where = location(pos_of(table.source()));
    if (const auto* node = table.get("type")) {
        const Choices<LightKind> kinds = {{"point", LightKind::point},
                                          {"directional", LightKind::directional},
                                          {"spot", LightKind::spot}};
        if (const auto v = choice(*node, "type", kinds)) light.kind = *v;
    }
    if (light.kind == LightKind::spot) light.spot_cutoff = 30.0;
    if (const auto* node = table.get("space")) {
        const Choices<LightSpace> spaces = {{"world", LightSpace::world}, {"eye", LightSpace::eye}};
        if (const auto v = choice(*node, "space", spaces)) light.space = *v;
    }
    const auto* position = table.get("position");
    const auto* direction = table.get("direction");
    if (position && direction)
        error(*direction, "a light has a 'position' (point, spot) or a 'direction' (directional), not both");
    else if (direction && light.kind != LightKind::directional)
        error(*direction, "'direction' is for type = \"directional\"; a point or spot light has a 'position'");
    else if (position && light.kind == LightKind::directional)
        error(*position, "a directional light has a 'direction' (towards the light), not a 'position'");
    if (position)
        if (const auto v = vec3(*position, "position")) light.position = *v;
    if (direction)
        if (const auto v = vec3(*direction, "direction")) {
            if (glm::dot(*v, *v) == 0.0) error(*direction, "'direction' must not be [0, 0, 0]");
            else light.position = *v;
        }
    if (light.kind == LightKind::directional && !direction && light.space == LightSpace::eye)
        light.position = {0.0, 0.0, 1.0};  // GL's default light: towards the viewer
    if (const auto* node = table.get("ambient"))
        if (const auto v = colour(*node, "ambient")) light.ambient = *v;
    if (const auto* node = table.get("diffuse"))
        if (const auto v = colour(*node, "diffuse")) light.diffuse = *v;
    if (const auto* node = table.get("specular"))
        if (const auto v = colour(*node, "specular")) light.specular = *v;
    if (const auto* node = table.get("attenuation")) {
        if (const auto v = vec3(*node, "attenuation")) {
            if (v->x < 0 || v->y < 0 || v->z < 0 || (v->x == 0 && v->y == 0 && v->z == 0))
                error(*node, "'attenuation' is [constant, linear, quadratic], each at least 0 and not all 0");
            else light.attenuation = *v;
        }
    }
    const bool spot = light.kind == LightKind::spot;
    for (const char* key : {"spot_direction", "spot_exponent", "spot_cutoff"})
        if (const auto* node = table.get(key); node && !spot)
            error(*node, "'" + std::string(key) + "' is for type = \"spot\"");
    if (const auto* node = table.get("spot_direction"); node && spot)
        if (const auto v = vec3(*node, "spot_direction")) {
            if (glm::dot(*v, *v) == 0.0) error(*node, "'spot_direction' must not be [0, 0, 0]");
            else light.spot_direction = *v;
        }
    if (const auto* node = table.get("spot_exponent"); node && spot)
        if (const auto v = number_value(*node, "spot_exponent")) {
            if (*v < 0 || *v > 128) error(*node, "'spot_exponent' must be in [0, 128] (GL's range)");
            else light.spot_exponent = *v;
        }
    if (const auto* node = table.get("spot_cutoff"); node && spot)
        if (const auto v = number_value(*node, "spot_cutoff")) {
            if (!(*v >= 0 && *v <= 90)) error(*node, "'spot_cutoff' must be in [0, 90] degrees (GL's range for a spot)");
            else light.spot_cutoff = *v;
        }
}

// [technique.texture_matrices]: unit = [[c0], [c1], [c2], [c3]] (a 4×4 by columns) or
// unit = { scale = [2, 2], offset = [0.5, 0], rotate = 30, scroll = [0.1, 0], spin = 45 }.
void ManifestReader::read_texture_matrices(const toml::table& table, std::vector<TextureMatrixDesc>& matrices) {
    for (const auto& [key, node] : table) {
        TextureMatrixDesc desc;
        desc.where = location(pos_of(key.source()));
        const std::string name(key.str());
        const bool digits = !name.empty() && name.size() <= 2 && std::all_of(name.begin(), name.end(), [](unsigned char ch) { return std::isdigit(ch) != 0; });
        if (!digits || std::stoi(name) > 7) {
            error(key, "texture_matrices: '" + name + "' is not a texture unit; expected 0 to 7 (gl_TextureMatrix[0..7])");
            continue;
        }
        desc.unit = static_cast<unsigned>(std::stoi(name));
        if (node.is_array()) {
            const auto* columns = node.as_array();
            bool ok = columns->size() == 4;
            glm::dmat4 m(1.0);
            for (std::size_t c = 0; ok && c < 4; ++c) {
                const auto column = numbers(*columns->get(c), name, 4, 4);
                if (!column) {
                    ok = false;
                    break;
                }
                for (int r = 0; r < 4; ++r) m[static_cast<int>(c)][r] = (*column)[static_cast<std::size_t>(r)];
            }
            if (!ok) {
                error(node, "texture_matrices." + name + ": expected a 4x4 matrix as 4 columns of 4 numbers "
                            "([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) or a table "
                            "{ scale, offset, rotate, scroll, spin }");
                continue;
            }
            desc.matrix = m;
        } else if (const auto* t = table_value(node, name)) {
            check_keys(*t, "in texture_matrices." + name, {"scale", "offset", "rotate", "scroll", "spin"});
            const auto st = [&](const char* k, glm::dvec3& out) {
                if (const auto* v = t->get(k))
                    if (const auto values = numbers(*v, k, 2, 3))
                        out = glm::dvec3((*values)[0], (*values)[1], values->size() == 3 ? (*values)[2] : out.z);
            };
            st("scale", desc.scale);
            st("offset", desc.offset);
            st("scroll", desc.scroll);
            if (const auto* v = t->get("rotate"))
                if (const auto x = number_value(*v, "rotate")) desc.rotate = *x;
            if (const auto* v = t->get("spin"))
                if (const auto x = number_value(*v, "spin")) desc.spin = *x;
        } else {
            continue;
        }
        matrices.push_back(desc);
    }
}

void ManifestReader::read_material(const toml::table& table, MaterialDesc& material) {
    check_keys(table, "in [technique.material]", {"ambient", "diffuse", "specular", "shininess"});
    material.declared = true;
    if (const auto* node = table.get("ambient"))
        if (const auto v = colour(*node, "ambient")) material.ambient = *v;
    if (const auto* node = table.get("diffuse"))
        if (const auto v = colour(*node, "diffuse")) material.diffuse = *v;
    if (const auto* node = table.get("specular"))
        if (const auto v = colour(*node, "specular")) material.specular = *v;
    if (const auto* node = table.get("shininess")) {
        if (const auto v = number_value(*node, "shininess")) {
            // GL's fixed-function limit; larger exponents belong to the hard cases, not manifests.
            if (*v < 0.0 || *v > 128.0)
                error(*node, "'shininess' must be in [0, 128], got " + format_number(*v));
            else material.shininess = *v;
        }
    }
}

// Enough for any mesh a GPU can draw in one go, small enough that vertex counts stay in int.
constexpr int max_mesh_divisions = 65536;
// About 200 MB of vertex data at most: far more than any analytic built-in needs.
constexpr long long k_max_mesh_vertices = 1ll << 22;

void ManifestReader::read_mesh(const toml::table& table, MeshDesc& mesh) {
    check_keys(table, "in [scene.mesh]", {"kind", "segments", "rings", "radius", "minor_radius", "file", "name",
                                          "normalize", "attributes", "indices", "primitive", "vertices"});
    if (const auto* node = table.get("vertices")) {
        // The same vertices in a file of their own: primitive, indices and [attributes].
        for (const char* other : {"kind", "segments", "rings", "radius", "minor_radius", "file", "name", "normalize",
                                  "attributes", "indices", "primitive"})
            if (const auto* n = table.get(other))
                error(*n, "'" + std::string(other) + "' does not apply with a 'vertices' file (which holds the primitive, "
                          "indices and attributes); remove one of them");
        mesh.where = location(pos_of(node->source()));
        if (const auto file = existing_asset(*node, "vertices")) read_vertices_file(*node, *file, mesh);
        return;
    }
    if (const auto* node = table.get("attributes")) {
        // Vertices of the workspace's own replace the built-in kinds and model files.
        for (const char* other : {"kind", "segments", "rings", "radius", "minor_radius", "file", "name", "normalize"})
            if (const auto* n = table.get(other))
                error(*n, "'" + std::string(other) + "' does not apply to vertices given in [scene.mesh.attributes]; "
                          "remove one of them");
        mesh.where = location(pos_of(node->source()));
        if (const auto* t = table_value(*node, "attributes")) read_inline_mesh(table, *t, mesh);
        return;
    }
    for (const char* inline_only : {"indices", "primitive"})
        if (const auto* n = table.get(inline_only))
            error(*n, "'" + std::string(inline_only) + "' only applies to vertices given in [scene.mesh.attributes] "
                      "(built-in kinds and model files are triangle lists)");
    if (const auto* node = table.get("file")) {
        // A model replaces the built-in kinds; their parameters would be silently ignored.
        for (const char* other : {"kind", "segments", "rings", "radius", "minor_radius"})
            if (const auto* n = table.get(other))
                error(*n, "'" + std::string(other) + "' does not apply to a model 'file'; remove one of them");
        mesh.where = location(pos_of(node->source()));
        mesh.file = existing_asset(*node, "file");
        mesh.read_roots = {m_root};
        mesh.read_roots.insert(mesh.read_roots.end(), m_assets.begin(), m_assets.end());
    } else {
        for (const char* model_only : {"name", "normalize"})
            if (const auto* n = table.get(model_only))
                error(*n, "'" + std::string(model_only) + "' only applies to a model 'file'");
    }
    if (const auto* node = table.get("name")) {
        if (const auto v = string_value(*node, "name")) {
            if (v->empty()) error(*node, "'name' must name a mesh or node of the model, got an empty string");
            else mesh.select = *v;
        }
    }
    if (const auto* node = table.get("normalize"))
        if (const auto v = boolean_value(*node, "normalize")) mesh.normalize = *v;
    if (const auto* node = table.get("kind")) {
        const Choices<MeshKind> kinds = {{"plane", MeshKind::plane},
                                         {"cube", MeshKind::cube},
                                         {"uv_sphere", MeshKind::uv_sphere},
                                         {"torus", MeshKind::torus},
                                         {"fullscreen", MeshKind::fullscreen},
                                         {"fullscreen_quad", MeshKind::fullscreen_quad}};
        if (const auto kind = choice(*node, "kind", kinds)) mesh.kind = *kind;
    }
    if (const auto* node = table.get("segments"))
        if (const auto v = integer_in(*node, "segments", 3, max_mesh_divisions)) mesh.segments = *v;
    if (const auto* node = table.get("rings"))
        if (const auto v = integer_in(*node, "rings", 2, max_mesh_divisions)) mesh.rings = *v;
    if (const auto* node = table.get("radius"))
        if (const auto v = positive(*node, "radius")) mesh.radius = *v;
    if (const auto* node = table.get("minor_radius"))
        if (const auto v = positive(*node, "minor_radius")) mesh.minor_radius = *v;
    // Each side alone may be large; their product is what gets allocated (65536² vertices was
    // a 206 GB allocation that aborted the process).
    const long long vertices = (static_cast<long long>(mesh.segments) + 1) * (static_cast<long long>(mesh.rings) + 1);
    if (vertices > k_max_mesh_vertices) {
        const toml::node* at = table.get("segments") ? table.get("segments") : table.get("rings");
        const Pos where = at ? pos_of(at->source()) : pos_of(table.source());
        error(where, "a mesh of " + std::to_string(mesh.segments) + " segments and " + std::to_string(mesh.rings) +
                         " rings has " + std::to_string(vertices) + " vertices, over the limit of " +
                         std::to_string(k_max_mesh_vertices) + " (segments+1)*(rings+1)");
    }
}

// At most GL's guaranteed number of vertex attributes (GL_MAX_VERTEX_ATTRIBS ≥ 16).
constexpr std::size_t k_max_inline_attributes = 16;

bool identifier_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool identifier_char(char c) { return identifier_start(c) || (c >= '0' && c <= '9'); }

// `name = { type = "vec3", data = [x, y, z, x, y, z, …] }`, the data flat or one array per
// vertex ([[x, y, z], …]); integer types take integers in their type's range.
std::optional<InlineAttribute> ManifestReader::read_inline_attribute(const toml::key& key, const toml::node& node) {
    InlineAttribute attribute;
    attribute.name = std::string(key.str());
    attribute.where = location(pos_of(key.source()));
    const std::string& name = attribute.name;
    if (!identifier_start(name.empty() ? '0' : name[0]) || !matches(name, identifier_char) || name.rfind("gl_", 0) == 0) {
        error(key, "'" + name + "' is not a vertex input name: expected a GLSL identifier (letters, digits, '_', "
                   "not starting with a digit or 'gl_'), the name of the shader's 'in' variable");
        return std::nullopt;
    }
    const auto* t = node.as_table();
    if (!t) {
        error(node, "attribute '" + name + "' must be a table { type = \"vec3\", data = [...] }, got " + type_name(node));
        return std::nullopt;
    }
    check_keys(*t, "in attribute '" + name + "'", {"type", "data"});
    const auto* type_node = t->get("type");
    const auto* data_node = t->get("data");
    if (!type_node || !data_node) {
        error(node, "attribute '" + name + "' needs a 'type' (float, vec2…4, int, ivec2…4, uint, uvec2…4) and its 'data'");
        return std::nullopt;
    }
    const Choices<AttributeType> types = {
        {"float", {AttributeScalar::f32, 1}}, {"vec2", {AttributeScalar::f32, 2}},
        {"vec3", {AttributeScalar::f32, 3}},  {"vec4", {AttributeScalar::f32, 4}},
        {"int", {AttributeScalar::i32, 1}},   {"ivec2", {AttributeScalar::i32, 2}},
        {"ivec3", {AttributeScalar::i32, 3}}, {"ivec4", {AttributeScalar::i32, 4}},
        {"uint", {AttributeScalar::u32, 1}},  {"uvec2", {AttributeScalar::u32, 2}},
        {"uvec3", {AttributeScalar::u32, 3}}, {"uvec4", {AttributeScalar::u32, 4}}};
    const auto type = choice(*type_node, "type", types);
    if (!type) return std::nullopt;
    attribute.type = *type;
    const auto* data = data_node->as_array();
    if (!data || data->empty()) {
        error(*data_node, "'data' of attribute '" + name + "' must be a non-empty array of numbers, got " +
                              (data ? std::string("an empty array") : std::string(type_name(*data_node))));
        return std::nullopt;
    }
    const std::string type_text = attribute_type_name(attribute.type);
    const bool integer = attribute.type.scalar != AttributeScalar::f32;
    const long long low = attribute.type.scalar == AttributeScalar::i32 ? INT32_MIN : 0;
    const long long high = attribute.type.scalar == AttributeScalar::i32 ? INT32_MAX : UINT32_MAX;
    const auto component = [&](const toml::node& element) -> bool {
        if (integer) {
            const auto* i = element.as_integer();
            if (!i || i->get() < low || i->get() > high) {
                error(element, "'data' of attribute '" + name + "' (" + type_text + ") must hold integers in " +
                                   std::to_string(low) + ".." + std::to_string(high) + ", got " +
                                   (i ? std::to_string(i->get()) : std::string(type_name(element))));
                return false;
            }
            attribute.values.push_back(static_cast<double>(i->get()));  // exact: |value| < 2^53
            return true;
        }
        const auto v = number_value(element, "data");
        if (v) attribute.values.push_back(*v);
        return v.has_value();
    };
    const auto components = static_cast<std::size_t>(attribute.type.components);
    for (std::size_t e = 0; e < data->size(); ++e) {
        const toml::node& element = *data->get(e);
        if (const auto* vertex = element.as_array()) {
            if (vertex->size() != components) {
                error(element, "vertex " + std::to_string(e) + " of attribute '" + name + "' has " +
                                   std::to_string(vertex->size()) + " numbers; a " + type_text + " has " +
                                   std::to_string(components));
                return std::nullopt;
            }
            for (const auto& c : *vertex)
                if (!component(c)) return std::nullopt;
        } else if (!component(element)) {
            return std::nullopt;
        }
        if (attribute.values.size() / components > static_cast<std::size_t>(k_max_mesh_vertices)) {
            error(*data_node, "attribute '" + name + "' has more than " + std::to_string(k_max_mesh_vertices) +
                                  " vertices, the limit of a mesh");
            return std::nullopt;
        }
    }
    if (attribute.values.size() % components != 0) {
        error(*data_node, "'data' of attribute '" + name + "' has " + std::to_string(attribute.values.size()) +
                              " numbers, not a multiple of " + std::to_string(components) + " (one " + type_text +
                              " per vertex)");
        return std::nullopt;
    }
    return attribute;
}

// `vertices = "quad.toml"`: a TOML file with `primitive`, `indices` and an [attributes] table,
// read as [scene.mesh] reads them inline, its errors at its own lines.
void ManifestReader::read_vertices_file(const toml::node& node, const fs::path& file, MeshDesc& mesh) {
    std::vector<fs::path> roots{m_root};
    roots.insert(roots.end(), m_assets.begin(), m_assets.end());
    auto contents = read_file_contents(file, FileLimits{k_max_manifest_bytes, roots});
    if (!contents) {
        error(node, "cannot read the vertices file: " + contents.error().message);
        return;
    }
    auto document = parse_toml(*contents, file.string());
    if (!document) {
        m_errors.push_back(document.error());
        return;
    }
    mesh.vertices_file = file;
    ManifestReader inner(file.string(), m_root);
    inner.m_assets = m_assets;
    inner.check_keys(*document, "in a vertices file", {"primitive", "indices", "attributes"});
    if (const auto* attributes = document->get("attributes")) {
        if (const auto* t = inner.table_value(*attributes, "attributes")) inner.read_inline_mesh(*document, *t, mesh);
    } else {
        inner.error(Pos{1, 1}, "a vertices file needs an [attributes] table, e.g. a_position = { type = \"vec3\", "
                               "data = [...] }");
    }
    m_errors.insert(m_errors.end(), inner.m_errors.begin(), inner.m_errors.end());
    m_inline_attributes = inner.m_inline_attributes;
}

// Vertices as data: [scene.mesh.attributes], and in [scene.mesh] the optional `indices` and the
// `primitive` (default "triangles"). Every count that GL would silently truncate or read past
// is an error here, with the line of the value that breaks it.
void ManifestReader::read_inline_mesh(const toml::table& mesh_table, const toml::table& attributes, MeshDesc& mesh) {
    const auto entries = in_file_order(attributes);
    if (entries.empty()) {
        error(attributes, "[scene.mesh.attributes] lists no attributes; give at least one, e.g. "
                          "a_position = { type = \"vec3\", data = [...] }");
        return;
    }
    if (entries.size() > k_max_inline_attributes) {
        error(*entries[k_max_inline_attributes].key, "[scene.mesh.attributes] lists " + std::to_string(entries.size()) +
                                                         " attributes; at most " + std::to_string(k_max_inline_attributes) +
                                                         " (GL_MAX_VERTEX_ATTRIBS)");
        return;
    }
    bool complete = true;
    for (const auto& entry : entries) {
        auto attribute = read_inline_attribute(*entry.key, *entry.node);
        if (!attribute) {
            complete = false;
            continue;
        }
        m_inline_attributes.push_back(attribute->name);
        mesh.attributes.push_back(std::move(*attribute));
    }
    if (const auto* node = mesh_table.get("primitive")) {
        const Choices<Primitive> primitives = {
            {"points", Primitive::points},         {"lines", Primitive::lines},
            {"line_strip", Primitive::line_strip}, {"line_loop", Primitive::line_loop},
            {"triangles", Primitive::triangles},   {"triangle_strip", Primitive::triangle_strip},
            {"triangle_fan", Primitive::triangle_fan}};
        if (const auto v = choice(*node, "primitive", primitives)) mesh.primitive = *v;
        else complete = false;
    }
    if (!complete) return;

    const InlineAttribute& first = mesh.attributes.front();
    const std::size_t vertices = first.values.size() / static_cast<std::size_t>(first.type.components);
    for (const auto& a : mesh.attributes) {
        const std::size_t count = a.values.size() / static_cast<std::size_t>(a.type.components);
        if (count != vertices) {
            error(Pos{a.where.line, a.where.column},
                  "attribute '" + a.name + "' has " + std::to_string(count) + " vertices but '" + first.name + "' has " +
                      std::to_string(vertices) + "; every attribute gives one value per vertex");
            return;
        }
    }
    const toml::node* indices_node = mesh_table.get("indices");
    if (indices_node) {
        const auto* array = indices_node->as_array();
        if (!array || array->empty()) {
            error(*indices_node, std::string("'indices' must be a non-empty array of vertex numbers (from 0), got ") +
                                     (array ? "an empty array" : type_name(*indices_node)));
            return;
        }
        if (array->size() > static_cast<std::size_t>(k_max_mesh_vertices) * 4) {
            error(*indices_node, "'indices' has " + std::to_string(array->size()) + " entries; the limit is " +
                                     std::to_string(k_max_mesh_vertices * 4));
            return;
        }
        for (std::size_t e = 0; e < array->size(); ++e) {
            const toml::node& element = *array->get(e);
            const auto* i = element.as_integer();
            if (!i || i->get() < 0 || static_cast<unsigned long long>(i->get()) >= vertices) {
                error(element, "index " + (i ? std::to_string(i->get()) : std::string(type_name(element))) +
                                   " at element " + std::to_string(e + 1) + " is out of range: the mesh has " +
                                   std::to_string(vertices) + " vertices, numbered 0.." + std::to_string(vertices - 1));
                return;
            }
            mesh.indices.push_back(static_cast<std::uint32_t>(i->get()));
        }
    }
    // GL draws nothing, or drops the last vertices, for counts that do not fit the primitive.
    const std::size_t count = indices_node ? mesh.indices.size() : vertices;
    std::size_t minimum = 1, multiple = 1;
    const char* primitive_name = "points";
    switch (mesh.primitive) {
        case Primitive::points: break;
        case Primitive::lines: minimum = 2, multiple = 2, primitive_name = "lines"; break;
        case Primitive::line_strip: minimum = 2, primitive_name = "line_strip"; break;
        case Primitive::line_loop: minimum = 2, primitive_name = "line_loop"; break;
        case Primitive::triangles: minimum = 3, multiple = 3, primitive_name = "triangles"; break;
        case Primitive::triangle_strip: minimum = 3, primitive_name = "triangle_strip"; break;
        case Primitive::triangle_fan: minimum = 3, primitive_name = "triangle_fan"; break;
    }
    if (count < minimum || count % multiple != 0) {
        const toml::node* at = indices_node ? indices_node : mesh_table.get("primitive");
        const Pos where = at ? pos_of(at->source()) : Pos{first.where.line, first.where.column};
        error(where, std::string("primitive '") + primitive_name + "' needs " +
                         (multiple > 1 ? "a multiple of " + std::to_string(multiple) : "at least " + std::to_string(minimum)) +
                         (indices_node ? " indices" : " vertices") + ", got " + std::to_string(count));
    }
}

void ManifestReader::read_transform(const toml::table& table, TransformDesc& transform) {
    check_keys(table, "in [scene.transform]", {"translate", "rotate", "scale", "spin"});
    if (const auto* node = table.get("translate"))
        if (const auto v = vec3(*node, "translate")) transform.translate = *v;
    if (const auto* node = table.get("rotate"))
        if (const auto v = vec3(*node, "rotate")) transform.rotate_degrees = *v;
    if (const auto* node = table.get("scale")) {
        if (const auto v = vec3(*node, "scale")) {
            // A zero scale flattens the mesh and makes the normal matrix singular.
            bool nonzero = true;
            for (glm::length_t i = 0; i < 3 && nonzero; ++i) {
                if ((*v)[i] != 0.0) continue;
                error(*node->as_array()->get(static_cast<std::size_t>(i)),
                      "'scale' components must be nonzero; got 0 at element " + std::to_string(i + 1));
                nonzero = false;
            }
            if (nonzero) transform.scale = *v;
        }
    }
    if (const auto* node = table.get("spin"))
        if (const auto v = vec3(*node, "spin")) transform.spin_degrees_per_second = *v;
}

void ManifestReader::read_camera(const toml::table& table, CameraDesc& camera) {
    check_keys(table, "in [scene.camera]",
               {"eye", "target", "up", "projection", "fov_y", "ortho", "near", "far", "depth", "frame"});
    if (const auto* node = table.get("frame"))
        if (const auto v = boolean_value(*node, "frame")) camera.frame = *v;
    const auto* projection = table.get("projection");
    if (projection) {
        const Choices<Projection> kinds = {{"perspective", Projection::perspective},
                                           {"orthographic", Projection::orthographic}};
        if (const auto v = choice(*projection, "projection", kinds)) camera.projection = *v;
    }
    if (const auto* node = table.get("ortho")) {
        // `ortho` alone means an orthographic camera; with "perspective" it is a contradiction.
        if (projection && camera.projection == Projection::perspective)
            error(*node, "'ortho' is for projection = \"orthographic\"; remove it or change 'projection'");
        camera.projection = Projection::orthographic;
        if (const auto* s = node->as_string()) {
            if (s->get() == "pixels") camera.ortho_pixels = true;
            else error(*node, "'ortho' must be [left, right, bottom, top] or \"pixels\"; got '" + s->get() + "'" +
                                  suggestion(s->get(), {"pixels"}));
        } else if (const auto box = numbers(*node, "ortho", 4, 4)) {
            const glm::dvec4 b((*box)[0], (*box)[1], (*box)[2], (*box)[3]);
            if (b[0] == b[1] || b[2] == b[3])
                error(*node, "'ortho' = [left, right, bottom, top] needs left != right and bottom != top, got [" +
                                 format_number(b[0]) + ", " + format_number(b[1]) + ", " + format_number(b[2]) + ", " +
                                 format_number(b[3]) + "]");
            else camera.ortho = b;
        }
        if (camera.frame && (camera.ortho || camera.ortho_pixels))
            error(*node, "'frame = true' chooses the orthographic box itself; remove 'ortho' or 'frame'");
    }
    const bool orthographic = camera.projection == Projection::orthographic;
    if (const auto* node = table.get("fov_y"); node && orthographic)
        error(*node, "'fov_y' is for a perspective camera; an orthographic one has 'ortho' = [left, right, bottom, top]");
    if (const auto* node = table.get("depth")) {
        const Choices<bool> conventions = {{"reversed", true}, {"standard", false}};
        if (const auto v = choice(*node, "depth", conventions)) camera.reversed_depth = *v;
    }
    const auto* eye = table.get("eye");
    const auto* target = table.get("target");
    const auto* up = table.get("up");
    const auto* near_node = table.get("near");
    const auto* far_node = table.get("far");
    bool valid = true;  // only compare values that were read successfully
    const auto read_vec = [&](const toml::node* node, std::string_view key, glm::dvec3& out) {
        if (!node) return;
        if (const auto v = vec3(*node, key)) out = *v;
        else valid = false;
    };
    read_vec(eye, "eye", camera.eye);
    read_vec(target, "target", camera.target);
    read_vec(up, "up", camera.up);
    if (const auto* node = table.get("fov_y"); node && !orthographic) {
        if (const auto v = number_value(*node, "fov_y")) {
            if (*v > 0.0 && *v < 180.0) camera.fov_y_degrees = *v;
            else error(*node, "'fov_y' must be in (0, 180) degrees, got " + number_text(*node));
        }
    }
    // A perspective divide needs near > 0; an orthographic box may start behind the eye.
    const auto plane = [&](const toml::node& node, std::string_view key) {
        return orthographic ? number_value(node, key) : positive(node, key);
    };
    if (near_node) {
        if (const auto v = plane(*near_node, "near")) camera.near_plane = *v;
        else valid = false;
    }
    if (far_node) {
        if (const auto v = plane(*far_node, "far")) camera.far_plane = *v;
        else valid = false;
    }
    if (!valid) return;

    if (camera.far_plane <= camera.near_plane) {
        if (far_node)
            error(*far_node, "'far' must be greater than 'near' (" + format_number(camera.near_plane) +
                                 "), got " + number_text(*far_node));
        else
            error(*near_node, "'near' must be less than 'far' (" + format_number(camera.far_plane) +
                                  "), got " + number_text(*near_node));
    }
    // Perspective standard depth is 1 − 2·near/d in float at distance d, so beyond about
    // near·2^24 every distance rounds to the far plane and the depth test (less) draws nothing.
    // (Orthographic depth is linear: any near below far resolves.)
    const double distance = glm::length(camera.target - camera.eye);
    if (camera.projection == Projection::perspective && !camera.reversed_depth && near_node &&
        distance > camera.near_plane * 16777216.0)
        error(*near_node, "'near' = " + number_text(*near_node) + " is too small for standard depth at the target's distance (" +
                              format_number(distance) + "): every depth there rounds to the far plane and the frame "
                              "would be blank; raise 'near' to " +
                              format_number(std::pow(10.0, std::ceil(std::log10(distance / 16777216.0)))) +
                              " or more, or set depth = \"reversed\"");
    // A degenerate view would give the renderer a NaN view matrix and a black frame.
    const glm::dvec3 forward = camera.target - camera.eye;
    const toml::node* view_node = target ? target : eye;
    if (glm::length(forward) == 0.0) {
        if (view_node) error(*view_node, "'target' must differ from 'eye'");
    } else if (glm::length(camera.up) == 0.0) {
        if (up) error(*up, "'up' must not be zero");
    } else if (glm::length(glm::cross(glm::normalize(forward), glm::normalize(camera.up))) < 1e-9) {
        const toml::node* at = up ? up : view_node;
        if (at) error(*at, "'up' must not be parallel to the view direction (target - eye)");
    }
}

void ManifestReader::read_techniques(const toml::node& node, std::vector<TechniqueDesc>& techniques) {
    const auto* array = node.as_array();
    // An empty array is left for the "at least one [[technique]]" error in read().
    if (!array || (!array->empty() && !array->is_array_of_tables())) {
        error(node, std::string("'technique' must be an array of tables, written [[technique]]; got ") +
                        type_name(node));
        return;
    }
    std::map<std::string, Pos> names;  // name -> where it was first used
    for (const auto& element : *array) {
        TechniqueDesc technique;
        const toml::node* name_node = nullptr;
        if (!read_technique(*element.as_table(), technique, name_node)) continue;
        const Pos at = pos_of((name_node ? name_node : &element)->source());
        if (const auto [it, fresh] = names.emplace(technique.name, at); !fresh) {
            error(at, "technique name '" + technique.name + "' is already used by the technique at line " +
                          std::to_string(it->second.line) + "; give each technique a unique 'name'");
            continue;
        }
        techniques.push_back(std::move(technique));
    }
}

// False when the technique has no usable plugin or name, so it cannot be kept.
bool ManifestReader::read_technique(const toml::table& table, TechniqueDesc& technique,
                                    const toml::node*& name_node) {
    check_keys(table, "in [[technique]]",
               {"plugin", "name", "vertex", "fragment", "assume_version", "textures", "uniforms",
                "semantics", "material", "attributes", "color", "pass", "target", "widgets", "texture_matrices"});
    technique.where = location(pos_of(table.source()));
    bool usable = true;

    // Passes and targets as data (pass_table.cpp); with passes, the plugin is optional.
    if (const auto* node = table.get("pass")) read_pass_entries(*node, m_file, m_root, m_assets, m_errors, technique.passes);
    if (const auto* node = table.get("target")) read_target_entries(*node, m_file, m_errors, technique.targets);
    if (const auto* node = table.get("color"))
        if (const auto mode = choice<ColorMode>(*node, "color", {{"linear", ColorMode::linear}, {"legacy", ColorMode::legacy}}))
            technique.color = Located<ColorMode>{*mode, location(pos_of(node->source()))};

    const auto* plugin = table.get("plugin");
    if (!plugin && !table.get("pass")) {
        error(table, "[[technique]] is missing the required key 'plugin' (or its passes as [[technique.pass]])");
        usable = false;
    } else if (!plugin) {
        if (!table.get("name")) {
            error(table, "a [[technique]] without a plugin needs a 'name'");
            usable = false;
        }
    } else if (const auto value = string_value(*plugin, "plugin")) {
        if (matches(*value, plugin_char)) technique.plugin = *value;
        else {
            error(*plugin, "'plugin' must be made of lowercase letters, digits and '_' ([a-z0-9_]+), got '" +
                               *value + "'");
            usable = false;
        }
    } else {
        usable = false;
    }
    name_node = table.get("name");
    if (name_node) {
        if (const auto value = string_value(*name_node, "name")) {
            if (matches(*value, name_char)) technique.name = *value;
            else {
                error(*name_node, "'name' must be made of letters, digits, '_' and '-' ([A-Za-z0-9_-]+), got '" +
                                      *value + "'");
                usable = false;
            }
        } else {
            usable = false;
        }
    } else {
        technique.name = technique.plugin;
        name_node = plugin;
    }

    // A file, or several files of one stage linked into one program.
    const auto stage_files = [&](const char* key, std::optional<fs::path>& first, std::vector<fs::path>& extra) {
        const auto* node = table.get(key);
        if (!node) return;
        const auto* array = node->as_array();
        if (!array) {
            first = existing_file(*node, key);
            return;
        }
        if (array->empty() || array->size() > 16) {
            error(*node, "'" + std::string(key) + "' must be a file or an array of 1 to 16 files, got " +
                             std::to_string(array->size()));
            return;
        }
        for (std::size_t i = 0; i < array->size(); ++i) {
            auto file = existing_file(*array->get(i), key);
            if (!file) return;
            if (i == 0) first = std::move(*file);
            else extra.push_back(std::move(*file));
        }
    };
    stage_files("vertex", technique.vertex, technique.extra_vertex);
    stage_files("fragment", technique.fragment, technique.extra_fragment);
    if (const auto* node = table.get("assume_version")) {
        // Every desktop GLSL version; from 150 on with a profile, core when unsaid as GLSL has it.
        static constexpr int k_versions[] = {110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460};
        const std::string expected = "'assume_version' must be a desktop GLSL version (110, 120, 130, 140, 150, "
                                     "330, 400 … 460), optionally with a profile from 150 on: 330 or "
                                     "\"330 compatibility\"";
        std::optional<int64_t> number;
        std::string profile;
        if (node->is_integer()) number = node->value<int64_t>();
        else if (const auto* text = node->as_string()) {
            const std::string s = text->get();
            const std::size_t space = s.find(' ');
            const std::string digits = s.substr(0, space);
            if (!digits.empty() && digits.size() <= 3 && digits.find_first_not_of("0123456789") == std::string::npos)
                number = std::stoll(digits);
            if (space != std::string::npos) profile = s.substr(space + 1);
        }
        if (!number) {
            error(*node, expected + ", got " + (node->is_string() ? "'" + node->value<std::string>().value_or("") + "'"
                                                                  : std::string(type_name(*node))));
        } else if (std::find(std::begin(k_versions), std::end(k_versions), *number) == std::end(k_versions)) {
            error(*node, expected + ", got " + std::to_string(*number));
        } else if (!profile.empty() && profile != "core" && profile != "compatibility") {
            error(*node, "'assume_version': the profile must be 'core' or 'compatibility', got '" + profile + "'");
        } else if (!profile.empty() && *number < 150) {
            error(*node, "'assume_version': GLSL " + std::to_string(*number) +
                             " has no profiles (they start at 150); write " + std::to_string(*number));
        } else {
            technique.assume_version = static_cast<int>(*number);
            technique.assume_compatibility = profile == "compatibility";
        }
    }
    if (const auto* node = table.get("textures"))
        if (const auto* t = table_value(*node, "textures")) read_textures(*t, technique.textures);
    if (const auto* node = table.get("uniforms"))
        if (const auto* t = table_value(*node, "uniforms")) read_uniforms(*t, technique.uniforms);
    if (const auto* node = table.get("semantics"))
        if (const auto* t = table_value(*node, "semantics")) read_semantics(*t, technique.semantics);
    if (const auto* node = table.get("widgets"))
        if (const auto* t = table_value(*node, "widgets")) read_widgets(*t, technique.widgets);
    if (const auto* node = table.get("material"))
        if (const auto* t = table_value(*node, "material")) read_material(*t, technique.material);
    if (const auto* node = table.get("texture_matrices"))
        if (const auto* t = table_value(*node, "texture_matrices")) read_texture_matrices(*t, technique.texture_matrices);
    if (const auto* node = table.get("attributes")) {
        if (const auto* t = table_value(*node, "attributes")) {
            const Choices<std::string_view> streams = {{"position", "position"}, {"normal", "normal"},
                                                       {"tangent", "tangent"},   {"texcoord", "texcoord"},
                                                       {"texcoord0", "texcoord"}, {"color", "color"}};
            for (const auto& [key, value] : in_file_order(*t)) {
                const std::string input(key->str());
                if (input.empty()) {
                    error(*key, "a vertex input name must not be empty");
                    continue;
                }
                // A vertex input may also read an attribute given in [scene.mesh.attributes].
                const auto* s = value->as_string();
                if (s && std::find(m_inline_attributes.begin(), m_inline_attributes.end(), s->get()) != m_inline_attributes.end())
                    technique.attributes[input] = s->get();
                else if (s && !m_inline_attributes.empty()) {
                    std::vector<std::string> names{"position", "normal", "tangent", "texcoord", "color"};
                    names.insert(names.end(), m_inline_attributes.begin(), m_inline_attributes.end());
                    error(*value, "'" + input + "' must name a mesh stream or an attribute of [scene.mesh.attributes] (" +
                                      join(names) + "); got '" + s->get() + "'" + suggestion(s->get(), names));
                } else if (const auto stream = choice(*value, input, streams))
                    technique.attributes[input] = std::string(*stream);
            }
        }
    }
    return usable;
}

void ManifestReader::read_textures(const toml::table& table, std::vector<TextureBinding>& textures) {
    for (const auto& [key, node] : in_file_order(table)) {
        TextureBinding binding;
        read_texture(*key, *node, binding);
        textures.push_back(std::move(binding));
    }
}

void ManifestReader::read_texture(const toml::key& key, const toml::node& node, TextureBinding& binding) {
    binding.sampler = std::string(key.str());
    binding.where = location(pos_of(key.source()));
    const std::string texture = "texture '" + binding.sampler + "'";
    if (binding.sampler.empty()) error(key, "a texture's sampler name must not be empty");

    if (node.is_string()) {
        binding.file = existing_asset(node, binding.sampler);
        return;
    }
    const auto* table = node.as_table();
    if (!table) {
        error(node, texture + " must be a file path or a table such as { file = \"x.png\" } or "
                              "{ generate = \"checker\" }, got " + type_name(node));
        return;
    }
    check_keys(*table, "in " + texture,
               {"file", "cube", "cross", "equirect", "face_size", "generate", "layout", "size", "cells",
                "filter", "wrap", "color", "data", "lod_bias", "anisotropy", "flip_y"});
    const auto* file = table->get("file");
    const auto* cube = table->get("cube");
    const auto* cross = table->get("cross");
    const auto* equirect = table->get("equirect");
    const auto* generate = table->get("generate");
    const auto* size = table->get("size");
    const auto* cells = table->get("cells");
    const auto* layout = table->get("layout");
    const auto* face_size = table->get("face_size");
    int sources = 0;
    for (const auto* n : {file, cube, cross, equirect, generate}) {
        if (!n) continue;
        if (++sources == 2) {  // point at the second source: the one to delete, most likely
            error(*n, texture + " has more than one of 'file', 'cube', 'cross', 'equirect' and 'generate'; keep one");
            return;
        }
    }
    if (sources == 0) {
        error(key, texture + " needs a 'file', 'cube', 'cross', 'equirect' or 'generate' key");
        return;
    }
    // Silently ignoring these would leave the user wondering why the image did not change.
    if (!generate) {
        if (size) error(*size, "'size' only applies to generated textures");
        if (cells) error(*cells, "'cells' only applies to generated textures");
        if (layout) error(*layout, "'layout' only applies to generated textures");
    }
    if (face_size && !equirect && !generate)
        error(*face_size, "'face_size' only applies to 'equirect' and generated cube maps");
    // Six float faces of 8192² are 6 GiB on the CPU before an upload of as much again; 2048²
    // (384 MiB) is past what a shader tool's environment needs.
    constexpr int max_face_size = 2048;
    if (face_size) {
        const auto* n = face_size->as_integer();
        if (n && n->get() > max_face_size)
            error(*face_size, "'face_size' = " + std::to_string(n->get()) + " needs " +
                                  std::to_string(6 * 16 * n->get() / 1024 * n->get() / 1024) +
                                  " MiB for its six float faces; at most " + std::to_string(max_face_size) + " (384 MiB)");
        else if (const auto v = integer_in(*face_size, "face_size", 1, max_face_size))
            binding.face_size = *v;
    }
    if (file) {
        binding.file = existing_asset(*file, "file");
    } else if (cross) {
        binding.cross = existing_asset(*cross, "cross");
    } else if (equirect) {
        binding.equirect = existing_asset(*equirect, "equirect");
    } else if (cube) {
        read_cube(*cube, binding);
    } else {
        const Choices<std::string_view> generators = {
            {"checker", "checker"}, {"gradient", "gradient"}, {"environment", "environment"}};
        if (const auto g = choice(*generate, "generate", generators)) binding.generator = std::string(*g);
        if (layout) {
            const Choices<std::string_view> layouts = {{"cube", "cube"}, {"sphere", "sphere"}, {"equirect", "equirect"}};
            if (binding.generator != "environment" && !binding.generator.empty())
                error(*layout, "'layout' only applies to generate = \"environment\"");
            else if (const auto l = choice(*layout, "layout", layouts)) binding.layout = std::string(*l);
        }
        bool size_ok = true;
        if (size) {
            if (const auto v = integer_in(*size, "size", 1, 4096)) binding.generator_size = *v;
            else size_ok = false;
        }
        if (cells) {
            if (binding.generator != "checker") error(*cells, "'cells' only applies to generate = \"checker\"");
            else if (const auto v = integer_in(*cells, "cells", 1, 4096)) {
                if (size_ok && *v > binding.generator_size)
                    error(*cells, "'cells' must be in 1.." + std::to_string(binding.generator_size) +
                                      " (the size), got " + std::to_string(*v));
                else binding.generator_cells = *v;
            }
        } else if (size_ok && binding.generator_cells > binding.generator_size) {
            binding.generator_cells = binding.generator_size;  // the default 8 must fit a tiny image
        }
    }
    if (const auto* node_filter = table->get("filter")) {
        const Choices<TextureFilter> filters = {{"nearest", TextureFilter::nearest},
                                                {"bilinear", TextureFilter::bilinear},
                                                {"trilinear", TextureFilter::trilinear},
                                                {"anisotropic", TextureFilter::anisotropic}};
        binding.filter = choice(*node_filter, "filter", filters);
    }
    if (const auto* node_wrap = table->get("wrap")) {
        const Choices<TextureWrap> wraps = {{"repeat", TextureWrap::repeat},
                                            {"clamp", TextureWrap::clamp},
                                            {"mirror", TextureWrap::mirror}};
        if (const auto* axes = node_wrap->as_array()) {
            // Per axis: [s, t] or [s, t, r].
            if (axes->size() < 2 || axes->size() > 3) {
                error(*node_wrap, "'wrap' must be one mode or an array of 2 or 3 ([s, t] or [s, t, r]), got " +
                                      std::to_string(axes->size()));
            } else {
                std::optional<TextureWrap>* slots[3] = {&binding.wrap, &binding.wrap_t, &binding.wrap_r};
                for (std::size_t i = 0; i < axes->size(); ++i) *slots[i] = choice(*axes->get(i), "wrap", wraps);
            }
        } else {
            binding.wrap = choice(*node_wrap, "wrap", wraps);
        }
    }
    if (const auto* node_bias = table->get("lod_bias")) {
        // GL clamps the bias to ±GL_MAX_TEXTURE_LOD_BIAS (at least 2, 16 on Mesa); beyond ±16 it
        // is a typo, not a look.
        if (const auto v = number_value(*node_bias, "lod_bias")) {
            if (*v < -16.0 || *v > 16.0) error(*node_bias, "'lod_bias' must be in -16..16, got " + number_text(*node_bias));
            else binding.lod_bias = *v;
        }
    }
    if (const auto* node_aniso = table->get("anisotropy")) {
        if (const auto v = integer_in(*node_aniso, "anisotropy", 1, 16)) {
            if (binding.filter == TextureFilter::nearest || binding.filter == TextureFilter::bilinear)
                error(*node_aniso, "'anisotropy' needs mipmaps: filter \"trilinear\" or \"anisotropic\" (or leave "
                                   "'filter' out)");
            else binding.anisotropy = *v;
        }
    }
    if (const auto* node_flip = table->get("flip_y")) {
        if (const auto v = boolean_value(*node_flip, "flip_y")) {
            if (*v && !file && !generate)
                error(*node_flip, "'flip_y' applies to 2D textures ('file' or 'generate'), not to cube maps");
            else binding.flip_y = *v;
        }
    }
    if (const auto* node_color = table->get("color")) {
        const Choices<TextureColor> colors = {{"srgb", TextureColor::srgb}, {"linear", TextureColor::linear}};
        binding.color = choice(*node_color, "color", colors);
    }
    if (const auto* node_data = table->get("data")) {
        const Choices<TextureData> kinds = {{"color", TextureData::color},
                                            {"normal", TextureData::normal},
                                            {"height", TextureData::height},
                                            {"mask", TextureData::mask}};
        if (const auto v = choice(*node_data, "data", kinds)) binding.data = *v;
    }
}

// `cube` is six files (+X, -X, +Y, -Y, +Z, -Z), one file holding all six (a DDS cube map), a
// folder ("sky/") whose files are named by a face-naming convention, or such a pattern
// ("sky/env_*.png").
void ManifestReader::read_cube(const toml::node& cube, TextureBinding& binding) {
    if (const auto* faces = cube.as_array()) {
        if (faces->size() != 6) {
            error(cube, "'cube' must be an array of 6 image paths (+X, -X, +Y, -Y, +Z, -Z), a DDS cube map, a "
                        "folder (\"sky/\") or a pattern (\"sky/*.png\"), got " + std::to_string(faces->size()) + " entries");
            return;
        }
        for (const auto& face : *faces)
            if (auto path = existing_asset(face, "cube")) binding.cube_faces.push_back(*path);
        if (binding.cube_faces.size() != 6) binding.cube_faces.clear();
        return;
    }
    const auto text = string_value(cube, "cube");
    if (!text) return;
    const std::size_t star = text->find('*');
    const bool pattern = star != std::string::npos;
    if (pattern && (text->find('*', star + 1) != std::string::npos || text->find('/', star) != std::string::npos)) {
        error(cube, "'cube' pattern '" + *text + "' must have one '*', in the file name (\"sky/env_*.png\")");
        return;
    }
    const SourceLocation where = location(pos_of(cube.source()));
    const std::string folder_text = pattern ? fs::path(*text).parent_path().string()
                                            : *text;
    const std::string file_pattern = pattern ? fs::path(*text).filename().string() : "";
    std::error_code ec;
    if (!pattern) {
        auto resolved = resolve_asset(m_root, m_assets, *text, where);
        if (!resolved) {
            m_errors.push_back(resolved.error());
            return;
        }
        if (!fs::is_directory(*resolved, ec)) {
            if (text->back() == '/') {
                error(cube, "cube folder '" + *text + "' does not exist");
                return;
            }
            binding.cube_file = existing_asset(cube, "cube");  // one file: a DDS cube map
            return;
        }
    }
    auto folder = resolve_asset(m_root, m_assets, folder_text.empty() ? "." : folder_text, where);
    if (!folder) {
        m_errors.push_back(folder.error());
        return;
    }
    if (!fs::is_directory(*folder, ec)) {
        error(cube, "cube folder '" + folder_text + "' does not exist");
        return;
    }
    std::vector<std::string> names;
    for (fs::directory_iterator it(*folder, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec) || it->is_symlink(ec)) names.push_back(it->path().filename().string());
    auto faces = match_cube_faces(names, file_pattern, "'" + *text + "'");
    if (!faces) {
        error(cube, faces.error().message);
        return;
    }
    std::string prefix = folder_text.empty() ? "" : folder_text;
    if (!prefix.empty() && prefix.back() != '/') prefix += '/';
    for (const auto& name : *faces) {
        // Each face as if written out: the same confinement (a face symlinked out is refused).
        auto face = resolve_asset(m_root, m_assets, prefix + name, where);
        if (!face) {
            m_errors.push_back(face.error());
            return;
        }
        binding.cube_faces.push_back(*face);
    }
}

void ManifestReader::read_widgets(const toml::table& table, std::vector<WidgetSetting>& widgets) {
    for (const auto& [key, node] : in_file_order(table)) {
        WidgetSetting widget;
        widget.uniform = std::string(key->str());
        widget.where = location(pos_of(key->source()));
        const auto* fields = table_value(*node, widget.uniform);
        if (!fields) continue;
        check_keys(*fields, "in widget '" + widget.uniform + "'", {"color", "min", "max", "step", "log", "hidden"});
        if (const auto* n = fields->get("color")) widget.color = boolean_value(*n, "color");
        if (const auto* n = fields->get("log")) widget.logarithmic = boolean_value(*n, "log");
        if (const auto* n = fields->get("hidden")) widget.hidden = boolean_value(*n, "hidden");
        if (const auto* n = fields->get("min")) widget.min = number_value(*n, "min");
        if (const auto* n = fields->get("max")) widget.max = number_value(*n, "max");
        if (const auto* n = fields->get("step")) widget.step = positive(*n, "step");
        if (widget.min && widget.max && *widget.min > *widget.max) {
            error(*node, "widget '" + widget.uniform + "': expected min <= max, got min " + number_text(*fields->get("min")) +
                             " and max " + number_text(*fields->get("max")));
            continue;
        }
        widgets.push_back(std::move(widget));
    }
}

// A value is a number, a boolean or an array of them, nested to any rectangular shape
// (`Offset = [[-1, -1], [0, -1], …]` for a vec2[9]); the renderer checks the count against the
// GLSL type. A table sets a struct's members (`l = { position = […] }` or `l.position = […]`:
// "l.position"), an array of tables an array of structs ("lights[2].color").
void ManifestReader::read_uniforms(const toml::table& table, std::vector<UniformSetting>& uniforms) {
    constexpr std::size_t k_max_numbers = 65536;  // 4096 elements of a mat4
    std::size_t leaf_depth = 0;  // where the first number was: every number must be as deep
    const auto flatten = [&](const auto& self, const toml::node& node, const std::string& name,
                             std::vector<double>& values, std::vector<std::size_t>& shape,
                             std::size_t depth) -> bool {
        if (const auto* array = node.as_array()) {
            if (!values.empty() && depth >= leaf_depth) {
                error(node, "'" + name + "': the nested arrays must all have the same depth; expected a number here, "
                                         "got an array");
                return false;
            }
            if (array->empty()) {
                error(node, "'" + name + "' must not be an empty array");
                return false;
            }
            if (shape.size() == depth) shape.push_back(array->size());
            else if (shape[depth] != array->size()) {
                error(node, "'" + name + "': the nested arrays must all have the same length; expected " +
                                std::to_string(shape[depth]) + " numbers here, got " + std::to_string(array->size()));
                return false;
            }
            for (std::size_t i = 0; i < array->size(); ++i)
                if (!self(self, *array->get(i), name, values, shape, depth + 1)) return false;
            return true;
        }
        if (values.empty()) leaf_depth = depth;
        if (depth < shape.size() || depth != leaf_depth) {
            error(node, "'" + name + "': the nested arrays must all have the same depth; expected an array here, got " +
                            type_name(node));
            return false;
        }
        double value = 0.0;
        if (const auto* i = node.as_integer()) value = static_cast<double>(i->get());
        else if (const auto* f = node.as_floating_point()) value = f->get();
        else if (const auto* b = node.as_boolean()) value = b->get() ? 1.0 : 0.0;
        else {
            error(node, "'" + name + "' must be a number, a boolean, an array of them (nested for arrays, "
                                     "e.g. [[-1, -1], [0, -1]]) or a table of struct members, got " +
                            type_name(node));
            return false;
        }
        if (!std::isfinite(value)) {
            error(node, "'" + name + "' must hold finite numbers, got " + number_text(node));
            return false;
        }
        if (values.size() == k_max_numbers) {
            error(node, "'" + name + "' has more than " + std::to_string(k_max_numbers) + " numbers");
            return false;
        }
        values.push_back(value);
        return true;
    };
    const auto read = [&](const auto& self, const std::string& name, const toml::key& key,
                          const toml::node& node) -> void {
        if (const auto* members = node.as_table()) {
            for (const auto& [member_key, member] : in_file_order(*members)) {
                if (member_key->str().empty()) {
                    error(*member_key, "a struct member name must not be empty");
                    continue;
                }
                self(self, name + "." + std::string(member_key->str()), *member_key, *member);
            }
            return;
        }
        if (const auto* array = node.as_array(); array && !array->empty() && array->get(0)->is_table()) {
            for (std::size_t i = 0; i < array->size(); ++i) {
                if (!array->get(i)->is_table()) {
                    error(*array->get(i), "'" + name + "' is an array of structs: expected a table of members at element " +
                                              std::to_string(i + 1) + ", got " + type_name(*array->get(i)));
                    return;
                }
                self(self, name + "[" + std::to_string(i) + "]", key, *array->get(i));
            }
            return;
        }
        UniformSetting uniform;
        uniform.name = name;
        uniform.where = location(pos_of(key.source()));
        if (!flatten(flatten, node, name, uniform.values, uniform.shape, 0)) return;
        uniforms.push_back(std::move(uniform));
    };
    for (const auto& [key, node] : in_file_order(table)) {
        if (key->str().empty()) {
            error(*key, "a uniform name must not be empty");
            continue;
        }
        read(read, std::string(key->str()), *key, *node);
    }
}

void ManifestReader::read_semantics(const toml::table& table, std::vector<SemanticBinding>& semantics) {
    for (const auto& [key, node] : in_file_order(table)) {
        SemanticBinding binding;
        binding.uniform = std::string(key->str());
        binding.where = location(pos_of(key->source()));
        if (binding.uniform.empty()) {
            error(*key, "a uniform name must not be empty");
            continue;
        }
        const auto semantic = string_value(*node, binding.uniform);
        if (!semantic) continue;
        if (semantic->empty()) {
            error(*node, "'" + binding.uniform + "' must name a semantic, got an empty string");
            continue;
        }
        binding.semantic = *semantic;
        semantics.push_back(std::move(binding));
    }
}

void ManifestReader::read_replay(const toml::table& table, ReplayDesc& replay) {
    check_keys(table, "in [replay]", {"size", "frames", "time_step", "format", "png_compression", "exr_half", "alpha"});
    if (const auto* node = table.get("alpha"))
        if (const auto v = boolean_value(*node, "alpha")) replay.alpha = *v;
    if (const auto* node = table.get("exr_half"))
        if (const auto v = boolean_value(*node, "exr_half")) replay.exr_half = *v;
    if (const auto* node = table.get("size")) read_size(*node, replay);
    if (const auto* node = table.get("frames"))
        if (const auto v = integer_in(*node, "frames", 1, 100000)) replay.frames = *v;
    if (const auto* node = table.get("time_step"))
        if (const auto v = positive(*node, "time_step")) replay.time_step = *v;
    if (const auto* node = table.get("format")) {
        const Choices<ImageFormat> formats = {{"png", ImageFormat::png}, {"exr", ImageFormat::exr}};
        if (const auto v = choice(*node, "format", formats)) replay.format = *v;
    }
    if (const auto* node = table.get("png_compression"))
        if (const auto v = integer_in(*node, "png_compression", 0, 9)) replay.png_compression = *v;
}

constexpr int max_image_side = 8192;

void ManifestReader::read_size(const toml::node& node, ReplayDesc& replay) {
    const auto side_error = [&](const toml::node& at, const char* side, const std::string& got) {
        error(at, std::string("'size' ") + side + " must be in 1.." + std::to_string(max_image_side) +
                      ", got " + got);
    };
    if (const auto* s = node.as_string()) {
        // "512x384": digits, one 'x', digits.
        const std::string& text = s->get();
        const auto x = text.find('x');
        const auto digits = [](std::string_view part) {
            return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
        };
        const std::string_view view(text);
        if (x == std::string::npos || !digits(view.substr(0, x)) || !digits(view.substr(x + 1))) {
            error(node, "'size' must be \"WIDTHxHEIGHT\" such as \"512x384\", got '" + text + "'");
            return;
        }
        int sides[2] = {0, 0};
        const std::string_view parts[2] = {view.substr(0, x), view.substr(x + 1)};
        const char* names[2] = {"width", "height"};
        for (int i = 0; i < 2; ++i) {
            const auto [end, ec] = std::from_chars(parts[i].data(), parts[i].data() + parts[i].size(), sides[i]);
            if (ec != std::errc{} || sides[i] < 1 || sides[i] > max_image_side) {
                side_error(node, names[i], std::string(parts[i]));
                return;
            }
        }
        replay.width = sides[0];
        replay.height = sides[1];
        return;
    }
    const auto* array = node.as_array();
    if (!array) {
        error(node, std::string("'size' must be [width, height] or \"WIDTHxHEIGHT\", got ") + type_name(node));
        return;
    }
    if (array->size() != 2) {
        error(node, "'size' must be [width, height], got an array of " + std::to_string(array->size()));
        return;
    }
    int sides[2] = {0, 0};
    const char* names[2] = {"width", "height"};
    for (std::size_t i = 0; i < 2; ++i) {
        const toml::node& element = *array->get(i);
        const auto* value = element.as_integer();
        if (!value) {
            error(element, std::string("'size' ") + names[i] + " must be an integer, got " + type_name(element));
            return;
        }
        if (value->get() < 1 || value->get() > max_image_side) {
            side_error(element, names[i], std::to_string(value->get()));
            return;
        }
        sides[i] = static_cast<int>(value->get());
    }
    replay.width = sides[0];
    replay.height = sides[1];
}

}  // namespace

const char* attribute_type_name(AttributeType type) {
    static const char* const names[3][4] = {{"float", "vec2", "vec3", "vec4"},
                                            {"int", "ivec2", "ivec3", "ivec4"},
                                            {"uint", "uvec2", "uvec3", "uvec4"}};
    const int c = std::clamp(type.components, 1, 4) - 1;
    return names[static_cast<int>(type.scalar)][c];
}

std::vector<fs::path> Workspace::read_roots() const {
    std::vector<fs::path> roots{root};
    roots.insert(roots.end(), asset_roots.begin(), asset_roots.end());
    return roots;
}

Expected<Workspace> load_workspace(const fs::path& folder_or_manifest) {
    std::error_code ec;
    const auto given_status = fs::status(folder_or_manifest, ec);
    // A folder, or something that is not there and does not look like a .toml file, names the
    // folder; diagnostics then point at folder/workspace.toml.
    const bool names_folder = fs::is_directory(given_status) ||
                              (!fs::exists(given_status) && folder_or_manifest.extension() != ".toml");
    const fs::path manifest = names_folder ? folder_or_manifest / "workspace.toml" : folder_or_manifest;
    const std::string file = manifest.string();

    if (fs::is_directory(manifest, ec))
        return Diagnostic::error(file, 0, 0, "cannot open workspace manifest: it is a folder, not a file");
    if (names_folder && !fs::exists(given_status))
        return Diagnostic::error(file, 0, 0, "cannot open workspace manifest: no such folder '" +
                                                 folder_or_manifest.string() + "'");
    // Only a regular file of sane size: a FIFO would block, a device never end.
    auto contents = read_file_contents(manifest, FileLimits{k_max_manifest_bytes, {}});
    if (!contents) {
        std::string reason = contents.error().message;
        if (reason.rfind("cannot read: ", 0) == 0) reason = reason.substr(13);
        return Diagnostic::error(file, 0, 0, "cannot open workspace manifest: " + reason);
    }
    const std::string text = std::move(*contents);
    // toml++ parses nested tables and dotted keys recursively: parse_toml bounds them first.
    auto parsed = parse_toml(text, file);
    if (!parsed) return parsed.error();
    const toml::table document = std::move(*parsed);

    Workspace workspace;
    fs::path folder = manifest.parent_path();
    if (folder.empty()) folder = ".";
    workspace.root = fs::canonical(folder, ec);
    if (ec) return Diagnostic::error(file, 0, 0, "cannot open workspace folder: " + ec.message());
    workspace.manifest = workspace.root / manifest.filename();
    workspace.name = workspace.root.filename().string();

    ManifestReader reader(file, workspace.root);
    reader.read(document, workspace);
    if (auto problem = reader.first_error()) return std::move(*problem);
    workspace.manifest_text = text;
    return workspace;
}

}  // namespace tamarin
