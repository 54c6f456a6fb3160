// replay --suite FILE: the workspaces of a suite, one key, `workspaces = ["folder", …]`, each
// folder relative to the file. Read here because toml++ has one owner (manifest/).
#pragma once

#include <filesystem>
#include <vector>

#include "core/expected.h"

namespace tamarin {

// Errors name the file, line and column, and what was expected.
Expected<std::vector<std::filesystem::path>> read_suite_file(const std::filesystem::path& file);

}  // namespace tamarin
