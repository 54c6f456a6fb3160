#include "manifest/manifest_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>

#include "core/quoted_string.h"

namespace tamarin {

std::string toml_string(std::string_view text) { return quoted_string(text); }

std::string toml_key(std::string_view key) {
    const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
    return bare ? std::string(key) : toml_string(key);
}

std::string toml_number(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[64];
    const float narrow = static_cast<float>(value);
    const auto result = static_cast<double>(narrow) == value
                            ? std::to_chars(buffer, buffer + sizeof buffer, narrow)
                            : std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string text(buffer, result.ptr);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
}

std::string toml_numbers(const std::vector<double>& values) {
    if (values.size() == 1) return toml_number(values[0]);
    std::string out = "[";
    for (std::size_t k = 0; k < values.size(); ++k) out += (k ? ", " : "") + toml_number(values[k]);
    return out + "]";
}

}  // namespace tamarin
