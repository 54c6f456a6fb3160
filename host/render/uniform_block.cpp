// [SECTION] Reflection: blocks and their members
// [SECTION] Writing a member's value at its offsets
// [SECTION] Binding
#include "render/uniform_block.h"

#include <algorithm>
#include <cstring>

#include "gl/program_reflection.h"
#include "manifest/nearest_word.h"
#include "plan/uniform_plan.h"
#include "plugin/uniform_type.h"
#include "render/uniform_upload.h"

namespace tamarin {

namespace {

// [SECTION] Reflection: blocks and their members

struct BlockMember {
    std::string name;   // without the block's prefix and the last "[0]": "colour", "s.inner.b", "arr[1].x"
    GLenum type = 0;
    GLint array_size = 1;
    bool is_array = false;
    GLint offset = 0, array_stride = 0, matrix_stride = 0;
    bool row_major = false;
};

struct ReflectedBlock {
    std::string name;
    GLuint index = 0;
    GLint size = 0;
    std::vector<BlockMember> members;
};

std::vector<ReflectedBlock> reflect_blocks(GLuint program) {
    std::vector<ReflectedBlock> blocks;
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM_BLOCK, GL_ACTIVE_RESOURCES, &count);
    for (GLint b = 0; b < count; ++b) {
        const GLuint index = static_cast<GLuint>(b);
        const GLenum props[] = {GL_NAME_LENGTH, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES};
        GLint values[3] = {0, 0, 0};
        glGetProgramResourceiv(program, GL_UNIFORM_BLOCK, index, 3, props, 3, nullptr, values);
        ReflectedBlock block{gl::resource_name(program, GL_UNIFORM_BLOCK, index, values[0]), index, values[1], {}};
        std::vector<GLint> variables(static_cast<std::size_t>(values[2]));
        const GLenum active = GL_ACTIVE_VARIABLES;
        if (!variables.empty())
            glGetProgramResourceiv(program, GL_UNIFORM_BLOCK, index, 1, &active, values[2], nullptr, variables.data());
        for (const GLint variable : variables) {
            const GLenum member_props[] = {GL_NAME_LENGTH, GL_TYPE,          GL_ARRAY_SIZE,  GL_OFFSET,
                                           GL_ARRAY_STRIDE, GL_MATRIX_STRIDE, GL_IS_ROW_MAJOR};
            GLint m[7] = {0, 0, 1, 0, 0, 0, 0};
            glGetProgramResourceiv(program, GL_UNIFORM, static_cast<GLuint>(variable), 7, member_props, 7, nullptr, m);
            BlockMember member;
            member.name = gl::resource_name(program, GL_UNIFORM, static_cast<GLuint>(variable), m[0]);
            // A block with an instance name lists its members as "Block.member".
            if (member.name.rfind(block.name + ".", 0) == 0) member.name.erase(0, block.name.size() + 1);
            if (member.name.size() > 3 && member.name.ends_with("[0]")) {
                member.name.resize(member.name.size() - 3);
                member.is_array = true;
            }
            member.type = static_cast<GLenum>(m[1]);
            member.array_size = m[2];
            member.offset = m[3];
            member.array_stride = m[4];
            member.matrix_stride = m[5];
            member.row_major = m[6] != 0;
            block.members.push_back(std::move(member));
        }
        blocks.push_back(std::move(block));
    }
    return blocks;
}

// [SECTION] Writing a member's value at its offsets

template <class T>
void put(std::vector<std::byte>& bytes, std::size_t at, T value) {
    std::memcpy(bytes.data() + at, &value, sizeof value);
}

// Elements `first`.. of `member` from `values` (column-major per element, as the manifest
// writes matrices), each component where the reflection puts it.
void write_member(const BlockMember& member, const UniformTypeInfo& info, unsigned first, const std::vector<double>& values,
                  std::vector<std::byte>& bytes) {
    const std::size_t scalar = info.scalar == ScalarKind::float64 ? 8 : 4;
    const unsigned components = info.components();
    for (std::size_t k = 0; k < values.size(); ++k) {
        const std::size_t element = first + k / components;
        const unsigned component = static_cast<unsigned>(k % components);
        const unsigned column = component / info.rows, row = component % info.rows;
        std::size_t at = static_cast<std::size_t>(member.offset) + element * static_cast<std::size_t>(member.array_stride);
        if (info.is_matrix())
            at += member.row_major ? row * static_cast<std::size_t>(member.matrix_stride) + column * scalar
                                   : column * static_cast<std::size_t>(member.matrix_stride) + row * scalar;
        else
            at += component * scalar;
        if (at + scalar > bytes.size()) continue;  // the reflection's own bounds; never past the buffer
        const double v = values[k];
        switch (info.scalar) {
            case ScalarKind::float32: put(bytes, at, static_cast<float>(v)); break;
            case ScalarKind::float64: put(bytes, at, v); break;
            case ScalarKind::int32: put(bytes, at, static_cast<int32_t>(v)); break;
            case ScalarKind::uint32: put(bytes, at, static_cast<uint32_t>(v)); break;
            case ScalarKind::boolean: put(bytes, at, static_cast<uint32_t>(v != 0.0)); break;
        }
    }
}

Diagnostic at(const SourceLocation& where, std::string message) {
    return Diagnostic::error(where.file, where.line, where.column, std::move(message));
}

// One manifest value: the whole member ("colour"), or one element of an array member
// ("colour[2]").
Status set_member(const ReflectedBlock& block, const UniformSetting& setting, const std::string& program_file,
                  std::vector<std::byte>& bytes) {
    const std::string where_type = "in " + program_file;
    const std::string qualified = block.name + "." + setting.name;
    const auto find = [&](const std::string& name) -> const BlockMember* {
        for (const auto& m : block.members)
            if (m.name == name) return &m;
        return nullptr;
    };
    unsigned first = 0;
    unsigned length = 0;
    const BlockMember* member = find(setting.name);
    if (member) {
        length = member->is_array ? static_cast<unsigned>(member->array_size) : 0u;
    } else if (const std::size_t open = setting.name.rfind('['); open != std::string::npos && setting.name.back() == ']') {
        member = find(setting.name.substr(0, open));
        if (member && member->is_array) {
            const std::string digits = setting.name.substr(open + 1, setting.name.size() - open - 2);
            const bool number = !digits.empty() && digits.size() <= 9 &&
                                std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
            first = number ? static_cast<unsigned>(std::stoul(digits)) : 0u;
            if (!number || first >= static_cast<unsigned>(member->array_size))
                return at(setting.where, "uniform block '" + block.name + "': '" + setting.name + "' is outside " +
                                             member->name + "'s " + std::to_string(member->array_size) + " elements " +
                                             where_type);
        } else {
            member = nullptr;
        }
    }
    if (!member) {
        std::vector<std::string> names;
        for (const auto& m : block.members) names.push_back(m.name);
        const std::string near = nearest_word(setting.name, names);
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        return at(setting.where, "uniform block '" + block.name + "' " + where_type + " has no member '" + setting.name +
                                     "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") + " (members: " + list +
                                     ")");
    }
    const auto type = uniform_type_of(member->type);
    const UniformTypeInfo* info = type ? uniform_type_info(*type) : nullptr;
    if (!info)
        return at(setting.where, "uniform block '" + block.name + "': member '" + member->name + "' has type " +
                                     gl::glsl_type_name(member->type) + ", which the host cannot write");
    if (auto e = value_shape_error(qualified, setting.values, setting.shape, *type, length, where_type))
        return at(setting.where, *e);
    write_member(*member, *info, first, setting.values, bytes);
    return ok_status();
}

const UniformBlockSetting* find_setting(const TechniqueDesc& entry, const std::string& block) {
    for (const auto& b : entry.blocks)
        if (b.block == block) return &b;
    return nullptr;
}

}  // namespace

// [SECTION] Binding

Expected<std::vector<UniformBlockBuffer>> bind_uniform_blocks(GLuint program, const TechniqueDesc& entry,
                                                              const std::string& program_file, Diagnostics& warnings) {
    std::vector<UniformBlockBuffer> out;
    for (const ReflectedBlock& block : reflect_blocks(program)) {
        UniformBlockBuffer buffer;
        buffer.block = block.name;
        buffer.binding = block.index;
        buffer.bytes.assign(static_cast<std::size_t>(std::max(block.size, 0)), std::byte{0});
        if (const UniformBlockSetting* setting = find_setting(entry, block.name)) {
            for (const auto& member : setting->members)
                if (auto s = set_member(block, member, program_file, buffer.bytes); !s) return s.error();
        } else {
            warnings.add(Diagnostic::warning(program_file, 0, 0,
                                             "uniform block '" + block.name + "' is not set by the manifest, so its "
                                             "members read 0: add [technique.blocks." + block.name + "]"));
        }
        glUniformBlockBinding(program, block.index, buffer.binding);
        buffer.buffer = gl::Buffer::create();
        glNamedBufferData(buffer.buffer.name(), static_cast<GLsizeiptr>(buffer.bytes.size()), buffer.bytes.data(),
                          GL_STATIC_DRAW);
        out.push_back(std::move(buffer));
    }
    return out;
}

void bind_uniform_block_buffers(const std::vector<UniformBlockBuffer>& blocks) {
    for (const auto& b : blocks) glBindBufferBase(GL_UNIFORM_BUFFER, b.binding, b.buffer.name());
}

void report_unknown_blocks(const TechniqueDesc& entry, const std::vector<std::string>& seen, Diagnostics& warnings) {
    for (const auto& b : entry.blocks) {
        if (std::find(seen.begin(), seen.end(), b.block) != seen.end()) continue;
        const std::string near = nearest_word(b.block, seen);
        warnings.add(Diagnostic::warning(b.where.file, b.where.line, b.where.column,
                                         "no pass's program has a uniform block '" + b.block + "'" +
                                             (near.empty() ? "" : "; did you mean '" + near + "'?")));
    }
}

}  // namespace tamarin
