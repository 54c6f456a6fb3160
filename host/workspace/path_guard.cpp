// Keeps every file a manifest names inside its workspace, so that a shared workspace cannot make
// the host read (and hot-reload, and show in diagnostics) files from elsewhere on the machine.
#include <filesystem>
#include <string>
#include <system_error>

#include "workspace/workspace.h"

#include "core/file_access.h"  // is_within

namespace tamarin {

namespace fs = std::filesystem;

namespace {


}  // namespace

Expected<fs::path> resolve_inside(const fs::path& root, const std::string& relative,
                                  const SourceLocation& where) {
    const auto fail = [&](const std::string& message) {
        return Diagnostic::error(where.file, where.line, where.column, message);
    };
    const std::string quoted = "'" + relative + "'";
    if (relative.empty()) return fail("path is empty; expected a path relative to the workspace folder");
    // TOML strings may hold "\u0000", which the operating system would silently cut the path at.
    if (relative.find('\0') != std::string::npos) return fail("path contains a NUL character");

    const fs::path given(relative);
    if (given.has_root_path())
        return fail(quoted + " is absolute; paths are relative to the workspace folder");
    const fs::path normal = given.lexically_normal();
    if (!normal.empty() && *normal.begin() == "..")
        return fail(quoted + " leaves the workspace folder");

    // Symlinks are only visible to the file system, so compare fully resolved paths.
    std::error_code ec;
    const fs::path base = fs::weakly_canonical(root, ec);
    if (ec) return fail("cannot resolve the workspace folder '" + root.string() + "': " + ec.message());
    const fs::path resolved = fs::weakly_canonical(base / normal, ec);
    if (ec) return fail("cannot resolve " + quoted + ": " + ec.message());
    if (!is_within(resolved, base))
        return fail(quoted + " leads outside the workspace folder through a symbolic link (to '" +
                    resolved.string() + "')");
    return resolved;
}

}  // namespace tamarin
