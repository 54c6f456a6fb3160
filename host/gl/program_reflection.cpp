#include "gl/program_reflection.h"

namespace tamarin::gl {
namespace {

bool has_array_suffix(const std::string& name) {
    return name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0;
}

std::string strip_array_suffix(std::string name) {
    if (has_array_suffix(name)) name.resize(name.size() - 3);
    return name;
}

// The compatibility profile's state that load_legacy_state() writes: matrices, lights, material.
constexpr const char* k_legacy_state_prefixes[] = {
    "gl_ModelView", "gl_Projection", "gl_TextureMatrix", "gl_NormalMatrix", "gl_NormalScale",
    "gl_LightSource", "gl_LightModel", "gl_FrontMaterial", "gl_BackMaterial", "gl_FrontLightModelProduct",
    "gl_BackLightModelProduct", "gl_FrontLightProduct", "gl_BackLightProduct",
};

}  // namespace

std::string resource_name(GLuint program, GLenum interface, GLuint index, GLint length) {
    if (length < 0) {
        const GLenum property = GL_NAME_LENGTH;
        glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &length);
    }
    std::string name(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    GLsizei written = 0;
    glGetProgramResourceName(program, interface, index, static_cast<GLsizei>(name.size()), &written,
                             name.data());
    name.resize(static_cast<std::size_t>(written));
    return name;
}

const ActiveUniform* ProgramReflection::find_uniform(const std::string& name) const {
    for (const auto& u : uniforms)
        if (u.name == name) return &u;
    return nullptr;
}

bool ProgramReflection::uses_builtin(const std::string& prefix) const {
    for (const auto& i : inputs)
        if (i.name.rfind(prefix, 0) == 0) return true;
    for (const auto& u : uniforms)
        if (u.name.rfind(prefix, 0) == 0) return true;
    return false;
}

bool ProgramReflection::reads_legacy_state() const {
    for (const char* prefix : k_legacy_state_prefixes)
        if (uses_builtin(prefix)) return true;
    return false;
}

ProgramReflection reflect_program(GLuint program) {
    ProgramReflection out;
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_PROGRAM_INPUT, GL_ACTIVE_RESOURCES, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLenum props[] = {GL_NAME_LENGTH, GL_TYPE, GL_LOCATION};
        GLint values[3] = {0, 0, -1};
        glGetProgramResourceiv(program, GL_PROGRAM_INPUT, static_cast<GLuint>(i), 3, props, 3,
                               nullptr, values);
        out.inputs.push_back({strip_array_suffix(resource_name(program, GL_PROGRAM_INPUT,
                                                               static_cast<GLuint>(i), values[0])),
                              static_cast<GLenum>(values[1]), values[2]});
    }
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLenum props[] = {GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_LOCATION, GL_BLOCK_INDEX,
                                GL_REFERENCED_BY_VERTEX_SHADER, GL_REFERENCED_BY_FRAGMENT_SHADER,
                                GL_REFERENCED_BY_GEOMETRY_SHADER, GL_REFERENCED_BY_TESS_CONTROL_SHADER,
                                GL_REFERENCED_BY_TESS_EVALUATION_SHADER};
        GLint values[10] = {0, 0, 1, -1, -1, 0, 0, 0, 0, 0};
        glGetProgramResourceiv(program, GL_UNIFORM, static_cast<GLuint>(i), 10, props, 10, nullptr,
                               values);
        if (values[4] != -1) continue;  // uniform blocks are bound as blocks, not here
        const std::string name = resource_name(program, GL_UNIFORM, static_cast<GLuint>(i), values[0]);
        out.uniforms.push_back({strip_array_suffix(name), static_cast<GLenum>(values[1]), values[2], values[3],
                                has_array_suffix(name), values[5] != 0, values[6] != 0, values[7] != 0,
                                values[8] != 0, values[9] != 0});
    }
    return out;
}

namespace {

// Every sampler type GL 4.6 names, with the texture target it reads and whether its texels are
// integers (isampler*, usampler*).
struct SamplerType {
    GLenum type;
    const char* name;
    GLenum target;
    bool integer;
};
constexpr SamplerType k_sampler_types[] = {
    {GL_SAMPLER_1D, "sampler1D", GL_TEXTURE_1D, false},
    {GL_SAMPLER_2D, "sampler2D", GL_TEXTURE_2D, false},
    {GL_SAMPLER_3D, "sampler3D", GL_TEXTURE_3D, false},
    {GL_SAMPLER_CUBE, "samplerCube", GL_TEXTURE_CUBE_MAP, false},
    {GL_SAMPLER_1D_SHADOW, "sampler1DShadow", GL_TEXTURE_1D, false},
    {GL_SAMPLER_2D_SHADOW, "sampler2DShadow", GL_TEXTURE_2D, false},
    {GL_SAMPLER_CUBE_SHADOW, "samplerCubeShadow", GL_TEXTURE_CUBE_MAP, false},
    {GL_SAMPLER_1D_ARRAY, "sampler1DArray", GL_TEXTURE_1D_ARRAY, false},
    {GL_SAMPLER_2D_ARRAY, "sampler2DArray", GL_TEXTURE_2D_ARRAY, false},
    {GL_SAMPLER_1D_ARRAY_SHADOW, "sampler1DArrayShadow", GL_TEXTURE_1D_ARRAY, false},
    {GL_SAMPLER_2D_ARRAY_SHADOW, "sampler2DArrayShadow", GL_TEXTURE_2D_ARRAY, false},
    {GL_SAMPLER_CUBE_MAP_ARRAY, "samplerCubeArray", GL_TEXTURE_CUBE_MAP_ARRAY, false},
    {GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW, "samplerCubeArrayShadow", GL_TEXTURE_CUBE_MAP_ARRAY, false},
    {GL_SAMPLER_2D_RECT, "sampler2DRect", GL_TEXTURE_RECTANGLE, false},
    {GL_SAMPLER_2D_RECT_SHADOW, "sampler2DRectShadow", GL_TEXTURE_RECTANGLE, false},
    {GL_SAMPLER_BUFFER, "samplerBuffer", GL_TEXTURE_BUFFER, false},
    {GL_SAMPLER_2D_MULTISAMPLE, "sampler2DMS", GL_TEXTURE_2D_MULTISAMPLE, false},
    {GL_SAMPLER_2D_MULTISAMPLE_ARRAY, "sampler2DMSArray", GL_TEXTURE_2D_MULTISAMPLE_ARRAY, false},
    {GL_INT_SAMPLER_1D, "isampler1D", GL_TEXTURE_1D, true},
    {GL_INT_SAMPLER_2D, "isampler2D", GL_TEXTURE_2D, true},
    {GL_INT_SAMPLER_3D, "isampler3D", GL_TEXTURE_3D, true},
    {GL_INT_SAMPLER_CUBE, "isamplerCube", GL_TEXTURE_CUBE_MAP, true},
    {GL_INT_SAMPLER_1D_ARRAY, "isampler1DArray", GL_TEXTURE_1D_ARRAY, true},
    {GL_INT_SAMPLER_2D_ARRAY, "isampler2DArray", GL_TEXTURE_2D_ARRAY, true},
    {GL_INT_SAMPLER_CUBE_MAP_ARRAY, "isamplerCubeArray", GL_TEXTURE_CUBE_MAP_ARRAY, true},
    {GL_INT_SAMPLER_2D_RECT, "isampler2DRect", GL_TEXTURE_RECTANGLE, true},
    {GL_INT_SAMPLER_BUFFER, "isamplerBuffer", GL_TEXTURE_BUFFER, true},
    {GL_INT_SAMPLER_2D_MULTISAMPLE, "isampler2DMS", GL_TEXTURE_2D_MULTISAMPLE, true},
    {GL_INT_SAMPLER_2D_MULTISAMPLE_ARRAY, "isampler2DMSArray", GL_TEXTURE_2D_MULTISAMPLE_ARRAY, true},
    {GL_UNSIGNED_INT_SAMPLER_1D, "usampler1D", GL_TEXTURE_1D, true},
    {GL_UNSIGNED_INT_SAMPLER_2D, "usampler2D", GL_TEXTURE_2D, true},
    {GL_UNSIGNED_INT_SAMPLER_3D, "usampler3D", GL_TEXTURE_3D, true},
    {GL_UNSIGNED_INT_SAMPLER_CUBE, "usamplerCube", GL_TEXTURE_CUBE_MAP, true},
    {GL_UNSIGNED_INT_SAMPLER_1D_ARRAY, "usampler1DArray", GL_TEXTURE_1D_ARRAY, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_ARRAY, "usampler2DArray", GL_TEXTURE_2D_ARRAY, true},
    {GL_UNSIGNED_INT_SAMPLER_CUBE_MAP_ARRAY, "usamplerCubeArray", GL_TEXTURE_CUBE_MAP_ARRAY, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_RECT, "usampler2DRect", GL_TEXTURE_RECTANGLE, true},
    {GL_UNSIGNED_INT_SAMPLER_BUFFER, "usamplerBuffer", GL_TEXTURE_BUFFER, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE, "usampler2DMS", GL_TEXTURE_2D_MULTISAMPLE, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE_ARRAY, "usampler2DMSArray", GL_TEXTURE_2D_MULTISAMPLE_ARRAY, true},
};

const SamplerType* sampler_type(GLenum type) {
    for (const auto& s : k_sampler_types)
        if (s.type == type) return &s;
    return nullptr;
}

}  // namespace

bool is_sampler_type(GLenum type) { return sampler_type(type) != nullptr; }

bool is_cube_sampler_type(GLenum type) {
    const SamplerType* s = sampler_type(type);
    return s && (s->target == GL_TEXTURE_CUBE_MAP || s->target == GL_TEXTURE_CUBE_MAP_ARRAY);
}

GLenum sampler_target(GLenum type) {
    const SamplerType* s = sampler_type(type);
    return s ? s->target : 0;
}

bool is_integer_sampler_type(GLenum type) {
    const SamplerType* s = sampler_type(type);
    return s && s->integer;
}

const char* glsl_type_name(GLenum type) {
    switch (type) {
        case GL_FLOAT: return "float";
        case GL_FLOAT_VEC2: return "vec2";
        case GL_FLOAT_VEC3: return "vec3";
        case GL_FLOAT_VEC4: return "vec4";
        case GL_INT: return "int";
        case GL_INT_VEC2: return "ivec2";
        case GL_INT_VEC3: return "ivec3";
        case GL_INT_VEC4: return "ivec4";
        case GL_BOOL: return "bool";
        case GL_FLOAT_MAT2: return "mat2";
        case GL_FLOAT_MAT3: return "mat3";
        case GL_FLOAT_MAT4: return "mat4";
        case GL_FLOAT_MAT2x3: return "mat2x3";
        case GL_FLOAT_MAT2x4: return "mat2x4";
        case GL_FLOAT_MAT3x2: return "mat3x2";
        case GL_FLOAT_MAT3x4: return "mat3x4";
        case GL_FLOAT_MAT4x2: return "mat4x2";
        case GL_FLOAT_MAT4x3: return "mat4x3";
        case GL_BOOL_VEC2: return "bvec2";
        case GL_BOOL_VEC3: return "bvec3";
        case GL_BOOL_VEC4: return "bvec4";
        case GL_UNSIGNED_INT: return "uint";
        case GL_UNSIGNED_INT_VEC2: return "uvec2";
        case GL_UNSIGNED_INT_VEC3: return "uvec3";
        case GL_UNSIGNED_INT_VEC4: return "uvec4";
        case GL_DOUBLE: return "double";
        case GL_DOUBLE_VEC2: return "dvec2";
        case GL_DOUBLE_VEC3: return "dvec3";
        case GL_DOUBLE_VEC4: return "dvec4";
        case GL_DOUBLE_MAT2: return "dmat2";
        case GL_DOUBLE_MAT3: return "dmat3";
        case GL_DOUBLE_MAT4: return "dmat4";
        default: {
            const SamplerType* sampler = sampler_type(type);
            return sampler ? sampler->name : "unknown";
        }
    }
}

}  // namespace tamarin::gl
