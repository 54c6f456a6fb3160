#include "render/gpu_mesh.h"

#include <cstddef>

namespace tamarin {
namespace {

enum class Attribute { position, normal, tangent, texcoord, none };

Attribute attribute_for(const std::string& name) {
    if (name == "a_position" || name == "gl_Vertex") return Attribute::position;
    if (name == "a_normal" || name == "gl_Normal") return Attribute::normal;
    if (name == "a_tangent") return Attribute::tangent;
    // One texture-coordinate set: every unit reads the surface's (u, v).
    if (name == "a_texcoord" || name == "a_texcoord0" || name == "a_texcoord1" ||
        name.rfind("gl_MultiTexCoord", 0) == 0)
        return Attribute::texcoord;
    return Attribute::none;
}

struct AttributeLayout {
    GLint size;
    std::size_t offset;
};

AttributeLayout layout_of(Attribute a) {
    switch (a) {
        case Attribute::position: return {3, offsetof(Vertex, position)};
        case Attribute::normal: return {3, offsetof(Vertex, normal)};
        case Attribute::tangent: return {4, offsetof(Vertex, tangent)};
        case Attribute::texcoord: return {2, offsetof(Vertex, texcoord)};
        case Attribute::none: break;
    }
    return {0, 0};
}

}  // namespace

Mesh fullscreen_triangle() {
    Mesh mesh;
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    const glm::vec4 t(1.0f, 0.0f, 0.0f, 1.0f);
    mesh.vertices = {{{-1.0f, -1.0f, 0.0f}, n, t, {0.0f, 0.0f}},
                     {{3.0f, -1.0f, 0.0f}, n, t, {2.0f, 0.0f}},
                     {{-1.0f, 3.0f, 0.0f}, n, t, {0.0f, 2.0f}}};
    mesh.indices = {0, 1, 2};
    return mesh;
}

const char* GpuMesh::supplied_inputs() {
    return "a_position, a_normal, a_tangent, a_texcoord (a_texcoord0, a_texcoord1), gl_Vertex, "
           "gl_Normal, gl_MultiTexCoord0…7";
}

GpuMesh::GpuMesh(const Mesh& mesh)
    : m_vertices(gl::Buffer::create()), m_indices(gl::Buffer::create()),
      m_index_count(static_cast<GLsizei>(mesh.indices.size())) {
    glNamedBufferStorage(m_vertices.name(),
                         static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                         mesh.vertices.data(), 0);
    glNamedBufferStorage(m_indices.name(),
                         static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                         mesh.indices.data(), 0);
}

gl::VertexArray GpuMesh::make_vertex_array(const gl::ProgramReflection& reflection,
                                           const std::string& program_file,
                                           Diagnostics& report) const {
    gl::VertexArray vao = gl::VertexArray::create();
    glVertexArrayElementBuffer(vao.name(), m_indices.name());
    glVertexArrayVertexBuffer(vao.name(), 0, m_vertices.name(), 0, sizeof(Vertex));
    bool bound_legacy_buffer = false;
    for (const auto& input : reflection.inputs) {
        const Attribute attribute = attribute_for(input.name);
        if (attribute == Attribute::none) {
            if (!input.is_builtin())
                report.add(Diagnostic::warning(program_file, 0, 0,
                                               "active input '" + input.name +
                                                   "' has no source; the host supplies " +
                                                   supplied_inputs()));
            continue;  // gl_VertexID, gl_InstanceID … need no array
        }
        const AttributeLayout layout = layout_of(attribute);
        if (!input.is_builtin()) {
            const auto location = static_cast<GLuint>(input.location);
            glEnableVertexArrayAttrib(vao.name(), location);
            glVertexArrayAttribFormat(vao.name(), location, layout.size, GL_FLOAT, GL_FALSE,
                                      static_cast<GLuint>(layout.offset));
            glVertexArrayAttribBinding(vao.name(), location, 0);
            continue;
        }
        // Compatibility profile built-ins: the fixed-function client arrays, recorded in the VAO.
        if (!bound_legacy_buffer) {
            glBindVertexArray(vao.name());
            glBindBuffer(GL_ARRAY_BUFFER, m_vertices.name());
            bound_legacy_buffer = true;
        }
        const auto* offset = reinterpret_cast<const void*>(layout.offset);
        if (attribute == Attribute::position) {
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(layout.size, GL_FLOAT, sizeof(Vertex), offset);
        } else if (attribute == Attribute::normal) {
            glEnableClientState(GL_NORMAL_ARRAY);
            glNormalPointer(GL_FLOAT, sizeof(Vertex), offset);
        } else if (attribute == Attribute::texcoord) {
            const int unit = std::stoi(input.name.substr(std::string("gl_MultiTexCoord").size()));
            glClientActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(layout.size, GL_FLOAT, sizeof(Vertex), offset);
            glClientActiveTexture(GL_TEXTURE0);
        }
    }
    if (bound_legacy_buffer) {
        glBindVertexArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }
    return vao;
}

void GpuMesh::draw(const gl::VertexArray& vao) const {
    glBindVertexArray(vao.name());
    glDrawElements(GL_TRIANGLES, m_index_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

}  // namespace tamarin
