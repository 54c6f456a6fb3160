#include "plan/pass_stages.h"

namespace tamarin {

namespace fs = std::filesystem;

namespace {

struct StageRule {
    const char* key;         // the manifest's key
    const char* name;        // as messages say it: "geometry shaders"
    int version;             // the first desktop GLSL version that has the stage
    const char* extension;   // or the extension that brings it to an older one
};
constexpr StageRule k_geometry{"geometry_shader", "geometry shaders", 150, "GL_ARB_geometry_shader4"};
constexpr StageRule k_tess_control{"tess_control", "tessellation control shaders", 400, "GL_ARB_tessellation_shader"};
constexpr StageRule k_tess_evaluation{"tess_evaluation", "tessellation evaluation shaders", 400,
                                      "GL_ARB_tessellation_shader"};

// GLSL ES 3.20 has both stages too; the plan records its number alone, and 320 passes the check.
bool has_stage(const gl::ShaderSource& source, const StageRule& rule) {
    return source.version >= rule.version || source.text.find(rule.extension) != std::string::npos;
}

Diagnostic at(const SourceLocation& where, const std::string& plugin_file, std::string message) {
    if (where.file.empty()) return Diagnostic::error(plugin_file, 0, 0, std::move(message));
    return Diagnostic::error(where.file, where.line, where.column, std::move(message));
}

// The workspace's files for the stage, else the plugin's one; every file of the stage is
// checked against the GLSL version the stage needs.
Status plan_stage(const StageRule& rule, const std::vector<Located<fs::path>>& files, const std::string& library_file,
                  const std::string& plugin_file, const StageLoader& load, PlannedStage& out) {
    if (!files.empty()) {
        out.where = files.front().where;
        for (const auto& file : files)
            if (auto s = load(file.value, "", rule.key, out.sources.emplace_back()); !s) return s;
    } else if (!library_file.empty()) {
        if (auto s = load(std::nullopt, library_file, rule.key, out.sources.emplace_back()); !s) return s;
    }
    for (std::size_t i = 0; i < out.sources.size(); ++i) {
        const gl::ShaderSource& source = out.sources[i];
        if (has_stage(source, rule)) continue;
        const SourceLocation& where = i < files.size() ? files[i].where : out.where;
        const std::string file = source.files.empty() ? library_file : source.files.front();
        return at(where, plugin_file,
                  std::string(rule.key) + ": '" + file + "' is GLSL " + std::to_string(source.version) + ", which has no " +
                      rule.name + ": they need #version " + std::to_string(rule.version) + " or later (or #extension " +
                      rule.extension + " : require)");
    }
    return ok_status();
}

}  // namespace

void PassStages::append_sources(std::vector<const gl::ShaderSource*>& out) const {
    for (const PlannedStage* stage : {&tess_control, &tess_evaluation, &geometry})
        for (const auto& s : stage->sources) out.push_back(&s);
}

Status plan_pass_stages(const PassDescription& pass, const PassEntry* entry, const std::string& plugin_file,
                        const StageLoader& load, PassStages& out) {
    static const std::vector<Located<fs::path>> none;
    if (auto s = plan_stage(k_geometry, entry ? entry->geometry_shader : none, pass.geometry_shader, plugin_file, load,
                            out.geometry);
        !s)
        return s;
    if (auto s = plan_stage(k_tess_control, entry ? entry->tess_control : none, pass.tess_control_shader, plugin_file,
                            load, out.tess_control);
        !s)
        return s;
    if (auto s = plan_stage(k_tess_evaluation, entry ? entry->tess_evaluation : none, pass.tess_evaluation_shader,
                            plugin_file, load, out.tess_evaluation);
        !s)
        return s;
    // GL runs a control shader only in front of an evaluation shader; without one the patches
    // would be drawn into nothing.
    if (!out.tess_control.empty() && out.tess_evaluation.empty())
        return at(out.tess_control.where, plugin_file,
                  "tess_control: a tessellation control shader needs a tessellation evaluation shader in the same "
                  "pass (tess_evaluation = \"x.tese\")");
    out.patch_vertices = static_cast<int>(pass.patch_vertices);
    out.outer = pass.tess_outer;
    out.inner = pass.tess_inner;
    if (entry) {
        if (entry->patch_vertices) {
            out.patch_vertices = entry->patch_vertices->value;
            out.patch_where = entry->patch_vertices->where;
        }
        if (entry->tess_outer) out.outer = *entry->tess_outer;
        if (entry->tess_inner) out.inner = *entry->tess_inner;
    }
    if (out.patch_where.file.empty()) out.patch_where = out.tess_evaluation.where;
    return ok_status();
}

}  // namespace tamarin
