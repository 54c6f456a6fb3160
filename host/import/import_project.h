// `tamarin import`: an effect project in, a workspace folder out that replays without edits.
// The folder is written whole or not at all (built under a temporary name beside it, renamed
// at the end); everything that could not be carried over is in the report, as warnings at the
// project's file:line, with what was done instead.
#pragma once

#include <filesystem>
#include <optional>

#include "core/diagnostic.h"
#include "core/expected.h"

namespace tamarin::import {

struct ImportOptions {
    std::filesystem::path project;                  // .rfx or .gdp
    std::filesystem::path out;                      // the workspace folder to create
    std::optional<std::filesystem::path> media;     // RenderMonkey's Examples/Media folder
    bool replace = false;                           // replace an existing folder at `out`
};

struct ImportSummary {
    std::filesystem::path workspace;    // the folder written
    int techniques = 0;                 // OpenGL effects carried over
    int skipped_effects = 0;            // DirectX effects and effects with nothing to draw
    Diagnostics report;                 // warnings, in project order
    std::string tally;                  // what was carried over, per category (import_tally.h)
};

// An error (nothing written) for a file that is not a project, for a project with nothing
// renderable, or when the folder cannot be written.
Expected<ImportSummary> import_project(const ImportOptions& options);

}  // namespace tamarin::import
