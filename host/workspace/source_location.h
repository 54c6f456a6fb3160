// Where something was written in the manifest, and a value with that place: what every
// diagnostic about a workspace entry points at.
#pragma once

#include <string>

namespace tamarin {

struct SourceLocation {
    std::string file;  // the manifest path as given by the user (for diagnostics)
    int line = 0;
    int column = 0;
    bool operator==(const SourceLocation&) const = default;
};

template <class T>
struct Located {
    T value{};
    SourceLocation where;
    bool operator==(const Located&) const = default;
};

}  // namespace tamarin
