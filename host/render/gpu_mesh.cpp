#include "render/gpu_mesh.h"

#include <cstddef>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace tamarin {
namespace {

enum class Attribute { position, normal, tangent, texcoord, color, texcoord1, none };
constexpr const char* k_attribute_names[] = {"position", "normal", "tangent", "texcoord", "color", "texcoord1"};

Attribute attribute_for(const std::string& name) {
    if (name == "a_position" || name == "gl_Vertex") return Attribute::position;
    if (name == "a_normal" || name == "gl_Normal") return Attribute::normal;
    if (name == "a_tangent") return Attribute::tangent;
    // One texture-coordinate set: every unit reads the surface's (u, v).
    // The second set where a model has one (texcoord1 falls back to the first otherwise); the
    // other units read the first set.
    if (name == "a_texcoord1" || name == "gl_MultiTexCoord1") return Attribute::texcoord1;
    if (name == "a_texcoord" || name == "a_texcoord0" || name.rfind("gl_MultiTexCoord", 0) == 0)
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
        case Attribute::texcoord1: return 2;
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
    if (a == Attribute::texcoord1) {
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            const glm::vec2 t = i < mesh.texcoords1.size() ? mesh.texcoords1[i] : mesh.vertices[i].texcoord;
            out.insert(out.end(), {t.x, t.y});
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
            case Attribute::texcoord1:
            case Attribute::none: return out;
        }
        out.insert(out.end(), first, first + components_of(a));
    }
    return out;
}

}  // namespace

std::string GpuMesh::mesh_streams() const {
    if (m_source.vertices.empty()) {
        std::string list;
        for (const auto& a : m_source.attributes)
            list += (list.empty() ? "" : ", ") + a.name + " (" + attribute_type_name(a.type) + ")";
        return list.empty() ? std::string("none") : list;
    }
    return std::string("position, normal, tangent, texcoord") + (m_source.colors.empty() ? "" : ", color") +
           (m_source.texcoords1.empty() ? "" : ", texcoord1");
}

const char* GpuMesh::supplied_inputs() {
    return "a_position, a_normal, a_tangent, a_texcoord (a_texcoord0), a_texcoord1, a_color, gl_Vertex, "
           "gl_Normal, gl_Color, gl_MultiTexCoord0…7";
}

GpuMesh::GpuMesh(Mesh mesh)
    : m_source(std::move(mesh)), m_named_streams(m_source.attributes.size()),
      m_index_count(static_cast<GLsizei>(m_source.indices.size())) {
    // No indices (a workspace's own vertices may have none): glDrawArrays, and no index buffer.
    if (m_source.indices.empty()) return;
    m_indices = gl::Buffer::create();
    glNamedBufferStorage(m_indices.name(),
                         static_cast<GLsizeiptr>(m_source.indices.size() * sizeof(std::uint32_t)),
                         m_source.indices.data(), 0);
}

GLuint GpuMesh::named_stream(std::size_t i) const {
    gl::Buffer& buffer = m_named_streams[i];
    if (!buffer) {
        const std::vector<std::uint32_t>& words = m_source.attributes[i].words;
        buffer = gl::Buffer::create();
        glNamedBufferStorage(buffer.name(), static_cast<GLsizeiptr>(words.size() * sizeof(std::uint32_t)), words.data(), 0);
    }
    return buffer.name();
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
    for (std::size_t i = 0; i < m_named_streams.size(); ++i)
        if (m_named_streams[i]) bytes += m_source.attributes[i].words.size() * sizeof(std::uint32_t);
    return bytes;
}

std::size_t GpuMesh::all_attribute_bytes() const {
    std::size_t bytes = m_source.indices.size() * sizeof(std::uint32_t) + m_source.vertices.size() * sizeof(Vertex) +
                        m_source.colors.size() * sizeof(glm::vec4) + m_source.texcoords1.size() * sizeof(glm::vec2);
    for (const auto& a : m_source.attributes) bytes += a.words.size() * sizeof(std::uint32_t);
    return bytes;
}

std::string GpuMesh::uploaded_attributes() const {
    std::string list;
    for (std::size_t a = 0; a < m_streams.size(); ++a)
        if (m_streams[a]) list += (list.empty() ? "" : ", ") + std::string(k_attribute_names[a]);
    for (std::size_t i = 0; i < m_named_streams.size(); ++i)
        if (m_named_streams[i]) list += (list.empty() ? "" : ", ") + m_source.attributes[i].name;
    return list;
}

namespace {

// The scalar kind a reflected input type reads: float (and double, matrices: fed as float), int
// or uint. A stream of another kind would arrive as garbage, so it is refused, not bound.
AttributeScalar scalar_of(GLenum type) {
    switch (type) {
        case GL_INT: case GL_INT_VEC2: case GL_INT_VEC3: case GL_INT_VEC4: return AttributeScalar::i32;
        case GL_UNSIGNED_INT: case GL_UNSIGNED_INT_VEC2: case GL_UNSIGNED_INT_VEC3: case GL_UNSIGNED_INT_VEC4:
            return AttributeScalar::u32;
        default: return AttributeScalar::f32;
    }
}

GLenum gl_scalar(AttributeScalar s) {
    switch (s) {
        case AttributeScalar::f32: return GL_FLOAT;
        case AttributeScalar::i32: return GL_INT;
        case AttributeScalar::u32: return GL_UNSIGNED_INT;
    }
    return GL_FLOAT;
}

GLenum gl_primitive(Primitive p) {
    switch (p) {
        case Primitive::points: return GL_POINTS;
        case Primitive::lines: return GL_LINES;
        case Primitive::line_strip: return GL_LINE_STRIP;
        case Primitive::line_loop: return GL_LINE_LOOP;
        case Primitive::triangles: return GL_TRIANGLES;
        case Primitive::triangle_strip: return GL_TRIANGLE_STRIP;
        case Primitive::triangle_fan: return GL_TRIANGLE_FAN;
        case Primitive::quads: return GL_QUADS;
        case Primitive::quad_strip: return GL_QUAD_STRIP;
    }
    return GL_TRIANGLES;
}

// The compatibility profile's vertex inputs, each fed by its own client array; `sizes` lists the
// component counts its pointer call accepts as bits (glNormalPointer only 3, glFogCoordPointer 1).
struct LegacyInput {
    unsigned sizes = 0;  // bit n: n components
    bool fits(GLint n) const { return n > 0 && n < 8 && (sizes >> n & 1u) != 0; }
};
constexpr std::string_view k_multi_tex_coord = "gl_MultiTexCoord";

std::optional<LegacyInput> legacy_input(const std::string& name) {
    if (name == "gl_Vertex") return LegacyInput{0b11100};
    if (name == "gl_Normal") return LegacyInput{0b1000};
    if (name == "gl_Color") return LegacyInput{0b11000};
    if (name == "gl_SecondaryColor") return LegacyInput{0b1000};
    if (name == "gl_FogCoord") return LegacyInput{0b10};
    if (name.rfind(k_multi_tex_coord, 0) == 0 && name.size() == k_multi_tex_coord.size() + 1 &&
        name.back() >= '0' && name.back() <= '7')
        return LegacyInput{0b11110};
    return std::nullopt;
}

// Points the built-in `name`'s client array (recorded in the bound vertex array) at `buffer`,
// floats of `components` every `stride` bytes; the caller checked the count fits.
void bind_legacy_array(const std::string& name, GLuint buffer, GLint components, GLsizei stride) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    if (name == "gl_Vertex") {
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(components, GL_FLOAT, stride, nullptr);
    } else if (name == "gl_Normal") {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, stride, nullptr);
    } else if (name == "gl_Color") {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(components, GL_FLOAT, stride, nullptr);
    } else if (name == "gl_SecondaryColor") {
        glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
        glSecondaryColorPointer(components, GL_FLOAT, stride, nullptr);
    } else if (name == "gl_FogCoord") {
        glEnableClientState(GL_FOG_COORD_ARRAY);
        glFogCoordPointer(GL_FLOAT, stride, nullptr);
    } else {
        const int unit = name.back() - '0';
        glClientActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(components, GL_FLOAT, stride, nullptr);
        glClientActiveTexture(GL_TEXTURE0);
    }
}

std::string sizes_text(const LegacyInput& legacy) {
    std::string text;
    for (GLint n = 1; n < 8; ++n)
        if (legacy.fits(n)) text += (text.empty() ? "" : " or ") + std::to_string(n);
    return text;
}

}  // namespace

gl::VertexArray GpuMesh::make_vertex_array(const gl::ProgramReflection& reflection,
                                           const std::string& program_file,
                                           Diagnostics& report,
                                           const std::map<std::string, std::string>& streams,
                                           const std::vector<ConstantInput>& constants) const {
    gl::VertexArray vao = gl::VertexArray::create();
    if (m_indices) glVertexArrayElementBuffer(vao.name(), m_indices.name());
    const bool has_builtin_streams = !m_source.vertices.empty();
    bool bound_legacy_array = false;
    const auto not_bound = [&](const std::string& why) { report.add(Diagnostic::warning(program_file, 0, 0, why)); };
    for (const auto& input : reflection.inputs) {
        if (std::any_of(constants.begin(), constants.end(), [&](const ConstantInput& c) { return c.name == input.name; }))
            continue;  // no array: the constant set before each draw
        // [technique.attributes] maps any input, a built-in (gl_Vertex = "vertex") too.
        const auto mapped = streams.find(input.name);
        const std::string& source_name = mapped != streams.end() ? mapped->second : input.name;
        const std::optional<LegacyInput> legacy = input.is_builtin() ? legacy_input(input.name) : std::nullopt;
        const auto legacy_fits = [&](GLint components) {
            if (legacy->fits(components)) return true;
            not_bound("built-in input '" + input.name + "' takes " + sizes_text(*legacy) + " components but '" +
                      source_name + "' has " + std::to_string(components) + ", so it is not bound");
            return false;
        };
        // `stride`: a built-in colour stream's four floats feed gl_SecondaryColor's three.
        const auto bind_legacy = [&](GLuint buffer, GLint components, GLint stride_components) {
            if (!legacy_fits(components)) return;
            if (!bound_legacy_array) {
                glBindVertexArray(vao.name());
                bound_legacy_array = true;
            }
            bind_legacy_array(input.name, buffer, components,
                              static_cast<GLsizei>(stride_components * static_cast<GLint>(sizeof(float))));
        };
        // A stream the workspace named wins: an inline a_position is that, not the built-in one.
        // A built-in reads one only when [technique.attributes] maps it (gl_ names are not
        // attribute names).
        const MeshAttribute* named =
            input.is_builtin() && mapped == streams.end() ? nullptr : m_source.attribute(source_name);
        if (named) {
            if (scalar_of(input.type) != named->type.scalar) {
                not_bound("active input '" + input.name + "' is " + gl::glsl_type_name(input.type) +
                          " but the mesh's attribute '" + named->name + "' is " + attribute_type_name(named->type) +
                          "; integer and float attributes do not convert, so it is not bound");
                continue;
            }
            const auto index = static_cast<std::size_t>(named - m_source.attributes.data());
            const GLint components = named->type.components;
            if (input.is_builtin()) {
                if (legacy) bind_legacy(named_stream(index), components, components);
                continue;
            }
            const auto location = static_cast<GLuint>(input.location);
            // One buffer binding per input location: at most GL_MAX_VERTEX_ATTRIBS of each.
            glVertexArrayVertexBuffer(vao.name(), location, named_stream(index), 0,
                                      static_cast<GLsizei>(components * static_cast<GLint>(sizeof(std::uint32_t))));
            glEnableVertexArrayAttrib(vao.name(), location);
            if (named->type.scalar == AttributeScalar::f32)
                glVertexArrayAttribFormat(vao.name(), location, components, GL_FLOAT, GL_FALSE, 0);
            else
                glVertexArrayAttribIFormat(vao.name(), location, components, gl_scalar(named->type.scalar), 0);
            glVertexArrayAttribBinding(vao.name(), location, location);
            continue;
        }
        Attribute attribute = has_builtin_streams ? attribute_for(input.name) : Attribute::none;
        if (mapped != streams.end() && has_builtin_streams)
            for (int a = 0; a < static_cast<int>(Attribute::none); ++a)
                if (mapped->second == k_attribute_names[a]) attribute = static_cast<Attribute>(a);
        // Without a second set texcoord1 is the first: its buffer, not an equal copy of it.
        if (attribute == Attribute::texcoord1 && m_source.texcoords1.empty()) attribute = Attribute::texcoord;
        if (attribute == Attribute::none) {
            if (!input.is_builtin() || (!has_builtin_streams && legacy))
                not_bound("active input '" + input.name + "' has no source; the mesh has the streams " + mesh_streams() +
                          " (map one in [technique.attributes], e.g. " + input.name + " = \"" +
                          (has_builtin_streams ? std::string("tangent") : m_source.attributes.front().name) + "\")" +
                          (has_builtin_streams ? std::string("; the host supplies ") + supplied_inputs()
                                               : std::string()));
            continue;  // gl_VertexID, gl_InstanceID … need no array
        }
        const GLint components = components_of(attribute);
        const GLuint buffer = stream(static_cast<int>(attribute));
        if (!input.is_builtin()) {
            const auto location = static_cast<GLuint>(input.location);
            glVertexArrayVertexBuffer(vao.name(), location, buffer, 0,
                                      static_cast<GLsizei>(components * static_cast<GLint>(sizeof(float))));
            glEnableVertexArrayAttrib(vao.name(), location);
            glVertexArrayAttribFormat(vao.name(), location, components, GL_FLOAT, GL_FALSE, 0);
            glVertexArrayAttribBinding(vao.name(), location, location);
            continue;
        }
        // Compatibility profile built-ins: the fixed-function client arrays, recorded in the VAO.
        // A colour stream feeds gl_SecondaryColor its rgb (GL takes three components there).
        if (legacy)
            bind_legacy(buffer, input.name == "gl_SecondaryColor" && components == 4 ? 3 : components, components);
    }
    if (bound_legacy_array) {
        glBindVertexArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }
    return vao;
}

std::vector<ConstantInput> constant_inputs(const gl::ProgramReflection& reflection,
                                           const std::map<std::string, std::vector<double>>& constants,
                                           const std::string& program_file, Diagnostics& report) {
    std::vector<ConstantInput> out;
    for (const auto& input : reflection.inputs) {
        const auto given = constants.find(input.name);
        if (given == constants.end()) continue;
        ConstantInput constant{input.name, input.location, scalar_of(input.type), {0.0, 0.0, 0.0, 1.0}};
        std::copy_n(given->second.begin(), std::min<std::size_t>(given->second.size(), 4), constant.value.begin());
        const auto refuse = [&](const std::string& why) {
            report.add(Diagnostic::warning(program_file, 0, 0, "active input '" + input.name + "' " + why +
                                                                   ", so its constant is not set"));
        };
        if (input.is_builtin() && (input.name == "gl_Vertex" || !legacy_input(input.name))) {
            refuse("is not a current value GL keeps (gl_Vertex starts a vertex)");
            continue;
        }
        if (constant.scalar != AttributeScalar::f32 &&
            std::any_of(constant.value.begin(), constant.value.end(), [&](double v) {
                return v != std::floor(v) || v < (constant.scalar == AttributeScalar::u32 ? 0.0 : -2147483648.0) ||
                       v > (constant.scalar == AttributeScalar::u32 ? 4294967295.0 : 2147483647.0);
            })) {
            refuse(std::string("is ") + gl::glsl_type_name(input.type) + " but its constant is not integers of that range");
            continue;
        }
        out.push_back(constant);
    }
    return out;
}

void set_constant_inputs(const std::vector<ConstantInput>& inputs, bool reset) {
    for (const auto& input : inputs) {
        std::array<double, 4> v = input.value;
        if (reset) v = input.name == "gl_Color" ? std::array<double, 4>{1.0, 1.0, 1.0, 1.0}
                     : input.name == "gl_Normal" ? std::array<double, 4>{0.0, 0.0, 1.0, 1.0}
                                                 : std::array<double, 4>{0.0, 0.0, 0.0, 1.0};
        const auto f = [&](std::size_t i) { return static_cast<GLfloat>(v[i]); };
        if (input.location >= 0) {
            const auto location = static_cast<GLuint>(input.location);
            if (input.scalar == AttributeScalar::i32)
                glVertexAttribI4i(location, static_cast<GLint>(v[0]), static_cast<GLint>(v[1]), static_cast<GLint>(v[2]),
                                  static_cast<GLint>(v[3]));
            else if (input.scalar == AttributeScalar::u32)
                glVertexAttribI4ui(location, static_cast<GLuint>(v[0]), static_cast<GLuint>(v[1]),
                                   static_cast<GLuint>(v[2]), static_cast<GLuint>(v[3]));
            else glVertexAttrib4f(location, f(0), f(1), f(2), f(3));
        } else if (input.name == "gl_Normal") {
            glNormal3f(f(0), f(1), f(2));
        } else if (input.name == "gl_Color") {
            glColor4f(f(0), f(1), f(2), f(3));
        } else if (input.name == "gl_SecondaryColor") {
            glSecondaryColor3f(f(0), f(1), f(2));
        } else if (input.name == "gl_FogCoord") {
            glFogCoordf(f(0));
        } else {  // gl_MultiTexCoordN (constant_inputs() kept only legacy inputs)
            glMultiTexCoord4f(static_cast<GLenum>(GL_TEXTURE0 + (input.name.back() - '0')), f(0), f(1), f(2), f(3));
        }
    }
}

void GpuMesh::draw(const gl::VertexArray& vao) const { draw(vao, gl_primitive(m_source.primitive)); }

void GpuMesh::draw(const gl::VertexArray& vao, GLenum mode) const {
    glBindVertexArray(vao.name());
    if (m_indices) glDrawElements(mode, m_index_count, GL_UNSIGNED_INT, nullptr);
    else glDrawArrays(mode, 0, static_cast<GLsizei>(m_source.vertex_count()));
    glBindVertexArray(0);
}

}  // namespace tamarin
