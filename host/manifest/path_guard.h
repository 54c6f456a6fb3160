// Keeps every file a manifest names inside its workspace (or its asset folders), so that a
// shared workspace cannot make the host read files from elsewhere on the machine.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"
#include "workspace/pass_table.h"  // SourceLocation

namespace tamarin {

// Resolves `relative` against `root`, rejecting absolute paths, `..` that leave the folder and
// symlinks that point outside it. The file need not exist yet. Errors are reported at `where`.
Expected<std::filesystem::path> resolve_inside(const std::filesystem::path& root,
                                               const std::string& relative,
                                               const SourceLocation& where);

// resolve_inside for textures and models, which may also come from the workspace's asset
// folders ([workspace] assets, canonical): the path as written from the workspace folder when it
// lands inside the workspace or an asset folder and exists, else the first asset folder holding
// it; nothing outside those folders (after symlinks and `..`) is ever returned. Empty `assets`:
// resolve_inside exactly.
Expected<std::filesystem::path> resolve_asset(const std::filesystem::path& root,
                                              const std::vector<std::filesystem::path>& assets,
                                              const std::string& relative, const SourceLocation& where);

}  // namespace tamarin
