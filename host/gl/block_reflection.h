// What a linked program declares beyond its default uniforms: its active shader storage blocks
// with every member's type and std430 placement (GL_BUFFER_VARIABLE queries), its atomic
// counter buffers, and a compute program's local size. The renderer binds declared buffers to
// these and checks their sizes; the buffer dump decodes bytes with the members.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <epoxy/gl.h>

namespace tamarin::gl {

struct BlockMember {
    std::string name;              // "cells[0]", "particles[0].position"
    GLenum type = 0;               // GL_FLOAT_VEC4, GL_UNSIGNED_INT …
    GLint offset = 0;              // bytes from the block's start (of top-level element 0)
    GLint array_size = 1;          // of the member itself (0: unsized)
    GLint array_stride = 0;
    GLint matrix_stride = 0;
    GLint top_level_array_size = 1;  // 0: the block's runtime-sized last member
    GLint top_level_array_stride = 0;
};

struct StorageBlock {
    std::string name;
    GLuint index = 0;
    GLint data_size = 0;  // GL_BUFFER_DATA_SIZE: with a runtime array, for one element of it
    std::vector<BlockMember> members;
    // The runtime-sized array the block ends with, if any: where it starts and each element's size.
    bool runtime_array = false;
    GLint array_offset = 0, array_stride = 0;
};

struct AtomicCounterBuffer {
    GLint binding = 0;
    GLint data_size = 0;
    std::vector<std::string> counters;  // the atomic_uint uniforms it holds
};

std::vector<StorageBlock> reflect_storage_blocks(GLuint program);
std::vector<AtomicCounterBuffer> reflect_atomic_counter_buffers(GLuint program);
std::array<GLint, 3> compute_local_size(GLuint program);

bool is_image_type(GLenum type);
bool is_integer_image_type(GLenum type);  // iimage*, uimage*

// The number of scalars (4 bytes each) of a member type, and its scalar kind: GL_FLOAT, GL_INT,
// GL_UNSIGNED_INT or GL_BOOL (matrices: columns × rows floats). 0 for types a buffer cannot hold.
int scalar_count(GLenum type);
GLenum scalar_type(GLenum type);

}  // namespace tamarin::gl
