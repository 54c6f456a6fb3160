// `tamarin import shader.frag`: the workspace that `tamarin replay shader.frag` makes in memory
// (manifest/shader_file_workspace.h), written out for people who want to grow it: the shader
// copied beside the workspace.toml that write_workspace writes for that same Workspace, built
// and renamed into place whole as an .rfx import is.
#pragma once

#include <filesystem>
#include <string>

#include "core/expected.h"
#include "import/import_project.h"
#include "workspace/workspace.h"

namespace tamarin::import {

Expected<ImportSummary> import_shader_file(const ImportOptions& options);

}  // namespace tamarin::import
