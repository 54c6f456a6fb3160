// Text outputs (reports, manifests) written so that a reader never sees half a file: written to
// a hidden temporary beside the target, flushed, then renamed over it.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/expected.h"

namespace tamarin {

// The hidden temporary a writer uses beside `target`, unique within the process and across
// processes: "frame.png" -> ".frame.png.tmp-1234-7" + `extension` (kept last so a writer that
// picks its format by name picks the right one). remove_stale_temporaries knows this scheme.
std::filesystem::path temporary_path(const std::filesystem::path& target, const std::string& extension = "");

// Creates the parent folder when missing. On failure the target is untouched, the temporary is
// removed, and the error names the file and the system's reason.
Status write_file_atomically(const std::filesystem::path& file, std::string_view contents);

// For a file the user owns and Tamarin edits (the window's save of workspace.toml): the new
// contents replace the file a symlink points to (the link stays a link), with the old file's
// permissions. The file must exist.
Status rewrite_file_atomically(const std::filesystem::path& file, std::string_view contents);

// An output folder below `root` (the folder the user named, such as replay's --out) that is a
// symbolic link is refused: writing through it would replace files outside `root`. Checks
// every component of `folder` below `root` that exists; `root` itself may be a link.
Status refuse_links_below(const std::filesystem::path& root, const std::filesystem::path& folder);

// A new folder written whole or not at all (tamarin new, new-plugin): `files` (path inside the
// folder, contents) are written into a hidden folder beside `folder`, which is then renamed to
// `folder` only if nothing is there (RENAME_NOREPLACE: a folder made at that path meanwhile is
// never replaced). On failure nothing is left behind, and the error names the file at the path
// the user will have, after `what` ("new-plugin: cannot write the file: …").
Status write_new_folder(const std::filesystem::path& folder,
                        const std::vector<std::pair<std::filesystem::path, std::string>>& files, const std::string& what);

// Removes the hidden temporaries (".NAME.tmp-PID-N…", as the writers here name them) in
// `folder` whose writing process no longer runs: what a killed run left behind. Those of live
// processes are left alone. Returns how many were removed.
int remove_stale_temporaries(const std::filesystem::path& folder);

}  // namespace tamarin
