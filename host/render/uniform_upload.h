// The one place a uniform's value becomes what GL takes: doubles in, and for each scalar kind
// its own glProgramUniform* call (float, double, int, uint), so an int above 2^24 or a double is
// never passed through a float.
#pragma once

#include <optional>

#include <epoxy/gl.h>

#include "tamarin/plugin.h"

namespace tamarin {

// The tam type of a reflected GL uniform type; nullopt for samplers, images and the rest.
std::optional<tam_uniform_type> uniform_type_of(GLenum gl_type);

// `elements` consecutive elements from `location` (an array's element 0, or one element).
void upload_uniform(GLuint program, GLint location, tam_uniform_type type, GLsizei elements,
                    const double* values);

}  // namespace tamarin
