// A mesh in GPU buffers, and the vertex arrays that feed it to a program: each active input is
// matched by name to a mesh attribute (a stream the workspace gave by that name first, then the
// built-in streams), and built-ins (gl_Vertex …) are fed through the compatibility profile's
// client arrays. Integer attributes go through glVertexArrayAttribIFormat, so they arrive exactly. Each attribute is its own tightly packed
// stream, uploaded the first time a linked program reads it: an attribute no program uses is
// never uploaded (basic texturing sends positions and texcoords, 20 of the 48 bytes a vertex has).
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "gl/gl_handle.h"
#include "gl/program_reflection.h"
#include "scene/mesh.h"

namespace tamarin {

// A vertex input fed a constant instead of an array ([technique.attributes] Tangent = [1, 0, 0]):
// what glVertexAttrib4f gives a shader. A current value is context state, not the vertex
// array's, so it is set before every draw and GL's initial value put back after it.
struct ConstantInput {
    std::string name;            // "Tangent", or a built-in: gl_Normal, gl_Color, gl_MultiTexCoord1 …
    GLint location = -1;         // -1 for built-ins
    AttributeScalar scalar = AttributeScalar::f32;
    std::array<double, 4> value{0.0, 0.0, 0.0, 1.0};
};

// The program's active inputs that `constants` names; a warning for one that cannot take a
// constant (gl_Vertex, which starts a vertex; an integer input given a fraction).
std::vector<ConstantInput> constant_inputs(const gl::ProgramReflection& reflection,
                                           const std::map<std::string, std::vector<double>>& constants,
                                           const std::string& program_file, Diagnostics& report);
// Sets each input's current value, or with `reset` GL's initial one (white for gl_Color,
// +Z for gl_Normal, (0, 0, 0, 1) for the others).
void set_constant_inputs(const std::vector<ConstantInput>& inputs, bool reset);

class GpuMesh {
public:
    explicit GpuMesh(Mesh mesh);

    // A vertex array for `program`; warnings name inputs the host cannot supply.
    // `streams` maps other input names to the streams ("position" … "color") or to attributes
    // the workspace gave, from [technique.attributes].
    gl::VertexArray make_vertex_array(const gl::ProgramReflection& reflection,
                                      const std::string& program_file,
                                      Diagnostics& report,
                                      const std::map<std::string, std::string>& streams = {},
                                      const std::vector<ConstantInput>& constants = {}) const;
    void draw(const gl::VertexArray& vao) const;
    // The same vertices as another primitive: GL_PATCHES for a tessellated pass.
    void draw(const gl::VertexArray& vao, GLenum mode) const;
    Primitive primitive() const { return m_source.primitive; }
    GLsizei index_count() const { return m_index_count; }

    // The input names the host supplies, for messages and documentation.
    static const char* supplied_inputs();
    // The streams this mesh has ("position, normal, tangent, texcoord[, color]", or the
    // workspace's "a_position (vec3), a_id (int)").
    std::string mesh_streams() const;

    // Vertex and index bytes on the GPU so far, and the attributes uploaded ("position, texcoord").
    std::size_t uploaded_bytes() const;
    std::string uploaded_attributes() const;
    // What uploading every attribute would take, for bench's "only what the scene needs".
    std::size_t all_attribute_bytes() const;

private:
    GLuint stream(int attribute) const;  // the attribute's buffer, uploaded on first use
    GLuint named_stream(std::size_t i) const;  // m_source.attributes[i]'s buffer, likewise

    Mesh m_source;  // kept: a program built later (a hot reload) may read another attribute
    // A cache filled by the const make_vertex_array(): which streams exist is not observable
    // through the drawing interface, only through uploaded_bytes().
    mutable std::array<gl::Buffer, 6> m_streams;  // position, normal, tangent, texcoord, color, texcoord1
    mutable std::vector<gl::Buffer> m_named_streams;  // one per m_source.attributes
    gl::Buffer m_indices;
    GLsizei m_index_count = 0;
};

}  // namespace tamarin
