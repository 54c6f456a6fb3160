// A built-in mesh in GPU buffers, and the vertex arrays that feed it to a program: each
// active input is matched by name to a mesh attribute, and built-ins (gl_Vertex …) are fed
// through the compatibility profile's client arrays. Each attribute is its own tightly packed
// stream, uploaded the first time a linked program reads it: an attribute no program uses is
// never uploaded (basic texturing sends positions and texcoords, 20 of the 48 bytes a vertex has).
#pragma once

#include <array>
#include <cstddef>
#include <map>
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
    explicit GpuMesh(Mesh mesh);

    // A vertex array for `program`; warnings name inputs the host cannot supply.
    // `streams` maps other input names to the streams ("position" … "color"), from
    // [technique.attributes].
    gl::VertexArray make_vertex_array(const gl::ProgramReflection& reflection,
                                      const std::string& program_file,
                                      Diagnostics& report,
                                      const std::map<std::string, std::string>& streams = {}) const;
    void draw(const gl::VertexArray& vao) const;
    GLsizei index_count() const { return m_index_count; }

    // The input names the host supplies, for messages and documentation.
    static const char* supplied_inputs();
    // The streams this mesh has ("position, normal, tangent, texcoord[, color]").
    std::string mesh_streams() const;

    // Vertex and index bytes on the GPU so far, and the attributes uploaded ("position, texcoord").
    std::size_t uploaded_bytes() const;
    std::string uploaded_attributes() const;
    // What uploading every attribute would take, for bench's "only what the scene needs".
    std::size_t all_attribute_bytes() const;

private:
    GLuint stream(int attribute) const;  // the attribute's buffer, uploaded on first use

    Mesh m_source;  // kept: a program built later (a hot reload) may read another attribute
    // A cache filled by the const make_vertex_array(): which streams exist is not observable
    // through the drawing interface, only through uploaded_bytes().
    mutable std::array<gl::Buffer, 5> m_streams;  // position, normal, tangent, texcoord, color
    gl::Buffer m_indices;
    GLsizei m_index_count = 0;
};

}  // namespace tamarin
