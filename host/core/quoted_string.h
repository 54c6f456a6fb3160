// Text written into a JSON or TOML file as a double-quoted string: the two formats escape a
// basic string the same way (\" \\ \n \t \r, other control characters as \u00XX).
#pragma once

#include <string>
#include <string_view>

namespace tamarin {

std::string quoted_string(std::string_view text);

}  // namespace tamarin
