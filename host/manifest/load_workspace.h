// How text becomes a Workspace: `load_workspace` reads a workspace folder's workspace.toml (or
// the .toml file given), and `resolve_manifest` is the one rule for what a command's workspace
// argument names, used by every command that takes one.
#pragma once

#include <filesystem>

#include "core/expected.h"
#include "workspace/workspace.h"

namespace tamarin {

// A command's workspace argument: a folder (its manifest is workspace.toml in it), a manifest
// file, or one fragment shader (.frag, .fs, .fsh, .glsl: manifest/shader_file_workspace.h). A
// folder, or something that is not there and ends neither in .toml nor as a shader, names the
// folder; a shader's name names the shader; anything else names the manifest. A file's folder
// is the one it is in.
struct ManifestLocation {
    std::filesystem::path folder;    // as given (not canonical); "." for a bare file name
    std::filesystem::path manifest;  // folder/workspace.toml, or the file given
    bool names_folder = true;        // the argument named the folder
    bool names_shader = false;       // the argument named one shader: the workspace is made from it
};
ManifestLocation resolve_manifest(const std::filesystem::path& folder_or_manifest);

// Reads `folder/workspace.toml` (or the .toml file itself when given one), or makes the
// workspace of the one shader given.
Expected<Workspace> load_workspace(const std::filesystem::path& folder_or_manifest);

// load_workspace of `text` as if it were that manifest's contents: what a writer checks its
// text with (the same reader, the same limits) before it replaces the file.
Expected<Workspace> load_workspace_text(std::string text, const std::filesystem::path& folder_or_manifest);

}  // namespace tamarin
