// What a TextureBinding reads, for assertions (workspace/texture_origin.h): the file of a 2D
// binding, the six faces of a cube binding, or nothing.
#pragma once

#include <filesystem>
#include <optional>
#include <variant>
#include <vector>

#include "workspace/workspace.h"

namespace tamarin::testing {

inline std::optional<std::filesystem::path> file_of(const TextureBinding& b) {
    if (const auto* o = std::get_if<texture_origin::File>(&b.origin)) return o->file;
    return std::nullopt;
}

inline std::vector<std::filesystem::path> faces_of(const TextureBinding& b) {
    if (const auto* o = std::get_if<texture_origin::Faces>(&b.origin)) return o->faces;
    return {};
}

}  // namespace tamarin::testing
