#include "platform/gl_context_check.h"

#include <epoxy/gl.h>

namespace tamarin {

std::string context_name(const GlContextRequest& request) {
    return "an OpenGL " + std::to_string(request.major) + "." + std::to_string(request.minor) +
           (request.profile == GlProfile::core ? " core" : " compatibility") +
           (request.debug ? " debug" : "") + " context";
}

std::string current_gl_string(unsigned name) {
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text != nullptr ? text : "?";
}

std::string check_current_context(const GlContextRequest& request) {
    const std::string version = current_gl_string(GL_VERSION);
    if (epoxy_gl_version() < request.major * 10 + request.minor) return "got OpenGL " + version;
    if (has_profiles(request)) {
        GLint mask = 0;
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
        const GLint wanted = request.profile == GlProfile::core
                                 ? GL_CONTEXT_CORE_PROFILE_BIT
                                 : GL_CONTEXT_COMPATIBILITY_PROFILE_BIT;
        if ((mask & wanted) == 0) return "got another profile, OpenGL " + version;
    }
    return {};
}

}  // namespace tamarin
