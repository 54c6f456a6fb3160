// Pass state in GL's terms: what each pass's render state (plugin/technique_description.h's
// PassDescription, tam_* enums) sets on the context, and GL's defaults restored after the
// passes. The tam → GL rows of the GL-state names.
#pragma once

#include <epoxy/gl.h>

#include "tamarin/plugin.h"

namespace tamarin::gl {

GLenum gl_factor(tam_blend_factor f);
GLenum gl_blend_op(tam_blend_op op);
GLenum gl_compare(tam_compare c, bool reversed);

}  // namespace tamarin::gl
