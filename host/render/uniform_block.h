// Uniform blocks fed from the manifest ([technique.blocks.Lights] colour = [...]): each active
// block of a pass's program gets a buffer of its reflected size, zeros, then every member the
// manifest sets written at the offset, array stride and matrix stride the program reports
// (GL_UNIFORM_OFFSET / ARRAY_STRIDE / MATRIX_STRIDE / IS_ROW_MAJOR), so std140's padding of
// vec3 arrays, mat3 columns and nested structs is the driver's, never guessed. Internal to render/.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/expected.h"
#include "gl/gl_handle.h"
#include "workspace/workspace.h"

namespace tamarin {

struct UniformBlockBuffer {
    std::string block;             // the block's name in GLSL
    GLuint binding = 0;            // the binding point the program's block is given
    gl::Buffer buffer;
    std::vector<std::byte> bytes;  // what the buffer holds
};

// Every active uniform block of `program` with its buffer. An error, at the manifest line, for
// a member the block lacks (with the nearest name), an index outside an array member, or a
// value whose count or numbers do not fit the member's type; a block the manifest does not set
// is a warning (its members read 0). `program_file` names the shader in messages.
Expected<std::vector<UniformBlockBuffer>> bind_uniform_blocks(GLuint program, const TechniqueDesc& entry,
                                                              const std::string& program_file, Diagnostics& warnings);

// Binds each block's buffer to its binding point, before a pass draws.
void bind_uniform_block_buffers(const std::vector<UniformBlockBuffer>& blocks);

// A [technique.blocks.X] table naming a block no pass's program has: a warning at its line,
// with the nearest block name. `seen` lists the blocks the passes have.
void report_unknown_blocks(const TechniqueDesc& entry, const std::vector<std::string>& seen, Diagnostics& warnings);

}  // namespace tamarin
