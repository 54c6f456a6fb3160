// A built-in mesh in GPU buffers, and the vertex arrays that feed it to a program: each
// active input is matched by name to a mesh attribute, and built-ins (gl_Vertex …) are fed
// through the compatibility profile's client arrays. Unused attributes are not enabled.
#pragma once

#include <string>

#include "core/diagnostic.h"
#include "gl/gl_handle.h"
#include "gl/program_reflection.h"
#include "scene/mesh.h"

namespace tamarin {

// One triangle covering clip space: positions (−1,−1), (3,−1), (−1,3) at z = 0, texcoords
// that reach (0,0)…(1,1) over the visible part, normals +Z.
Mesh fullscreen_triangle();

class GpuMesh {
public:
    explicit GpuMesh(const Mesh& mesh);

    // A vertex array for `program`; warnings name inputs the host cannot supply.
    gl::VertexArray make_vertex_array(const gl::ProgramReflection& reflection,
                                      const std::string& program_file,
                                      Diagnostics& report) const;
    void draw(const gl::VertexArray& vao) const;
    GLsizei index_count() const { return m_index_count; }

    // The input names the host supplies, for messages and documentation.
    static const char* supplied_inputs();

private:
    gl::Buffer m_vertices;
    gl::Buffer m_indices;
    GLsizei m_index_count = 0;
};

}  // namespace tamarin
