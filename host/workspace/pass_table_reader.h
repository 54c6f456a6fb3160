// The reader of [[technique.pass]] and [[technique.target]] (pass_table.cpp), called by the
// manifest reader; toml++ stays private to the workspace module.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/diagnostic.h"
#include "workspace/workspace.h"

namespace tamarin {

// Appends problems to `errors` (each at its node); reads what is well formed. `assets`: the
// workspace's asset folders, where a pass's model file (geometry = "x.obj") may also be.
void read_pass_entries(const toml::node& node, const std::string& file, const std::filesystem::path& root,
                       const std::vector<std::filesystem::path>& assets, std::vector<Diagnostic>& errors,
                       std::vector<PassEntry>& out);
void read_target_entries(const toml::node& node, const std::string& file, std::vector<Diagnostic>& errors,
                         std::vector<TargetEntry>& out);

}  // namespace tamarin
