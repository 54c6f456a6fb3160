// Folder lists as users write them: `$TAMARIN_SHADER_PATH` and `$TAMARIN_PLUGIN_PATH` are
// colon-separated like `$PATH`.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace tamarin {

// "a:b::c" → a, b, c: empty entries (a doubled or trailing colon) name no folder and are dropped.
std::vector<std::filesystem::path> split_path_list(std::string_view list);

// The folders of environment variable `name`, or none when it is unset.
std::vector<std::filesystem::path> path_list_from_env(const char* name);

}  // namespace tamarin
