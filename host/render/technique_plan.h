// Everything about a technique that can be known without a GL context: the plugin and its
// validated description, the shader sources of every pass (workspace overrides applied,
// includes resolved), and whether they need a compatibility-profile context.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "gl/shader_source.h"
#include "plugin/plugin_registry.h"
#include "render/uniform_plan.h"
#include "workspace/workspace.h"

namespace tamarin {

// The shader library: the project's shaders/ folder, then $TAMARIN_SHADER_PATH.
struct ShaderLibrary {
    std::vector<std::filesystem::path> dirs;
    static ShaderLibrary default_library();
};

struct PassPlan {
    PassDescription pass;
    gl::ShaderSource vertex;
    gl::ShaderSource fragment;
    // Further shaders of each stage linked into the same program (the workspace's
    // `vertex = ["common.vert", "main.vert"]`).
    std::vector<gl::ShaderSource> extra_vertex;
    std::vector<gl::ShaderSource> extra_fragment;
    std::vector<const gl::ShaderSource*> sources() const;  // every one of them, vertex first
};

struct TechniquePlan {
    TechniqueDesc entry;                    // the workspace's [[technique]]
    std::shared_ptr<PluginLibrary> plugin;
    TechniqueDescription description;
    std::vector<PassPlan> passes;
    std::vector<std::string> include_dirs;
    std::vector<PlannedValue> values;       // every value uniform's resolved value

    const PlannedValue* find_value(const std::string& name) const;

    bool needs_compatibility() const;
    std::vector<std::filesystem::path> dependencies() const;  // every file the passes read
};

Expected<TechniquePlan> plan_technique(const TechniqueDesc& entry, PluginRegistry& plugins,
                                       const ShaderLibrary& library);

// How diagnostics name a file: relative to the working folder when inside it, else absolute.
std::string display_path(const std::filesystem::path& file);

}  // namespace tamarin
