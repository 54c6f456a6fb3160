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

#include "plan/shader_source.h"
#include "plugin/plugin_registry.h"
#include "scene/mesh.h"
#include "plan/texture_source.h"
#include "plan/uniform_plan.h"
#include "workspace/workspace.h"

namespace tamarin {

// The shader library: the project's shaders/ folder, then $TAMARIN_SHADER_PATH.
struct ShaderLibrary {
    std::vector<std::filesystem::path> dirs;
    static ShaderLibrary default_library();
};

// Where one sampler of one pass reads its texels, decided before any GL: a render target of
// the technique (and which colour attachment), or an image (a workspace binding or the
// plugin's default) with its decoding, filter and wrap resolved. A sampler with no entry here
// has no source: the renderer refuses it if the pass's program reads it.
struct SamplerSource {
    enum class Kind { image, target };
    Kind kind = Kind::image;
    std::string target;           // Kind::target
    uint32_t attachment = 0;
    SourceLocation where;         // the manifest entry that chose it; empty = the plugin
    TextureSource image;          // Kind::image: the pixels and how they are decoded
    SamplerState state;           // Kind::image: filter, wrap, LOD bias, anisotropy
};

struct PassPlan {
    PassDescription pass;
    gl::ShaderSource vertex;
    gl::ShaderSource fragment;
    std::shared_ptr<const Mesh> mesh;  // geometry of its own (a built-in kind, a model); null = pass.geometry
    std::map<std::string, SamplerSource> samplers;
    SourceLocation where;              // its [[technique.pass]] entry; empty = the plugin's alone
    const SamplerSource* sampler(const std::string& name) const;
    // Further shaders of each stage linked into the same program (the workspace's
    // `vertex = ["common.vert", "main.vert"]`).
    std::vector<gl::ShaderSource> extra_vertex;
    std::vector<gl::ShaderSource> extra_fragment;
    std::vector<const gl::ShaderSource*> sources() const;  // every one of them, vertex first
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

// How diagnostics name a file: relative to the working folder when inside it, else absolute.
std::string display_path(const std::filesystem::path& file);

}  // namespace tamarin
