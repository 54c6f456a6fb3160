// Keeps every file a manifest names inside its workspace, so that a shared workspace cannot make
// the host read (and hot-reload, and show in diagnostics) files from elsewhere on the machine.
#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>

#include "manifest/path_guard.h"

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

Expected<fs::path> resolve_asset(const fs::path& root, const std::vector<fs::path>& assets,
                                 const std::string& relative, const SourceLocation& where) {
    if (assets.empty()) return resolve_inside(root, relative, where);
    const auto fail = [&](const std::string& message) {
        return Diagnostic::error(where.file, where.line, where.column, message);
    };
    std::error_code ec;
    const fs::path given(relative);
    if (relative.empty()) return resolve_inside(root, relative, where);
    if (relative.find('\0') != std::string::npos || given.has_root_path()) return resolve_inside(root, relative, where);
    // First as written from the workspace folder ("../shared-media/wood.png" lands in an asset
    // folder), then inside each asset folder in order ("wood.png" found in one of them).
    const auto inside_a_root = [&](const fs::path& p) {
        if (is_within(p, root)) return true;
        return std::any_of(assets.begin(), assets.end(), [&](const fs::path& a) { return is_within(p, a); });
    };
    const fs::path from_workspace = fs::weakly_canonical(root / given.lexically_normal(), ec);
    const bool workspace_ok = !ec && inside_a_root(from_workspace);
    if (workspace_ok && fs::exists(from_workspace, ec)) return from_workspace;
    for (const auto& asset : assets) {
        auto in_asset = resolve_inside(asset, relative, where);
        if (in_asset && fs::exists(*in_asset, ec)) return in_asset;
    }
    if (workspace_ok) return from_workspace;  // inside, but missing: the caller says so
    std::string folders;
    for (const auto& asset : assets) folders += (folders.empty() ? "'" : ", '") + asset.string() + "'";
    return fail("'" + relative + "' leads outside the workspace folder and its asset folders (" + folders +
                ") to '" + from_workspace.string() + "'");
}

}  // namespace tamarin
