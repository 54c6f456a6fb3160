#include "gl/block_reflection.h"

#include <algorithm>

#include "gl/program_reflection.h"

namespace tamarin::gl {

std::vector<StorageBlock> reflect_storage_blocks(GLuint program) {
    std::vector<StorageBlock> blocks;
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_SHADER_STORAGE_BLOCK, GL_ACTIVE_RESOURCES, &count);
    for (GLint b = 0; b < count; ++b) {
        StorageBlock block;
        block.index = static_cast<GLuint>(b);
        block.name = resource_name(program, GL_SHADER_STORAGE_BLOCK, block.index);
        const GLenum props[] = {GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES};
        GLint values[2] = {0, 0};
        glGetProgramResourceiv(program, GL_SHADER_STORAGE_BLOCK, block.index, 2, props, 2, nullptr, values);
        block.data_size = values[0];
        std::vector<GLint> variables(static_cast<std::size_t>(std::max(values[1], 0)));
        const GLenum active = GL_ACTIVE_VARIABLES;
        if (!variables.empty())
            glGetProgramResourceiv(program, GL_SHADER_STORAGE_BLOCK, block.index, 1, &active,
                                   static_cast<GLsizei>(variables.size()), nullptr, variables.data());
        for (const GLint v : variables) {
            BlockMember m;
            m.name = resource_name(program, GL_BUFFER_VARIABLE, static_cast<GLuint>(v));
            const GLenum member_props[] = {GL_TYPE,          GL_OFFSET, GL_ARRAY_SIZE, GL_ARRAY_STRIDE, GL_MATRIX_STRIDE,
                                           GL_TOP_LEVEL_ARRAY_SIZE, GL_TOP_LEVEL_ARRAY_STRIDE};
            GLint p[7] = {};
            glGetProgramResourceiv(program, GL_BUFFER_VARIABLE, static_cast<GLuint>(v), 7, member_props, 7, nullptr, p);
            m.type = static_cast<GLenum>(p[0]);
            m.offset = p[1];
            m.array_size = p[2];
            m.array_stride = p[3];
            m.matrix_stride = p[4];
            m.top_level_array_size = p[5];
            m.top_level_array_stride = p[6];
            // A runtime-sized last member: unsized at the top level (a struct array) or itself.
            const bool unsized_top = m.top_level_array_size == 0;
            const bool unsized_self = m.array_size == 0 && m.top_level_array_size == 1;
            if (unsized_top || unsized_self) {
                const GLint stride = unsized_top ? m.top_level_array_stride : m.array_stride;
                if (!block.runtime_array || m.offset < block.array_offset) block.array_offset = m.offset;
                block.runtime_array = true;
                block.array_stride = stride;
            }
            block.members.push_back(std::move(m));
        }
        std::sort(block.members.begin(), block.members.end(),
                  [](const BlockMember& x, const BlockMember& y) { return x.offset < y.offset; });
        blocks.push_back(std::move(block));
    }
    return blocks;
}

std::vector<AtomicCounterBuffer> reflect_atomic_counter_buffers(GLuint program) {
    std::vector<AtomicCounterBuffer> buffers;
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_ATOMIC_COUNTER_BUFFER, GL_ACTIVE_RESOURCES, &count);
    for (GLint b = 0; b < count; ++b) {
        AtomicCounterBuffer buffer;
        const GLenum props[] = {GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES};
        GLint values[3] = {};
        glGetProgramResourceiv(program, GL_ATOMIC_COUNTER_BUFFER, static_cast<GLuint>(b), 3, props, 3, nullptr, values);
        buffer.binding = values[0];
        buffer.data_size = values[1];
        std::vector<GLint> uniforms(static_cast<std::size_t>(std::max(values[2], 0)));
        const GLenum active = GL_ACTIVE_VARIABLES;
        if (!uniforms.empty())
            glGetProgramResourceiv(program, GL_ATOMIC_COUNTER_BUFFER, static_cast<GLuint>(b), 1, &active,
                                   static_cast<GLsizei>(uniforms.size()), nullptr, uniforms.data());
        for (const GLint u : uniforms) buffer.counters.push_back(resource_name(program, GL_UNIFORM, static_cast<GLuint>(u)));
        buffers.push_back(std::move(buffer));
    }
    return buffers;
}

std::array<GLint, 3> compute_local_size(GLuint program) {
    std::array<GLint, 3> size{1, 1, 1};
    glGetProgramiv(program, GL_COMPUTE_WORK_GROUP_SIZE, size.data());
    return size;
}

bool is_image_type(GLenum type) {
    switch (type) {
        case GL_IMAGE_1D: case GL_IMAGE_2D: case GL_IMAGE_3D: case GL_IMAGE_CUBE: case GL_IMAGE_2D_ARRAY:
        case GL_IMAGE_2D_RECT: case GL_IMAGE_BUFFER:
        case GL_INT_IMAGE_1D: case GL_INT_IMAGE_2D: case GL_INT_IMAGE_3D: case GL_INT_IMAGE_CUBE: case GL_INT_IMAGE_2D_ARRAY:
        case GL_UNSIGNED_INT_IMAGE_1D: case GL_UNSIGNED_INT_IMAGE_2D: case GL_UNSIGNED_INT_IMAGE_3D:
        case GL_UNSIGNED_INT_IMAGE_CUBE: case GL_UNSIGNED_INT_IMAGE_2D_ARRAY:
            return true;
        default: return false;
    }
}

bool is_integer_image_type(GLenum type) {
    switch (type) {
        case GL_INT_IMAGE_1D: case GL_INT_IMAGE_2D: case GL_INT_IMAGE_3D: case GL_INT_IMAGE_CUBE: case GL_INT_IMAGE_2D_ARRAY:
        case GL_UNSIGNED_INT_IMAGE_1D: case GL_UNSIGNED_INT_IMAGE_2D: case GL_UNSIGNED_INT_IMAGE_3D:
        case GL_UNSIGNED_INT_IMAGE_CUBE: case GL_UNSIGNED_INT_IMAGE_2D_ARRAY:
            return true;
        default: return false;
    }
}

int scalar_count(GLenum type) {
    switch (type) {
        case GL_FLOAT: case GL_INT: case GL_UNSIGNED_INT: case GL_BOOL: return 1;
        case GL_FLOAT_VEC2: case GL_INT_VEC2: case GL_UNSIGNED_INT_VEC2: case GL_BOOL_VEC2: return 2;
        case GL_FLOAT_VEC3: case GL_INT_VEC3: case GL_UNSIGNED_INT_VEC3: case GL_BOOL_VEC3: return 3;
        case GL_FLOAT_VEC4: case GL_INT_VEC4: case GL_UNSIGNED_INT_VEC4: case GL_BOOL_VEC4: return 4;
        case GL_FLOAT_MAT2: return 4;
        case GL_FLOAT_MAT3: return 9;
        case GL_FLOAT_MAT4: return 16;
        default: return 0;
    }
}

GLenum scalar_type(GLenum type) {
    switch (type) {
        case GL_INT: case GL_INT_VEC2: case GL_INT_VEC3: case GL_INT_VEC4: return GL_INT;
        case GL_UNSIGNED_INT: case GL_UNSIGNED_INT_VEC2: case GL_UNSIGNED_INT_VEC3: case GL_UNSIGNED_INT_VEC4:
            return GL_UNSIGNED_INT;
        case GL_BOOL: case GL_BOOL_VEC2: case GL_BOOL_VEC3: case GL_BOOL_VEC4: return GL_BOOL;
        default: return GL_FLOAT;
    }
}

}  // namespace tamarin::gl
