// The plan's pass step (no GL): lays the workspace's [[technique.pass]] and [[technique.target]]
// entries over a plugin's description, field by field, or builds the description from them
// alone; then decides the source of every sampler each pass names, and checks what needs the
// whole technique. Every mistake points at the manifest entry that made it.
#pragma once

#include "core/expected.h"
#include "plugin/technique_description.h"
#include "workspace/workspace.h"

namespace tamarin {

struct PassPlan;

// Applies `entry.passes` and `entry.targets` to `description` (a plugin's, or empty for a
// technique without one). `origins[i]` is the [[technique.pass]] entry behind pass i (empty
// when the plugin's pass is kept as it is); `vertex[i]` / `fragment[i]` the workspace's shader
// file for pass i, if it gives one.
struct LaidPasses {
    std::vector<SourceLocation> origins;
    std::vector<std::optional<std::filesystem::path>> vertex, fragment;
    std::vector<const PassEntry*> entries;  // null where the plugin's pass is kept
};
Expected<LaidPasses> lay_pass_table(const TechniqueDesc& entry, const std::string& plugin_label,
                                    TechniqueDescription& description);

// Decides each pass's sampler sources and checks targets: a pass reading the target it draws
// into, a target that does not exist (with the nearest name), an attachment it lacks. An image
// source is resolved in full: file or generator, colour decoding (`color` decides how legacy
// techniques sample), filter and wrap.
Status plan_sampler_sources(const TechniqueDesc& entry, const TechniqueDescription& description,
                            const LaidPasses& laid, ColorMode color, const Workspace& workspace,
                            std::vector<PassPlan>& passes);

}  // namespace tamarin
