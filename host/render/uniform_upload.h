// The one place a uniform's value becomes what GL takes: doubles in, and for each scalar kind
// its own glProgramUniform* call (float, double, int, uint), so an int above 2^24 or a double is
// never passed through a float.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <epoxy/gl.h>

#include "tamarin/plugin.h"

namespace tamarin {

class PluginInstance;
struct SemanticContext;
struct UniformSlot;

// The tam type of a reflected GL uniform type; nullopt for samplers, images and the rest.
std::optional<tam_uniform_type> uniform_type_of(GLenum gl_type);

// `elements` consecutive elements from `location` (an array's element 0, or one element).
void upload_uniform(GLuint program, GLint location, tam_uniform_type type, GLsizei elements,
                    const double* values);

// Every slot of one program (a draw or a compute pass) given its value for this frame: a
// semantic's from `context`, a value's as planned or as the plugin's update() set it
// (`instance`, may be null); only what changed since its last upload is uploaded. Returns how
// many were.
std::size_t upload_uniform_slots(GLuint program, std::vector<UniformSlot>& slots, const SemanticContext& context,
                                 const PluginInstance* instance, double time);

}  // namespace tamarin
