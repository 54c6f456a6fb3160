// A pass's stages between vertex and fragment (geometry_shader, tess_control, tess_evaluation)
// and its patch (patch_vertices, tess_outer, tess_inner), read from [[technique.pass]] with the
// pass table's reader. Private to manifest/.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "manifest/toml_reader.h"
#include "workspace/pass_table.h"

namespace tamarin {

// Resolves one shader file named at `node` under `key` (inside the workspace, a regular file).
using PassShaderFile =
    std::function<std::optional<Located<std::filesystem::path>>(const toml::node& node, const std::string& key)>;

void read_pass_stages(TomlReader& r, const toml::table& pass_table, const PassShaderFile& shader_file,
                      PassEntry& pass);

// The key a shader file given to `geometry` (the pass's mesh) belongs under, judged by its
// extension (".geom" -> "geometry_shader", ".tese" -> "tess_evaluation" …); nullopt for a name
// that is not a shader's.
std::optional<std::string> shader_key_for_file(const std::string& file);

}  // namespace tamarin
