// The material editor's fields as [technique.material] spells them (ambient, diffuse and
// specular colours, shininess), between a MaterialDesc and the flat values the panel edits and
// the tweak set saves. No ImGui and no GL.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "workspace/workspace.h"

namespace tamarin {

// Every field in the manifest's order, each with its value (three colour channels, or one).
std::vector<std::pair<std::string, std::vector<double>>> material_fields(const MaterialDesc& material);

// Sets the field `name` to `value`; false (nothing changed) for an unknown field or a value of
// the wrong length.
bool set_material_field(MaterialDesc& material, const std::string& name, const std::vector<double>& value);

}  // namespace tamarin
