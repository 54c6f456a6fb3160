#include "render/gpu_mesh.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace tamarin {
namespace {

enum class Attribute { position, normal, tangent, texcoord, color, none };
constexpr const char* k_attribute_names[] = {"position", "normal", "tangent", "texcoord", "color"};

Attribute attribute_for(const std::string& name) {
    if (name == "a_position" || name == "gl_Vertex") return Attribute::position;
    if (name == "a_normal" || name == "gl_Normal") return Attribute::normal;
    if (name == "a_tangent") return Attribute::tangent;
    // One texture-coordinate set: every unit reads the surface's (u, v).
    if (name == "a_texcoord" || name == "a_texcoord0" || name == "a_texcoord1" ||
        name.rfind("gl_MultiTexCoord", 0) == 0)
        return Attribute::texcoord;
    if (name == "a_color" || name == "gl_Color") return Attribute::color;
    return Attribute::none;
}

// Floats per vertex in each stream.
GLint components_of(Attribute a) {
    switch (a) {
        case Attribute::position: return 3;
        case Attribute::normal: return 3;
        case Attribute::tangent: return 4;
        case Attribute::texcoord: return 2;
        case Attribute::color: return 4;
        case Attribute::none: break;
    }
    return 0;
}

std::vector<float> pack(const Mesh& mesh, Attribute a) {
    std::vector<float> out;
    out.reserve(mesh.vertices.size() * static_cast<std::size_t>(components_of(a)));
    if (a == Attribute::color) {
        // A mesh without colours (every built-in one) is white: a_color then scales nothing.
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            const glm::vec4 c = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(1.0f);
            out.insert(out.end(), {c.r, c.g, c.b, c.a});
        }
        return out;
    }
    for (const Vertex& v : mesh.vertices) {
        const float* first = nullptr;
        switch (a) {
            case Attribute::position: first = &v.position.x; break;
            case Attribute::normal: first = &v.normal.x; break;
            case Attribute::tangent: first = &v.tangent.x; break;
            case Attribute::texcoord: first = &v.texcoord.x; break;
            case Attribute::color:
            case Attribute::none: return out;
        }
        out.insert(out.end(), first, first + components_of(a));
    }
    return out;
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

std::string GpuMesh::mesh_streams() const {
    return std::string("position, normal, tangent, texcoord") + (m_source.colors.empty() ? "" : ", color");
}

const char* GpuMesh::supplied_inputs() {
    return "a_position, a_normal, a_tangent, a_texcoord (a_texcoord0, a_texcoord1), a_color, gl_Vertex, "
           "gl_Normal, gl_Color, gl_MultiTexCoord0…7";
}

GpuMesh::GpuMesh(Mesh mesh)
    : m_source(std::move(mesh)), m_indices(gl::Buffer::create()),
      m_index_count(static_cast<GLsizei>(m_source.indices.size())) {
    glNamedBufferStorage(m_indices.name(),
                         static_cast<GLsizeiptr>(m_source.indices.size() * sizeof(std::uint32_t)),
                         m_source.indices.data(), 0);
}

GLuint GpuMesh::stream(int attribute) const {
    gl::Buffer& buffer = m_streams[static_cast<std::size_t>(attribute)];
    if (!buffer) {
        const std::vector<float> data = pack(m_source, static_cast<Attribute>(attribute));
        buffer = gl::Buffer::create();
        glNamedBufferStorage(buffer.name(), static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), 0);
    }
    return buffer.name();
}

std::size_t GpuMesh::uploaded_bytes() const {
    std::size_t bytes = m_source.indices.size() * sizeof(std::uint32_t);
    for (std::size_t a = 0; a < m_streams.size(); ++a)
        if (m_streams[a])
            bytes += m_source.vertices.size() * sizeof(float) *
                     static_cast<std::size_t>(components_of(static_cast<Attribute>(a)));
    return bytes;
}

std::size_t GpuMesh::all_attribute_bytes() const {
    return m_source.indices.size() * sizeof(std::uint32_t) + m_source.vertices.size() * sizeof(Vertex) +
           m_source.colors.size() * sizeof(glm::vec4);
}

std::string GpuMesh::uploaded_attributes() const {
    std::string list;
    for (std::size_t a = 0; a < m_streams.size(); ++a)
        if (m_streams[a]) list += (list.empty() ? "" : ", ") + std::string(k_attribute_names[a]);
    return list;
}

gl::VertexArray GpuMesh::make_vertex_array(const gl::ProgramReflection& reflection,
                                           const std::string& program_file,
                                           Diagnostics& report,
                                           const std::map<std::string, std::string>& streams) const {
    gl::VertexArray vao = gl::VertexArray::create();
    glVertexArrayElementBuffer(vao.name(), m_indices.name());
    bool bound_legacy_array = false;
    for (const auto& input : reflection.inputs) {
        Attribute attribute = attribute_for(input.name);
        if (const auto mapped = streams.find(input.name); mapped != streams.end() && !input.is_builtin())
            for (int a = 0; a < static_cast<int>(Attribute::none); ++a)
                if (mapped->second == k_attribute_names[a]) attribute = static_cast<Attribute>(a);
        if (attribute == Attribute::none) {
            if (!input.is_builtin())
                report.add(Diagnostic::warning(program_file, 0, 0,
                                               "active input '" + input.name + "' has no source; the mesh has the streams " +
                                                   mesh_streams() + " (map one in [technique.attributes], e.g. " +
                                                   input.name + " = \"tangent\"); the host supplies " +
                                                   supplied_inputs()));
            continue;  // gl_VertexID, gl_InstanceID … need no array
        }
        const GLint components = components_of(attribute);
        const GLuint buffer = stream(static_cast<int>(attribute));
        if (!input.is_builtin()) {
            // One buffer binding per attribute stream, numbered like the streams.
            const auto binding = static_cast<GLuint>(attribute);
            const auto location = static_cast<GLuint>(input.location);
            glVertexArrayVertexBuffer(vao.name(), binding, buffer, 0,
                                      static_cast<GLsizei>(components * static_cast<GLint>(sizeof(float))));
            glEnableVertexArrayAttrib(vao.name(), location);
            glVertexArrayAttribFormat(vao.name(), location, components, GL_FLOAT, GL_FALSE, 0);
            glVertexArrayAttribBinding(vao.name(), location, binding);
            continue;
        }
        // Compatibility profile built-ins: the fixed-function client arrays, recorded in the VAO.
        if (!bound_legacy_array) {
            glBindVertexArray(vao.name());
            bound_legacy_array = true;
        }
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        if (attribute == Attribute::position) {
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(components, GL_FLOAT, 0, nullptr);
        } else if (attribute == Attribute::normal) {
            glEnableClientState(GL_NORMAL_ARRAY);
            glNormalPointer(GL_FLOAT, 0, nullptr);
        } else if (attribute == Attribute::color) {
            glEnableClientState(GL_COLOR_ARRAY);
            glColorPointer(components, GL_FLOAT, 0, nullptr);
        } else if (attribute == Attribute::texcoord) {
            const int unit = std::stoi(input.name.substr(std::string("gl_MultiTexCoord").size()));
            glClientActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(components, GL_FLOAT, 0, nullptr);
            glClientActiveTexture(GL_TEXTURE0);
        }
    }
    if (bound_legacy_array) {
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
