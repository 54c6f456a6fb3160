// [scene]: its mesh (a built-in kind, a model file, vertices inline or in a file of their
// own), transform, camera and lights; and [technique.material], the other fixed-function block.
//   [SECTION] [scene], lights, material
//   [SECTION] [scene.mesh], inline and file vertices
//   [SECTION] [scene.transform], [scene.camera]
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "manifest/manifest_reader.h"

#include "core/file_access.h"
#include "manifest/manifest_limits.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

// gl_LightSource[0..7]: the lights a scene may declare.
constexpr std::size_t k_workspace_max_lights = 8;

}  // namespace

// [SECTION] [scene], lights, material

void ManifestReader::read_scene(const toml::table& table, SceneDesc& scene) {
    check_keys(table, k_scene_section);
    if (const auto* node = field(table, SceneKey::clear_color)) {
        if (const auto values = numbers(*node, "clear_color", 3, 4))
            scene.clear_color = glm::dvec4((*values)[0], (*values)[1], (*values)[2],
                                           values->size() == 4 ? (*values)[3] : 1.0);
    }
    if (const auto* node = field(table, SceneKey::mesh))
        if (const auto* t = table_value(*node, "mesh")) read_mesh(*t, scene.mesh);
    if (const auto* node = field(table, SceneKey::transform))
        if (const auto* t = table_value(*node, "transform")) read_transform(*t, scene.transform);
    if (const auto* node = field(table, SceneKey::camera))
        if (const auto* t = table_value(*node, "camera")) read_camera(*t, scene.camera);
    read_lights(table, scene);
    if (const auto* node = field(table, SceneKey::light_model_ambient))
        if (const auto v = colour(*node, "light_model_ambient")) scene.light_model_ambient = *v;
    if (const auto* node = field(table, SceneKey::time_cycle))
        if (const auto v = positive(*node, "time_cycle")) scene.time_cycle = *v;
}

// [scene.light] is light 0 (what workspaces have always written); [[scene.lights]] lists up to
// eight. Both at once would leave it unclear which is light 0, so that is an error.
void ManifestReader::read_lights(const toml::table& table, SceneDesc& scene) {
    const auto* single = field(table, SceneKey::light);
    const auto* list = field(table, SceneKey::lights);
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

void ManifestReader::read_light(const toml::table& table, LightDesc& light, const std::string& context) {
    check_keys(table, "in " + context, k_light_section);
    light.where = location(pos_of(table.source()));
    if (const auto* node = field(table, LightKey::type)) {
        const auto& kinds = k_light_kind_names;
        if (const auto v = choice(*node, "type", kinds)) light.kind = *v;
    }
    if (light.kind == LightKind::spot) light.spot_cutoff = 30.0;
    if (const auto* node = field(table, LightKey::space)) {
        const auto& spaces = k_light_space_names;
        if (const auto v = choice(*node, "space", spaces)) light.space = *v;
    }
    const auto* position = field(table, LightKey::position);
    const auto* direction = field(table, LightKey::direction);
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
    if (const auto* node = field(table, LightKey::ambient))
        if (const auto v = colour(*node, "ambient")) light.ambient = *v;
    if (const auto* node = field(table, LightKey::diffuse))
        if (const auto v = colour(*node, "diffuse")) light.diffuse = *v;
    if (const auto* node = field(table, LightKey::specular))
        if (const auto v = colour(*node, "specular")) light.specular = *v;
    if (const auto* node = field(table, LightKey::attenuation)) {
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
    if (const auto* node = field(table, LightKey::spot_direction); node && spot)
        if (const auto v = vec3(*node, "spot_direction")) {
            if (glm::dot(*v, *v) == 0.0) error(*node, "'spot_direction' must not be [0, 0, 0]");
            else light.spot_direction = *v;
        }
    if (const auto* node = field(table, LightKey::spot_exponent); node && spot)
        if (const auto v = number_value(*node, "spot_exponent")) {
            if (*v < 0 || *v > 128) error(*node, "'spot_exponent' must be in [0, 128] (GL's range)");
            else light.spot_exponent = *v;
        }
    if (const auto* node = field(table, LightKey::spot_cutoff); node && spot)
        if (const auto v = number_value(*node, "spot_cutoff")) {
            if (!(*v >= 0 && *v <= 90)) error(*node, "'spot_cutoff' must be in [0, 90] degrees (GL's range for a spot)");
            else light.spot_cutoff = *v;
        }
}


void ManifestReader::read_material(const toml::table& table, MaterialDesc& material) {
    check_keys(table, k_material_section);
    material.declared = true;
    if (const auto* node = field(table, MaterialKey::ambient))
        if (const auto v = colour(*node, "ambient")) material.ambient = *v;
    if (const auto* node = field(table, MaterialKey::diffuse))
        if (const auto v = colour(*node, "diffuse")) material.diffuse = *v;
    if (const auto* node = field(table, MaterialKey::specular))
        if (const auto v = colour(*node, "specular")) material.specular = *v;
    if (const auto* node = field(table, MaterialKey::shininess)) {
        if (const auto v = number_value(*node, "shininess")) {
            // GL's fixed-function limit; larger exponents belong to the hard cases, not manifests.
            if (*v < 0.0 || *v > 128.0)
                error(*node, "'shininess' must be in [0, 128], got " + number_text(*v));
            else material.shininess = *v;
        }
    }
}

// [SECTION] [scene.mesh], inline and file vertices

namespace {

// Enough for any mesh a GPU can draw in one go, small enough that vertex counts stay in int.
constexpr int max_mesh_divisions = 65536;
// About 200 MB of vertex data at most: far more than any analytic built-in needs.
constexpr long long k_max_mesh_vertices = 1ll << 22;

}  // namespace

void ManifestReader::read_mesh(const toml::table& table, MeshDesc& mesh) {
    check_keys(table, k_mesh_section);
    if (const auto* node = field(table, MeshKey::vertices)) {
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
    if (const auto* node = field(table, MeshKey::attributes)) {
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
    if (const auto* node = field(table, MeshKey::file)) {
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
    if (const auto* node = field(table, MeshKey::name)) {
        if (const auto v = string_value(*node, "name")) {
            if (v->empty()) error(*node, "'name' must name a mesh or node of the model, got an empty string");
            else mesh.select = *v;
        }
    }
    if (const auto* node = field(table, MeshKey::normalize))
        if (const auto v = boolean_value(*node, "normalize")) mesh.normalize = *v;
    if (const auto* node = field(table, MeshKey::kind)) {
        const auto& kinds = k_mesh_kind_names;
        if (const auto kind = choice(*node, "kind", kinds)) mesh.kind = *kind;
    }
    if (const auto* node = field(table, MeshKey::segments))
        if (const auto v = integer_in(*node, "segments", 3, max_mesh_divisions)) mesh.segments = *v;
    if (const auto* node = field(table, MeshKey::rings))
        if (const auto v = integer_in(*node, "rings", 2, max_mesh_divisions)) mesh.rings = *v;
    if (const auto* node = field(table, MeshKey::radius))
        if (const auto v = positive(*node, "radius")) mesh.radius = *v;
    if (const auto* node = field(table, MeshKey::minor_radius))
        if (const auto v = positive(*node, "minor_radius")) mesh.minor_radius = *v;
    // Each side alone may be large; their product is what gets allocated (65536² vertices was
    // a 206 GB allocation that aborted the process).
    const long long vertices = (static_cast<long long>(mesh.segments) + 1) * (static_cast<long long>(mesh.rings) + 1);
    if (vertices > k_max_mesh_vertices) {
        const toml::node* at = field(table, MeshKey::segments) ? field(table, MeshKey::segments) : field(table, MeshKey::rings);
        const Pos where = at ? pos_of(at->source()) : pos_of(table.source());
        error(where, "a mesh of " + std::to_string(mesh.segments) + " segments and " + std::to_string(mesh.rings) +
                         " rings has " + std::to_string(vertices) + " vertices, over the limit of " +
                         std::to_string(k_max_mesh_vertices) + " (segments+1)*(rings+1)");
    }
}

namespace {

// At most GL's guaranteed number of vertex attributes (GL_MAX_VERTEX_ATTRIBS ≥ 16).
constexpr std::size_t k_max_inline_attributes = 16;

bool identifier_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool identifier_char(char c) { return identifier_start(c) || (c >= '0' && c <= '9'); }

}  // namespace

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
    check_keys(*t, "in attribute '" + name + "'", k_attribute_section);
    const auto* type_node = field(*t, AttributeKey::type);
    const auto* data_node = field(*t, AttributeKey::data);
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
    inner.check_keys(*document, k_vertices_file_section);
    if (const auto* attributes = field(*document, VerticesFileKey::attributes)) {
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
    if (const auto* node = field(mesh_table, MeshKey::primitive)) {
        const auto& primitives = k_primitive_names;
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
    const toml::node* indices_node = field(mesh_table, MeshKey::indices);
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
        case Primitive::quads: minimum = 4, multiple = 4, primitive_name = "quads"; break;
        case Primitive::quad_strip: minimum = 4, multiple = 2, primitive_name = "quad_strip"; break;
    }
    if (count < minimum || count % multiple != 0) {
        const toml::node* at = indices_node ? indices_node : field(mesh_table, MeshKey::primitive);
        const Pos where = at ? pos_of(at->source()) : Pos{first.where.line, first.where.column};
        // quad_strip: pairs of vertices, at least two pairs.
        const std::string need = multiple > 1 && minimum > multiple
                                     ? "at least " + std::to_string(minimum) + " and a multiple of " + std::to_string(multiple)
                                 : multiple > 1 ? "a multiple of " + std::to_string(multiple)
                                                : "at least " + std::to_string(minimum);
        error(where, std::string("primitive '") + primitive_name + "' needs " + need +
                         (indices_node ? " indices" : " vertices") + ", got " + std::to_string(count));
    }
}

// [SECTION] [scene.transform], [scene.camera]

void ManifestReader::read_transform(const toml::table& table, TransformDesc& transform) {
    check_keys(table, k_transform_section);
    if (const auto* node = field(table, TransformKey::translate))
        if (const auto v = vec3(*node, "translate")) transform.translate = *v;
    if (const auto* node = field(table, TransformKey::rotate))
        if (const auto v = vec3(*node, "rotate")) transform.rotate_degrees = *v;
    if (const auto* node = field(table, TransformKey::scale)) {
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
    if (const auto* node = field(table, TransformKey::spin))
        if (const auto v = vec3(*node, "spin")) transform.spin_degrees_per_second = *v;
}

void ManifestReader::read_camera(const toml::table& table, CameraDesc& camera) {
    check_keys(table, k_camera_section);
    if (const auto* node = field(table, CameraKey::frame))
        if (const auto v = boolean_value(*node, "frame")) camera.frame = *v;
    const auto* projection = field(table, CameraKey::projection);
    if (projection) {
        const auto& kinds = k_projection_names;
        if (const auto v = choice(*projection, "projection", kinds)) camera.projection = *v;
    }
    if (camera.projection == Projection::identity) {
        // Clip space as given: no eye, box or planes to place, so each of them is a contradiction.
        for (const CameraKey key : {CameraKey::eye, CameraKey::target, CameraKey::up, CameraKey::fov_y, CameraKey::ortho,
                                    CameraKey::near, CameraKey::far, CameraKey::frame})
            if (const auto* node = field(table, key))
                error(*node, "'" + std::string(key_text(key)) +
                                 "' does not combine with projection = \"identity\" (the view and the projection are "
                                 "the identity: positions are clip coordinates); remove it or change 'projection'");
        if (const auto* node = field(table, CameraKey::depth)) {
            const Choices<bool> conventions = {{"reversed", true}, {"standard", false}};
            if (const auto v = choice(*node, "depth", conventions)) camera.reversed_depth = *v;
        }
        return;
    }
    if (const auto* node = field(table, CameraKey::ortho)) {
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
                                 number_text(b[0]) + ", " + number_text(b[1]) + ", " + number_text(b[2]) + ", " +
                                 number_text(b[3]) + "]");
            else camera.ortho = b;
        }
        if (camera.frame && (camera.ortho || camera.ortho_pixels))
            error(*node, "'frame = true' chooses the orthographic box itself; remove 'ortho' or 'frame'");
    }
    const bool orthographic = camera.projection == Projection::orthographic;
    if (const auto* node = field(table, CameraKey::fov_y); node && orthographic)
        error(*node, "'fov_y' is for a perspective camera; an orthographic one has 'ortho' = [left, right, bottom, top]");
    if (const auto* node = field(table, CameraKey::depth)) {
        const auto& conventions = k_depth_convention_names;
        if (const auto v = choice(*node, "depth", conventions)) camera.reversed_depth = *v;
    }
    const auto* eye = field(table, CameraKey::eye);
    const auto* target = field(table, CameraKey::target);
    const auto* up = field(table, CameraKey::up);
    const auto* near_node = field(table, CameraKey::near);
    const auto* far_node = field(table, CameraKey::far);
    camera.near_far_given = near_node || far_node;
    bool valid = true;  // only compare values that were read successfully
    const auto read_vec = [&](const toml::node* node, std::string_view key, glm::dvec3& out) {
        if (!node) return;
        if (const auto v = vec3(*node, key)) out = *v;
        else valid = false;
    };
    read_vec(eye, "eye", camera.eye);
    read_vec(target, "target", camera.target);
    read_vec(up, "up", camera.up);
    if (const auto* node = field(table, CameraKey::fov_y); node && !orthographic) {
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
            error(*far_node, "'far' must be greater than 'near' (" + number_text(camera.near_plane) +
                                 "), got " + number_text(*far_node));
        else
            error(*near_node, "'near' must be less than 'far' (" + number_text(camera.far_plane) +
                                  "), got " + number_text(*near_node));
    }
    // Perspective standard depth is 1 − 2·near/d in float at distance d, so beyond about
    // near·2^24 every distance rounds to the far plane and the depth test (less) draws nothing.
    // (Orthographic depth is linear: any near below far resolves.)
    const double distance = glm::length(camera.target - camera.eye);
    if (camera.projection == Projection::perspective && !camera.reversed_depth && near_node &&
        distance > camera.near_plane * 16777216.0)
        error(*near_node, "'near' = " + number_text(*near_node) + " is too small for standard depth at the target's distance (" +
                              number_text(distance) + "): every depth there rounds to the far plane and the frame "
                              "would be blank; raise 'near' to " +
                              number_text(std::pow(10.0, std::ceil(std::log10(distance / 16777216.0)))) +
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

}  // namespace tamarin
