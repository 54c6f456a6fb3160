#include "core/data_dirs.h"

#include <system_error>

namespace tamarin {

namespace fs = std::filesystem;

namespace {

// `relative` (from the install's bindir) beside the running executable, when the executable is
// an installed one; else the build tree's folder.
fs::path beside_executable(const char* relative, const char* build_tree) {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = (exe.parent_path() / relative).lexically_normal();
        if (fs::is_directory(installed, ec)) return installed;
    }
    return build_tree;
}

}  // namespace

fs::path builtin_plugin_dir() {
    return beside_executable(TAMARIN_INSTALLED_PLUGIN_DIR, TAMARIN_BUILD_PLUGIN_DIR);
}

fs::path builtin_shader_dir() {
    return beside_executable(TAMARIN_INSTALLED_SHADER_DIR, TAMARIN_BUILD_SHADER_DIR);
}

fs::path builtin_workspace_dir() {
    return beside_executable(TAMARIN_INSTALLED_WORKSPACE_DIR, TAMARIN_BUILD_WORKSPACE_DIR);
}

}  // namespace tamarin
