// Reading effect projects from other tools into an EffectProject (no GL, no decisions):
// RenderMonkey's .rfx and Shader Designer's .gdp. Errors are for files that are not a project
// at all (malformed XML, another root element, an unknown RenderMonkey version); everything a
// project holds that cannot be read is a warning in EffectProject::notes.
#pragma once

#include <filesystem>

#include "core/expected.h"
#include "import/effect_project.h"

namespace tamarin::import {

Expected<EffectProject> read_render_monkey_project(const std::filesystem::path& file);
Expected<EffectProject> read_shader_designer_project(const std::filesystem::path& file);

// By extension (.rfx, .gdp, any case); anything else is an error naming both.
Expected<EffectProject> read_effect_project(const std::filesystem::path& file);

}  // namespace tamarin::import
