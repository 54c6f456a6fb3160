// Finding the files a project names. RenderMonkey and Shader Designer ran on Windows: paths use
// backslashes, letter case does not matter, and RenderMonkey's examples point into its own
// install ("..\..\..\Program Files\AMD\RenderMonkey 1.81\Examples\Media\Models\Teapot.3ds").
// Every path is looked up beside the project, then in a folder the user names (`tamarin import
// --media DIR`, RenderMonkey's Examples/Media folder or a copy of it) by its trailing components.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tamarin::import {

struct AssetSearch {
    std::filesystem::path project_folder;           // relative paths start here
    std::optional<std::filesystem::path> media;     // RenderMonkey's Media folder, if the user has one
    // A file found outside every root is not used (a project naming "..\..\..\etc\passwd"
    // must not have it copied into a workspace). Empty: project_folder and media.
    std::vector<std::filesystem::path> roots;
};

struct FoundAsset {
    std::optional<std::filesystem::path> file;      // the existing file (canonical), if found
    std::string written;                            // the path as the project wrote it
    std::string normalised;                         // forward slashes, "." and ".." folded
    std::vector<std::filesystem::path> tried;       // where it was looked for, for the report
    std::optional<std::filesystem::path> outside;   // found, but outside the roots: not used
};

// "a\\b/../c" -> "a/c"; a drive letter ("C:") is dropped, leading ".." kept.
std::string normalise_windows_path(const std::string& written);

// The part of a path after RenderMonkey's Media folder ("Models/Teapot.3ds"), when the path
// goes through a folder named "Media" (any case); empty otherwise.
std::string render_monkey_media_part(const std::string& normalised);

// Looks for the file the project names: as written beside the project, then under search.media
// (for a path into a Media folder, what follows it; then, for any path, its trailing components,
// longest first); each component matched ignoring case when the exact name is absent, as
// Windows would have found it.
FoundAsset find_asset(const std::string& written, const AssetSearch& search);

// A file name the workspace gives a copy: printable ASCII, whatever the project's code page
// (the manifest must be UTF-8, and a newline in a path would split a diagnostic's line).
std::string plain(std::string name);

// Why a file the project names is not copied in, or "" when it may be: only the types a
// texture or a model can be, within replay's size limits (a FIFO or a device is refused too).
std::string copyable(const std::filesystem::path& file, bool model);

}  // namespace tamarin::import
