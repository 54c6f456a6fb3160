// Where the built-in plugins, the shader library and the example workspaces are. A tamarin
// run from its build tree uses the tree's folders; an installed one finds them relative to its
// own executable (PREFIX/bin/tamarin → PREFIX/lib/tamarin/plugins, PREFIX/share/tamarin/…),
// so an installed prefix works wherever it is copied or unpacked.
#pragma once

#include <filesystem>

namespace tamarin {

std::filesystem::path builtin_plugin_dir();
std::filesystem::path builtin_shader_dir();
std::filesystem::path builtin_workspace_dir();

}  // namespace tamarin
