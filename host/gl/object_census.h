// How many GL objects of each kind exist in the current context, asked of GL itself (glIs*),
// so that what a plugin, a library or a naked call made counts as much as the host's handles.
// For long-session checks (watch --stats, the soak test): it probes every name up to the
// highest a handle has held, a few hundred thousand calls at most.
#pragma once

#include <cstddef>
#include <string>

namespace tamarin::gl {

struct ObjectCensus {
    std::size_t programs = 0, shaders = 0, buffers = 0, textures = 0, samplers = 0, framebuffers = 0,
                renderbuffers = 0, vertex_arrays = 0, queries = 0;
    std::size_t total() const {
        return programs + shaders + buffers + textures + samplers + framebuffers + renderbuffers + vertex_arrays +
               queries;
    }
    std::string text() const;  // "programs 2, shaders 0, buffers 5, …"
};

// Needs a current context.
ObjectCensus count_objects();

}  // namespace tamarin::gl
