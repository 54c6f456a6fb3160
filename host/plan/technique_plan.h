// Everything about a technique that can be known without a GL context: the plugin and its
// validated description with the workspace's [[technique.pass]] / [[technique.target]] laid
// over it, the shader sources of every pass (includes resolved), every pass's render state,
// the source each sampler reads, the colour mode, and whether a compatibility-profile context
// is needed. Mistakes found here point into the manifest before a context exists.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "plugin/plugin_registry.h"
#include "plan/pass_plan.h"
#include "plan/resource_plan.h"
#include "plan/uniform_plan.h"
#include "workspace/workspace.h"

namespace tamarin {

// The shader library: the project's shaders/ folder, then $TAMARIN_SHADER_PATH.
struct ShaderLibrary {
    std::vector<std::filesystem::path> dirs;
    static ShaderLibrary default_library();
};

// A uniform fed by a semantic, decided before any GL: the workspace's binding (validated, with
// its manifest entry) or else the plugin's declaration (`where` empty).
struct PlannedSemantic {
    std::string uniform;
    tam_semantic semantic = TAM_SEMANTIC_NONE;
    std::string written;   // as the manifest spells it, or the semantic's own name
    SourceLocation where;  // empty = the plugin's declaration
};

struct TechniquePlan {
    TechniqueDesc entry;                    // the workspace's [[technique]]
    std::shared_ptr<PluginLibrary> plugin;  // null: the technique's passes are all workspace data
    TechniqueDescription description;       // the plugin's, with the workspace's passes and targets laid over
    std::vector<PassPlan> passes;
    ColorMode color = ColorMode::linear;    // resolved: the manifest's, else by the shaders' GLSL
    std::vector<PlannedValue> values;       // every value uniform's resolved value
    std::vector<PlannedSemantic> semantics; // every uniform a semantic feeds
    ResourcePlan resources;                 // buffers, compute passes, images (resource_plan.h)

    const PlannedValue* find_value(const std::string& name) const;
    const PlannedSemantic* find_semantic(const std::string& uniform) const;

    bool needs_compatibility() const;
    std::vector<std::filesystem::path> dependencies() const;  // every file the passes read
    // For messages: the plugin's library, or the manifest for a technique without one.
    std::string source_file() const;
};

// `workspace` gives what an image source depends on beyond the entry: the folders files may be
// read from, and the camera a generated sphere map is made for.
Expected<TechniquePlan> plan_technique(const TechniqueDesc& entry, const Workspace& workspace,
                                       PluginRegistry& plugins, const ShaderLibrary& library);

}  // namespace tamarin
