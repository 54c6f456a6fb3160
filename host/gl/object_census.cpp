#include "gl/object_census.h"

#include "gl/gl_handle.h"

namespace tamarin::gl {

std::string ObjectCensus::text() const {
    return "programs " + std::to_string(programs) + ", shaders " + std::to_string(shaders) + ", buffers " +
           std::to_string(buffers) + ", textures " + std::to_string(textures) + ", samplers " +
           std::to_string(samplers) + ", framebuffers " + std::to_string(framebuffers) + ", renderbuffers " +
           std::to_string(renderbuffers) + ", vertex arrays " + std::to_string(vertex_arrays) + ", queries " +
           std::to_string(queries);
}

ObjectCensus count_objects() {
    ObjectCensus census;
    // Names of every kind come from small counters; a margin covers objects made without a handle.
    const GLuint highest = g_highest_name.load(std::memory_order_relaxed) + 256;
    for (GLuint name = 1; name <= highest; ++name) {
        census.programs += glIsProgram(name) == GL_TRUE;
        census.shaders += glIsShader(name) == GL_TRUE;
        census.buffers += glIsBuffer(name) == GL_TRUE;
        census.textures += glIsTexture(name) == GL_TRUE;
        census.samplers += glIsSampler(name) == GL_TRUE;
        census.framebuffers += glIsFramebuffer(name) == GL_TRUE;
        census.renderbuffers += glIsRenderbuffer(name) == GL_TRUE;
        census.vertex_arrays += glIsVertexArray(name) == GL_TRUE;
        census.queries += glIsQuery(name) == GL_TRUE;
    }
    return census;
}

}  // namespace tamarin::gl
