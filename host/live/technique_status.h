// Where one technique of a live workspace stands, in one place: drawn at its newest state, drawn
// from an older build while its newest files fail (the error says why), or left out of the
// renderer because it never built in this workspace (missing; the error says why).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace tamarin {

struct TechniqueStatus {
    std::string name;
    std::optional<std::size_t> drawn;  // its index in the renderer; nullopt = missing
    // What keeps it from its newest state, `path:line:col: error: message`; "" = nothing.
    std::string error;

    bool missing() const { return !drawn; }
};

}  // namespace tamarin
