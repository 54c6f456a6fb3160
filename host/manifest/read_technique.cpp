// [[technique]]: its plugin or passes, shaders, textures (files, levels, cube maps, volumes, generated images),
// uniforms, semantics, widgets and texture matrices.
//   [SECTION] [[technique]]
//   [SECTION] [technique.textures] and cube maps
//   [SECTION] [technique.widgets], [technique.uniforms], [technique.semantics]
//   [SECTION] [technique.texture_matrices]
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

#include "manifest/manifest_limits.h"
#include "manifest/manifest_reader.h"

#include "manifest/cube_face_names.h"
#include "manifest/path_guard.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

bool plugin_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }
bool name_char(char c) { return plugin_char(c) || (c >= 'A' && c <= 'Z') || c == '-'; }

}  // namespace

// [SECTION] [[technique]]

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
    check_keys(table, k_technique_section);
    technique.where = location(pos_of(table.source()));
    bool usable = true;

    // Passes and targets as data (pass_table.cpp); with passes, the plugin is optional.
    if (const auto* node = field(table, TechniqueKey::pass)) read_pass_entries(*node, m_file, m_root, m_assets, m_errors, technique.passes);
    if (const auto* node = field(table, TechniqueKey::target)) read_target_entries(*node, m_file, m_errors, technique.targets);
    if (const auto* node = field(table, TechniqueKey::buffer)) read_buffer_entries(*node, m_file, m_root, m_errors, technique.buffers);
    if (const auto* node = field(table, TechniqueKey::color))
        if (const auto mode = choice<ColorMode>(*node, "color", k_color_mode_names))
            technique.color = Located<ColorMode>{*mode, location(pos_of(node->source()))};

    const auto* plugin = field(table, TechniqueKey::plugin);
    if (!plugin && !field(table, TechniqueKey::pass)) {
        error(table, "[[technique]] is missing the required key 'plugin' (or its passes as [[technique.pass]])");
        usable = false;
    } else if (!plugin) {
        if (!field(table, TechniqueKey::name)) {
            error(table, "a [[technique]] without a plugin needs a 'name'");
            usable = false;
        }
    } else if (const auto value = string_value(*plugin, "plugin")) {
        if (value->size() > k_max_technique_name) {
            error(*plugin, "'plugin' is " + std::to_string(value->size()) + " characters long; at most " +
                               std::to_string(k_max_technique_name) + " (it names the plugin's library file)");
            usable = false;
        } else if (matches(*value, plugin_char)) technique.plugin = *value;
        else {
            error(*plugin, "'plugin' must be made of lowercase letters, digits and '_' ([a-z0-9_]+), got '" +
                               *value + "'");
            usable = false;
        }
    } else {
        usable = false;
    }
    name_node = field(table, TechniqueKey::name);
    if (name_node) {
        if (const auto value = string_value(*name_node, "name")) {
            if (value->size() > k_max_technique_name) {
                error(*name_node, "'name' is " + std::to_string(value->size()) + " characters long; at most " +
                                      std::to_string(k_max_technique_name) + " (it names the technique's output folder)");
                usable = false;
            } else if (matches(*value, name_char)) technique.name = *value;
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
    if (const auto* node = field(table, TechniqueKey::assume_version)) {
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
    if (const auto* node = field(table, TechniqueKey::textures))
        if (const auto* t = table_value(*node, "textures")) read_textures(*t, technique.textures);
    if (const auto* node = field(table, TechniqueKey::uniforms))
        if (const auto* t = table_value(*node, "uniforms")) read_uniforms(*t, technique.uniforms);
    if (const auto* node = field(table, TechniqueKey::blocks))
        if (const auto* t = table_value(*node, "blocks"))
            for (const auto& [key, block_node] : in_file_order(*t)) {
                UniformBlockSetting block{std::string(key->str()), location(pos_of(key->source())), {}};
                if (const auto* members = table_value(*block_node, "blocks." + block.block))
                    read_uniforms(*members, block.members);
                technique.blocks.push_back(std::move(block));
            }
    if (const auto* node = field(table, TechniqueKey::semantics))
        if (const auto* t = table_value(*node, "semantics")) read_semantics(*t, technique.semantics);
    if (const auto* node = field(table, TechniqueKey::widgets))
        if (const auto* t = table_value(*node, "widgets")) read_widgets(*t, technique.widgets);
    if (const auto* node = field(table, TechniqueKey::material))
        if (const auto* t = table_value(*node, "material")) read_material(*t, technique.material);
    if (const auto* node = field(table, TechniqueKey::texture_matrices))
        if (const auto* t = table_value(*node, "texture_matrices")) read_texture_matrices(*t, technique.texture_matrices);
    if (const auto* node = field(table, TechniqueKey::attributes)) {
        if (const auto* t = table_value(*node, "attributes")) {
            const Choices<std::string_view> streams = {{"position", "position"}, {"normal", "normal"},
                                                       {"tangent", "tangent"},   {"texcoord", "texcoord"},
                                                       {"texcoord0", "texcoord"}, {"color", "color"},
                                                       {"texcoord1", "texcoord1"}};
            for (const auto& [key, value] : in_file_order(*t)) {
                const std::string input(key->str());
                if (input.empty()) {
                    error(*key, "a vertex input name must not be empty");
                    continue;
                }
                // A constant value, as legacy hosts set tangents with glVertexAttrib3f.
                if (value->is_array()) {
                    if (const auto constant = numbers(*value, input, 1, 4)) technique.constant_attributes[input] = *constant;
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

// [SECTION] [technique.textures] and cube maps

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
        if (auto file = existing_asset(node, binding.sampler)) binding.origin = texture_origin::File{std::move(*file)};
        return;
    }
    const auto* table = node.as_table();
    if (!table) {
        error(node, texture + " must be a file path or a table such as { file = \"x.png\" } or "
                              "{ generate = \"checker\" }, got " + type_name(node));
        return;
    }
    check_keys(*table, "in " + texture, k_texture_section);
    const auto* file = field(*table, TextureKey::file);
    const auto* cube = field(*table, TextureKey::cube);
    const auto* cross = field(*table, TextureKey::cross);
    const auto* equirect = field(*table, TextureKey::equirect);
    const auto* generate = field(*table, TextureKey::generate);
    const auto* levels = field(*table, TextureKey::levels);
    const auto* volume = field(*table, TextureKey::volume);
    const auto* slices = field(*table, TextureKey::slices);
    const auto* size = field(*table, TextureKey::size);
    const auto* cells = field(*table, TextureKey::cells);
    const auto* layout = field(*table, TextureKey::layout);
    const auto* face_size = field(*table, TextureKey::face_size);
    int sources = 0;
    for (const auto* n : {file, levels, cube, cross, equirect, volume, slices, generate}) {
        if (!n) continue;
        if (++sources == 2) {  // point at the second source: the one to delete, most likely
            error(*n, texture + " has more than one of 'file', 'levels', 'cube', 'cross', 'equirect', 'volume', "
                                "'slices' and 'generate'; keep one");
            return;
        }
    }
    if (sources == 0) {
        error(key, texture + " needs a 'file', 'levels', 'cube', 'cross', 'equirect', 'volume', 'slices' or "
                             "'generate' key");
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
        if (auto path = existing_asset(*file, "file")) binding.origin = texture_origin::File{std::move(*path)};
    } else if (cross) {
        if (auto path = existing_asset(*cross, "cross")) binding.origin = texture_origin::Cross{std::move(*path)};
    } else if (equirect) {
        if (auto path = existing_asset(*equirect, "equirect")) binding.origin = texture_origin::Equirect{std::move(*path)};
    } else if (cube) {
        read_cube(*cube, binding);
    } else if (levels) {
        // 16 levels reach 32768², past any image's limit.
        if (auto files = read_numbered_files(*levels, "levels", 0, 16)) binding.origin = texture_origin::Levels{std::move(*files)};
    } else if (volume) {
        if (auto path = existing_asset(*volume, "volume")) binding.origin = texture_origin::VolumeFile{std::move(*path)};
    } else if (slices) {
        if (auto files = read_numbered_files(*slices, "slices", -1, 2048)) binding.origin = texture_origin::Slices{std::move(*files)};
    } else {
        const auto& generators = k_generator_names;
        texture_origin::Generated image;
        const auto generator = choice(*generate, "generate", generators);
        if (generator) image.generator = *generator;
        if (layout) {
            const auto& layouts = k_layout_names;
            if (generator && *generator != TextureGenerator::environment)
                error(*layout, "'layout' only applies to generate = \"environment\"");
            else if (const auto l = choice(*layout, "layout", layouts)) image.layout = *l;
        }
        bool size_ok = true;
        if (generator == TextureGenerator::noise) image.size = 32;  // size³ texels: 32 unless said
        if (size) {
            // A volume is size³ texels: 256 is 64 MiB of RGBA8 already.
            const int largest = generator == TextureGenerator::noise ? 256 : 4096;
            if (const auto v = integer_in(*size, "size", 1, largest)) image.size = *v;
            else size_ok = false;
        }
        if (cells) {
            if (generator != TextureGenerator::checker) error(*cells, "'cells' only applies to generate = \"checker\"");
            else if (const auto v = integer_in(*cells, "cells", 1, 4096)) {
                if (size_ok && *v > image.size)
                    error(*cells, "'cells' must be in 1.." + std::to_string(image.size) +
                                      " (the size), got " + std::to_string(*v));
                else image.cells = *v;
            }
        } else if (size_ok && image.cells > image.size) {
            image.cells = image.size;  // the default 8 must fit a tiny image
        }
        if (generator) binding.origin = image;
    }
    if (const auto* node_filter = field(*table, TextureKey::filter)) {
        const auto& filters = k_filter_names;
        binding.filter = choice(*node_filter, "filter", filters);
    }
    if (const auto* node_wrap = field(*table, TextureKey::wrap)) {
        const auto& wraps = k_wrap_names;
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
    if (const auto* node_bias = field(*table, TextureKey::lod_bias)) {
        // GL clamps the bias to ±GL_MAX_TEXTURE_LOD_BIAS (at least 2, 16 on Mesa); beyond ±16 it
        // is a typo, not a look.
        if (const auto v = number_value(*node_bias, "lod_bias")) {
            if (*v < -16.0 || *v > 16.0) error(*node_bias, "'lod_bias' must be in -16..16, got " + number_text(*node_bias));
            else binding.lod_bias = *v;
        }
    }
    if (const auto* node_aniso = field(*table, TextureKey::anisotropy)) {
        if (const auto v = integer_in(*node_aniso, "anisotropy", 1, 16)) {
            if (binding.filter == TextureFilter::nearest || binding.filter == TextureFilter::bilinear)
                error(*node_aniso, "'anisotropy' needs mipmaps: filter \"trilinear\" or \"anisotropic\" (or leave "
                                   "'filter' out)");
            else binding.anisotropy = *v;
        }
    }
    // The mip levels sampled and the LOD clamp, GL's parameters of the same names.
    const auto* node_base = field(*table, TextureKey::base_level);
    const auto* node_max = field(*table, TextureKey::max_level);
    if (node_base)
        if (const auto v = integer_in(*node_base, "base_level", 0, 15)) binding.base_level = *v;
    if (node_max)
        if (const auto v = integer_in(*node_max, "max_level", 0, 15)) {
            if (binding.base_level && *v < *binding.base_level)
                error(*node_max, "'max_level' must be at least 'base_level' (" + std::to_string(*binding.base_level) +
                                     "), got " + std::to_string(*v));
            else binding.max_level = *v;
        }
    const auto* node_min_lod = field(*table, TextureKey::min_lod);
    const auto* node_max_lod = field(*table, TextureKey::max_lod);
    const auto lod = [&](const toml::node& lod_node, std::string_view lod_key) -> std::optional<double> {
        const auto v = number_value(lod_node, lod_key);
        if (v && (*v < -1000.0 || *v > 1000.0)) {
            error(lod_node, "'" + std::string(lod_key) + "' must be in -1000..1000, got " + number_text(lod_node));
            return std::nullopt;
        }
        return v;
    };
    if (node_min_lod) binding.min_lod = lod(*node_min_lod, "min_lod");
    if (node_max_lod) {
        binding.max_lod = lod(*node_max_lod, "max_lod");
        if (binding.min_lod && binding.max_lod && *binding.max_lod < *binding.min_lod) {
            error(*node_max_lod, "'max_lod' must be at least 'min_lod' (" + number_text(*binding.min_lod) + "), got " +
                                     number_text(*binding.max_lod));
            binding.max_lod.reset();
        }
    }
    if (const auto* node_border = field(*table, TextureKey::border_color)) {
        const bool border_wrap = binding.wrap == TextureWrap::border || binding.wrap_t == TextureWrap::border ||
                                 binding.wrap_r == TextureWrap::border;
        if (!border_wrap)
            error(*node_border, "'border_color' is for wrap = \"border\"; set 'wrap' to it (on some axis) or remove it");
        else if (const auto c = numbers(*node_border, "border_color", 3, 4))
            binding.border_color = glm::dvec4((*c)[0], (*c)[1], (*c)[2], c->size() > 3 ? (*c)[3] : 1.0);
    }
    if (const auto* node_flip = field(*table, TextureKey::flip_y)) {
        if (const auto v = boolean_value(*node_flip, "flip_y")) {
            if (*v && !file && !levels && !generate)
                error(*node_flip, "'flip_y' applies to 2D textures ('file', 'levels' or 'generate'), not to cube maps "
                                  "or volumes");
            else binding.flip_y = *v;
        }
    }
    if (const auto* node_color = field(*table, TextureKey::color)) {
        const auto& colors = k_texture_color_names;
        binding.color = choice(*node_color, "color", colors);
    }
    if (const auto* node_data = field(*table, TextureKey::data)) {
        const auto& kinds = k_texture_data_names;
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
        texture_origin::Faces six;
        for (const auto& face : *faces)
            if (auto path = existing_asset(face, "cube")) six.faces.push_back(*path);
        if (six.faces.size() == 6) binding.origin = std::move(six);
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
            if (auto path = existing_asset(cube, "cube"))  // one file: a DDS cube map
                binding.origin = texture_origin::CubeFile{std::move(*path)};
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
    texture_origin::Faces six;
    for (const auto& name : *faces) {
        // Each face as if written out: the same confinement (a face symlinked out is refused).
        auto face = resolve_asset(m_root, m_assets, prefix + name, where);
        if (!face) {
            m_errors.push_back(face.error());
            return;
        }
        six.faces.push_back(*face);
    }
    binding.origin = std::move(six);
}

// [SECTION] [technique.widgets], [technique.uniforms], [technique.semantics]

void ManifestReader::read_widgets(const toml::table& table, std::vector<WidgetSetting>& widgets) {
    for (const auto& [key, node] : in_file_order(table)) {
        WidgetSetting widget;
        widget.uniform = std::string(key->str());
        widget.where = location(pos_of(key->source()));
        const auto* fields = table_value(*node, widget.uniform);
        if (!fields) continue;
        check_keys(*fields, "in widget '" + widget.uniform + "'", k_widget_section);
        if (const auto* n = field(*fields, WidgetKey::color)) widget.color = boolean_value(*n, "color");
        if (const auto* n = field(*fields, WidgetKey::log)) widget.logarithmic = boolean_value(*n, "log");
        if (const auto* n = field(*fields, WidgetKey::hidden)) widget.hidden = boolean_value(*n, "hidden");
        if (const auto* n = field(*fields, WidgetKey::min)) widget.min = number_value(*n, "min");
        if (const auto* n = field(*fields, WidgetKey::max)) widget.max = number_value(*n, "max");
        if (const auto* n = field(*fields, WidgetKey::step)) widget.step = positive(*n, "step");
        if (widget.min && widget.max && *widget.min > *widget.max) {
            error(*node, "widget '" + widget.uniform + "': expected min <= max, got min " + number_text(*field(*fields, WidgetKey::min)) +
                             " and max " + number_text(*field(*fields, WidgetKey::max)));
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
        // inf, -inf and nan are kept: TOML has no other way to spell them than on purpose (an
        // overflowing literal such as 1e400 does not parse), and conformance tests set them to
        // see a shader's handling. A finite number that only overflows as the GPU's float is an
        // accident; the plan refuses it once the uniform's type is known.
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

// [SECTION] [technique.texture_matrices]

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
            check_keys(*t, "in texture_matrices." + name, k_texture_matrix_section);
            const auto st = [&](const char* k, glm::dvec3& out) {
                if (const auto* v = t->get(k))
                    if (const auto values = numbers(*v, k, 2, 3))
                        out = glm::dvec3((*values)[0], (*values)[1], values->size() == 3 ? (*values)[2] : out.z);
            };
            st("scale", desc.scale);
            st("offset", desc.offset);
            st("scroll", desc.scroll);
            if (const auto* v = field(*t, TextureMatrixKey::rotate))
                if (const auto x = number_value(*v, "rotate")) desc.rotate = *x;
            if (const auto* v = field(*t, TextureMatrixKey::spin))
                if (const auto x = number_value(*v, "spin")) desc.spin = *x;
        } else {
            continue;
        }
        matrices.push_back(desc);
    }
}

}  // namespace tamarin
