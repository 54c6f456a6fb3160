#include "manifest/read_pass_stages.h"

#include <algorithm>
#include <cctype>

#include "manifest/manifest_fields.h"

namespace tamarin {

namespace {

// One file, or several files of one stage linked into the pass's program (as [technique]
// vertex = [...] allows).
std::vector<Located<std::filesystem::path>> stage_files(TomlReader& r, const toml::node& node, const std::string& key,
                                                        const PassShaderFile& shader_file) {
    std::vector<Located<std::filesystem::path>> files;
    const auto* array = node.as_array();
    if (!array) {
        if (auto file = shader_file(node, key)) files.push_back(std::move(*file));
        return files;
    }
    if (array->empty() || array->size() > 16) {
        r.error(node, "'" + key + "' must be a file or an array of 1 to 16 files, got " + std::to_string(array->size()));
        return files;
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
        auto file = shader_file(*array->get(i), key);
        if (!file) return {};
        files.push_back(std::move(*file));
    }
    return files;
}

template <std::size_t N>
std::optional<std::array<float, N>> levels(TomlReader& r, const toml::node& node, const std::string& key) {
    // GL clamps levels to [1, GL_MAX_TESS_GEN_LEVEL] (64 at least); a value outside is a mistake.
    auto v = r.array<float>(node, key, N, "numbers in [1, 64]", [&](const toml::node& e, const std::string& k) -> std::optional<float> {
        auto d = r.ranged_number(e, k, 1.0, 64.0);
        return d ? std::optional<float>(static_cast<float>(*d)) : std::nullopt;
    });
    if (!v) return std::nullopt;
    std::array<float, N> out{};
    std::copy_n(v->begin(), N, out.begin());
    return out;
}

}  // namespace

std::optional<std::string> shader_key_for_file(const std::string& file) {
    std::string ext = std::filesystem::path(file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".geom" || ext == ".gs" || ext == ".gsh" || ext == ".glsl") return "geometry_shader";
    if (ext == ".tesc" || ext == ".tcs") return "tess_control";
    if (ext == ".tese" || ext == ".tes") return "tess_evaluation";
    if (ext == ".vert" || ext == ".vs" || ext == ".vsh") return "vertex";
    if (ext == ".frag" || ext == ".fs" || ext == ".fsh") return "fragment";
    return std::nullopt;
}

void read_pass_stages(TomlReader& r, const toml::table& t, const PassShaderFile& shader_file, PassEntry& pass) {
    if (const auto* n = field(t, PassKey::geometry_shader)) pass.geometry_shader = stage_files(r, *n, "geometry_shader", shader_file);
    if (const auto* n = field(t, PassKey::tess_control)) pass.tess_control = stage_files(r, *n, "tess_control", shader_file);
    if (const auto* n = field(t, PassKey::tess_evaluation)) pass.tess_evaluation = stage_files(r, *n, "tess_evaluation", shader_file);
    // GL_MAX_PATCH_VERTICES is at least 32 on every implementation.
    if (const auto* n = field(t, PassKey::patch_vertices))
        if (auto v = r.ranged_integer(*n, "patch_vertices", 1, 32)) pass.patch_vertices = Located<int>{*v, r.where(*n)};
    if (const auto* n = field(t, PassKey::tess_outer)) pass.tess_outer = levels<4>(r, *n, "tess_outer");
    if (const auto* n = field(t, PassKey::tess_inner)) pass.tess_inner = levels<2>(r, *n, "tess_inner");
    // A patch without a tessellation evaluation shader is never drawn as one: say so rather than
    // ignore the keys.
    const bool evaluates = field(t, PassKey::tess_evaluation) != nullptr;
    for (const PassKey key : {PassKey::tess_control, PassKey::patch_vertices, PassKey::tess_outer, PassKey::tess_inner})
        if (const auto* n = field(t, key); n && !evaluates)
            r.error(*n, "'" + std::string(key_text(key)) +
                            "' needs a tessellation evaluation shader in the same pass: add tess_evaluation = \"x.tese\"");
    if (const auto* n = field(t, PassKey::tess_control); n && (field(t, PassKey::tess_outer) || field(t, PassKey::tess_inner)))
        r.error(*n, "a pass with a tess_control shader gets its levels from it (gl_TessLevelOuter/Inner): "
                    "leave out tess_outer and tess_inner");
}

}  // namespace tamarin
