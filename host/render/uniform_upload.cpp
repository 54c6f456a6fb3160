#include "render/uniform_upload.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "plan/semantic_value.h"
#include "plan/uniform_plan.h"
#include "plugin/plugin_instance.h"
#include "plugin/uniform_type.h"
#include "render/technique_pass.h"

namespace tamarin {

std::optional<tam_uniform_type> uniform_type_of(GLenum gl_type) {
    switch (gl_type) {
        case GL_FLOAT: return TAM_TYPE_FLOAT;
        case GL_FLOAT_VEC2: return TAM_TYPE_VEC2;
        case GL_FLOAT_VEC3: return TAM_TYPE_VEC3;
        case GL_FLOAT_VEC4: return TAM_TYPE_VEC4;
        case GL_INT: return TAM_TYPE_INT;
        case GL_INT_VEC2: return TAM_TYPE_IVEC2;
        case GL_INT_VEC3: return TAM_TYPE_IVEC3;
        case GL_INT_VEC4: return TAM_TYPE_IVEC4;
        case GL_UNSIGNED_INT: return TAM_TYPE_UINT;
        case GL_UNSIGNED_INT_VEC2: return TAM_TYPE_UVEC2;
        case GL_UNSIGNED_INT_VEC3: return TAM_TYPE_UVEC3;
        case GL_UNSIGNED_INT_VEC4: return TAM_TYPE_UVEC4;
        case GL_BOOL: return TAM_TYPE_BOOL;
        case GL_BOOL_VEC2: return TAM_TYPE_BVEC2;
        case GL_BOOL_VEC3: return TAM_TYPE_BVEC3;
        case GL_BOOL_VEC4: return TAM_TYPE_BVEC4;
        case GL_DOUBLE: return TAM_TYPE_DOUBLE;
        case GL_DOUBLE_VEC2: return TAM_TYPE_DVEC2;
        case GL_DOUBLE_VEC3: return TAM_TYPE_DVEC3;
        case GL_DOUBLE_VEC4: return TAM_TYPE_DVEC4;
        case GL_FLOAT_MAT2: return TAM_TYPE_MAT2;
        case GL_FLOAT_MAT3: return TAM_TYPE_MAT3;
        case GL_FLOAT_MAT4: return TAM_TYPE_MAT4;
        case GL_FLOAT_MAT2x3: return TAM_TYPE_MAT2X3;
        case GL_FLOAT_MAT2x4: return TAM_TYPE_MAT2X4;
        case GL_FLOAT_MAT3x2: return TAM_TYPE_MAT3X2;
        case GL_FLOAT_MAT3x4: return TAM_TYPE_MAT3X4;
        case GL_FLOAT_MAT4x2: return TAM_TYPE_MAT4X2;
        case GL_FLOAT_MAT4x3: return TAM_TYPE_MAT4X3;
        case GL_DOUBLE_MAT2: return TAM_TYPE_DMAT2;
        case GL_DOUBLE_MAT3: return TAM_TYPE_DMAT3;
        case GL_DOUBLE_MAT4: return TAM_TYPE_DMAT4;
        case GL_DOUBLE_MAT2x3: return TAM_TYPE_DMAT2X3;
        case GL_DOUBLE_MAT2x4: return TAM_TYPE_DMAT2X4;
        case GL_DOUBLE_MAT3x2: return TAM_TYPE_DMAT3X2;
        case GL_DOUBLE_MAT3x4: return TAM_TYPE_DMAT3X4;
        case GL_DOUBLE_MAT4x2: return TAM_TYPE_DMAT4X2;
        case GL_DOUBLE_MAT4x3: return TAM_TYPE_DMAT4X3;
        default: return std::nullopt;
    }
}

namespace {

template <class T>
std::vector<T> converted(const double* values, std::size_t count) {
    std::vector<T> out(count);
    for (std::size_t k = 0; k < count; ++k) {
        if constexpr (std::is_floating_point_v<T>) out[k] = static_cast<T>(values[k]);
        else out[k] = static_cast<T>(std::llround(values[k]));  // whole numbers, checked by the plan
    }
    return out;
}

}  // namespace

void upload_uniform(GLuint program, GLint location, tam_uniform_type type, GLsizei elements,
                    const double* values) {
    const UniformTypeInfo* info = uniform_type_info(type);
    if (!info || elements <= 0) return;
    const std::size_t count = std::size_t{info->components()} * static_cast<std::size_t>(elements);
    const GLsizei n = elements;
    const GLint loc = location;
    switch (info->scalar) {
        case ScalarKind::int32:
        case ScalarKind::boolean: {  // GL takes bools through the int calls (0 = false)
            const auto v = converted<GLint>(values, count);
            switch (info->rows) {
                case 1: glProgramUniform1iv(program, loc, n, v.data()); break;
                case 2: glProgramUniform2iv(program, loc, n, v.data()); break;
                case 3: glProgramUniform3iv(program, loc, n, v.data()); break;
                default: glProgramUniform4iv(program, loc, n, v.data()); break;
            }
            return;
        }
        case ScalarKind::uint32: {
            const auto v = converted<GLuint>(values, count);
            switch (info->rows) {
                case 1: glProgramUniform1uiv(program, loc, n, v.data()); break;
                case 2: glProgramUniform2uiv(program, loc, n, v.data()); break;
                case 3: glProgramUniform3uiv(program, loc, n, v.data()); break;
                default: glProgramUniform4uiv(program, loc, n, v.data()); break;
            }
            return;
        }
        case ScalarKind::float64: {
            const double* v = values;
            switch (type) {
                case TAM_TYPE_DOUBLE: glProgramUniform1dv(program, loc, n, v); break;
                case TAM_TYPE_DVEC2: glProgramUniform2dv(program, loc, n, v); break;
                case TAM_TYPE_DVEC3: glProgramUniform3dv(program, loc, n, v); break;
                case TAM_TYPE_DVEC4: glProgramUniform4dv(program, loc, n, v); break;
                case TAM_TYPE_DMAT2: glProgramUniformMatrix2dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT3: glProgramUniformMatrix3dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT4: glProgramUniformMatrix4dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT2X3: glProgramUniformMatrix2x3dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT2X4: glProgramUniformMatrix2x4dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT3X2: glProgramUniformMatrix3x2dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT3X4: glProgramUniformMatrix3x4dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT4X2: glProgramUniformMatrix4x2dv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_DMAT4X3: glProgramUniformMatrix4x3dv(program, loc, n, GL_FALSE, v); break;
                default: break;
            }
            return;
        }
        case ScalarKind::float32: {
            const auto f = converted<GLfloat>(values, count);  // the one conversion to float
            const GLfloat* v = f.data();
            switch (type) {
                case TAM_TYPE_FLOAT: glProgramUniform1fv(program, loc, n, v); break;
                case TAM_TYPE_VEC2: glProgramUniform2fv(program, loc, n, v); break;
                case TAM_TYPE_VEC3: glProgramUniform3fv(program, loc, n, v); break;
                case TAM_TYPE_VEC4: glProgramUniform4fv(program, loc, n, v); break;
                case TAM_TYPE_MAT2: glProgramUniformMatrix2fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT3: glProgramUniformMatrix3fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT4: glProgramUniformMatrix4fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT2X3: glProgramUniformMatrix2x3fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT2X4: glProgramUniformMatrix2x4fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT3X2: glProgramUniformMatrix3x2fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT3X4: glProgramUniformMatrix3x4fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT4X2: glProgramUniformMatrix4x2fv(program, loc, n, GL_FALSE, v); break;
                case TAM_TYPE_MAT4X3: glProgramUniformMatrix4x3fv(program, loc, n, GL_FALSE, v); break;
                default: break;
            }
            return;
        }
    }
}

namespace {

// Whether a value is the one uploaded last, bit for bit: a NaN given on purpose equals itself
// here (as `==` would not, re-uploading it every frame), and -0 differs from 0, as GL sees it.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

std::size_t upload_uniform_slots(GLuint program, std::vector<UniformSlot>& slots, const SemanticContext& context,
                                 const PluginInstance* instance, double time) {
    std::size_t uploads = 0;
    std::vector<double> value;
    for (auto& slot : slots) {
        if (slot.source == UniformSlot::Source::semantic) {
            semantic_value(slot.semantic, context, slot.type, static_cast<unsigned>(slot.elements), value);
            if (slot.semantic == TAM_SEMANTIC_TIME && slot.period > 0.0) value[0] = reduce_periodic(time, slot.period);
        } else {
            value = slot.value;
            if (slot.plugin_driven && instance) {
                const auto& set = instance->values();
                if (auto it = set.find(slot.name); it != set.end()) {
                    std::copy_n(it->second.begin(), std::min(value.size(), it->second.size()), value.begin());
                    if (slot.period > 0.0)
                        for (double& v : value) v = reduce_periodic(v, slot.period);
                }
            }
        }
        if (slot.uploaded && same_bits(value, slot.last)) continue;
        upload_uniform(program, slot.location, slot.type, slot.elements, value.data());
        slot.last = value;
        slot.uploaded = true;
        ++uploads;
    }
    return uploads;
}

}  // namespace tamarin
