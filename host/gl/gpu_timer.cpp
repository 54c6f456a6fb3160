#include "gl/gpu_timer.h"

#include <epoxy/gl.h>

#include <string>

namespace tamarin::gl {

bool timer_measures_rasterisation() {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (!renderer) return false;
    const std::string name = renderer;
    for (const char* software : {"llvmpipe", "softpipe", "swrast", "SWR"})
        if (name.find(software) != std::string::npos) return false;
    return true;
}

}  // namespace tamarin::gl
