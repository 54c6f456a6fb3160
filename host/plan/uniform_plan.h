// The value of every value uniform as the plan decides it, without GL: the plugin's default, then
// the workspace's value (range checked), each periodic component reduced in double where the
// period is exact. The renderer only matches these to the linked program's reflection (and adds
// update()'s values each frame); the bench's reference shading reads the same values.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "plan/description_index.h"
#include "plugin/technique_description.h"
#include "workspace/workspace.h"

namespace tamarin {

struct PlannedValue {
    // The plugin's or the workspace's name: "u_color", an element "Offset[2]", a member
    // "l.position".
    std::string name;
    std::optional<UniformDescription> declared;  // the plugin's declaration, if any
    std::vector<double> values;  // every component of every element, periodic ones reduced
    std::optional<UniformSetting> setting;       // the workspace's value, if it gave one
    // The period the value is reduced by, in the value's units: the declared period, twice it
    // under mirror wrap, 0 where no reduction is exact (no period, or its sampler clamps).
    double period = 0.0;
};

// x modulo period in [0, period), exact in double for any x a workspace can write.
double reduce_periodic(double x, double period);

// The period that is exact for `declared` in this technique: its own, or where it offsets a
// sampler, what that sampler's wrap (the workspace's, else the plugin's) makes exact.
double effective_period(const UniformDescription& declared, const TechniqueDesc& entry,
                        const DescriptionIndex& index);

// Resolves every plugin-declared value uniform and every workspace value. Workspace values for
// declared uniforms are checked here (count, integers, range); the others when the renderer
// knows their GLSL type (check_value_shape).
Expected<std::vector<PlannedValue>> plan_uniform_values(const TechniqueDesc& entry,
                                                        const DescriptionIndex& index);

// Why `values` (written with `shape`, as UniformSetting has it) cannot feed a `type` with
// `elements` elements (`array_length` 0 = not an array), or nullopt when they can. `where_type`
// says where the type comes from ("in shaders/conv.frag", "by the plugin").
std::optional<std::string> value_shape_error(const std::string& name, const std::vector<double>& values,
                                             const std::vector<std::size_t>& shape, tam_uniform_type type,
                                             unsigned array_length, const std::string& where_type);

// "vec2[9]", "mat3".
std::string uniform_type_text(tam_uniform_type type, unsigned array_length);

}  // namespace tamarin
