// The plan's stages between a pass's vertex and fragment shaders (no GL): geometry,
// tessellation control and evaluation, each one or more files of its stage, from the
// workspace's [[technique.pass]] keys (geometry_shader, tess_control, tess_evaluation) or the
// plugin's pass; and the patch a tessellated pass draws. A stage the shader's GLSL version
// cannot have is refused here, at the manifest line that names it.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "plan/shader_source.h"
#include "plugin/technique_description.h"
#include "workspace/pass_table.h"

namespace tamarin {

struct PlannedStage {
    std::vector<gl::ShaderSource> sources;  // empty = the pass has no such stage
    SourceLocation where;                   // the manifest key that named it; empty = the plugin's pass
    bool empty() const { return sources.empty(); }
};

struct PassStages {
    PlannedStage geometry, tess_control, tess_evaluation;
    int patch_vertices = 3;                       // glPatchParameteri(GL_PATCH_VERTICES)
    std::array<float, 4> outer{1.0f, 1.0f, 1.0f, 1.0f};  // default levels, without a control shader
    std::array<float, 2> inner{1.0f, 1.0f};
    SourceLocation patch_where;                   // patch_vertices' line, for the context's limit
    bool tessellated() const { return !tess_evaluation.empty(); }
    void append_sources(std::vector<const gl::ShaderSource*>& out) const;
};

// Loads one shader: the workspace's file when given, else the plugin's `library_file` found as
// its vertex and fragment shaders are; `field` names it in messages ("geometry_shader").
using StageLoader = std::function<Status(const std::optional<std::filesystem::path>& file,
                                         const std::string& library_file, const std::string& field,
                                         gl::ShaderSource& out)>;

// `entry` is the workspace's [[technique.pass]] behind the pass (null: the plugin's alone);
// its files replace the plugin's for that stage. `plugin_file` is blamed for the plugin's.
Status plan_pass_stages(const PassDescription& pass, const PassEntry* entry, const std::string& plugin_file,
                        const StageLoader& load, PassStages& out);

}  // namespace tamarin
