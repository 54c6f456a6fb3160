// What both backends check once their context is current: drivers may hand out another
// version or profile than asked for, so only what GL itself reports is trusted.
#pragma once

#include <string>

#include "platform/gl_backend.h"

namespace tamarin {

// "an OpenGL 4.5 core context", for messages.
std::string context_name(const GlContextRequest& request);

// glGetString(name) of the current context, "?" where it returns nothing.
std::string current_gl_string(unsigned name);

// Empty when the current context satisfies the request, else why not ("got OpenGL 3.3 …").
std::string check_current_context(const GlContextRequest& request);

// Profiles exist from OpenGL 3.2 on; below that a profile can be neither asked for nor queried.
inline bool has_profiles(const GlContextRequest& request) {
    return request.major * 10 + request.minor >= 32;
}

}  // namespace tamarin
