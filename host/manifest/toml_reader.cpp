// The one node reader (toml_reader.h): type names, positions, "did you mean" and the typed reads.
#include "manifest/toml_reader.h"

#include <fstream>
#include <sstream>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "manifest/manifest_limits.h"
#include "manifest/nearest_word.h"

namespace tamarin {

Pos pos_of(const toml::source_region& region) {
    return {static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

const char* type_name(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string: return "string";
        case toml::node_type::integer: return "integer";
        case toml::node_type::floating_point: return "float";
        case toml::node_type::boolean: return "boolean";
        case toml::node_type::table: return "table";
        case toml::node_type::array: return "array";
        case toml::node_type::date: return "date";
        case toml::node_type::time: return "time";
        case toml::node_type::date_time: return "date-time";
        case toml::node_type::none: break;
    }
    return "nothing";
}

const char* type_with_article(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a float";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        default: return "a date or time";
    }
}


// A number node as the user wrote it, for "got …" in messages.
std::string number_text(const toml::node& node) {
    if (const auto* i = node.as_integer()) return std::to_string(i->get());
    if (const auto* f = node.as_floating_point()) return number_text(f->get());
    return type_name(node);
}

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& word : words) {
        if (!out.empty()) out += ", ";
        out += word;
    }
    return out;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string nearest = nearest_word(word, candidates);
    return nearest.empty() ? std::string{} : "; did you mean '" + nearest + "'?";
}

bool matches(std::string_view text, bool (*allowed)(char)) {
    return !text.empty() && std::all_of(text.begin(), text.end(), allowed);
}

bool plugin_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }
bool name_char(char c) { return plugin_char(c) || (c >= 'A' && c <= 'Z') || c == '-'; }

std::vector<Entry> in_file_order(const toml::table& table) {
    std::vector<Entry> entries;
    for (auto&& [key, node] : table) entries.push_back({&key, &node});
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        const Pos pa = pos_of(a.key->source());
        const Pos pb = pos_of(b.key->source());
        return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
    });
    return entries;
}

Expected<toml::table> parse_toml(const std::string& text, const std::string& file) {
    if (auto nesting = check_manifest_nesting(text, file); !nesting) return nesting.error();
#if TOML_EXCEPTIONS
    try {
        return toml::parse(std::string_view(text), std::string_view(file));
    } catch (const toml::parse_error& e) {
        const Pos at = pos_of(e.source());
        return Diagnostic::error(file, at.line, at.column, "malformed TOML: " + std::string(e.description()));
    }
#else
    toml::parse_result result = toml::parse(std::string_view(text), std::string_view(file));
    if (!result) {
        const Pos at = pos_of(result.error().source());
        return Diagnostic::error(file, at.line, at.column,
                                 "malformed TOML: " + std::string(result.error().description()));
    }
    return std::move(result).table();
#endif
}

Expected<toml::table> read_small_toml_file(const std::filesystem::path& path, const std::string& what) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) return Diagnostic::error(file, 0, 0, what + ": cannot read the file");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (1u << 20)) return Diagnostic::error(file, 0, 0, what + ": larger than 1 MiB");
    return parse_toml(text.str(), file);
}

void TomlReader::check_keys(const toml::table& table, const std::string& context, const ManifestSection& section) {
    const std::vector<std::string> known = section.keys();
    for (const auto& [key, node] : in_file_order(table)) {
        const std::string word(key->str());
        if (std::find(known.begin(), known.end(), word) != known.end()) continue;
        std::string hint = suggestion(word, known);
        if (hint.empty()) hint = "; expected one of " + join(known);
        error(*key, "unknown key '" + word + "' " + context + hint);
    }
}

const toml::table* TomlReader::table_value(const toml::node& node, std::string_view key) {
    if (const auto* table = node.as_table()) return table;
    error(node, "'" + std::string(key) + "' must be a table, got " + type_of(node));
    return nullptr;
}

std::optional<std::string> TomlReader::string_value(const toml::node& node, std::string_view key) {
    if (const auto* s = node.as_string()) return s->get();
    error(node, "'" + std::string(key) + "' must be a string, got " + type_of(node));
    return std::nullopt;
}

std::optional<bool> TomlReader::boolean_value(const toml::node& node, std::string_view key) {
    if (const auto* b = node.as_boolean()) return b->get();
    error(node, "'" + std::string(key) + "' must be true or false, got " + type_of(node));
    return std::nullopt;
}

std::optional<int> TomlReader::integer_in(const toml::node& node, std::string_view key, int low,
                                              int high) {
    const auto* i = node.as_integer();
    if (!i) {
        error(node, "'" + std::string(key) + "' must be an integer, got " + type_of(node));
        return std::nullopt;
    }
    if (i->get() < low || i->get() > high) {
        error(node, "'" + std::string(key) + "' must be in " + std::to_string(low) + ".." +
                        std::to_string(high) + ", got " + std::to_string(i->get()));
        return std::nullopt;
    }
    return static_cast<int>(i->get());
}

std::optional<double> TomlReader::number_value(const toml::node& node, std::string_view key) {
    std::optional<double> value;
    if (const auto* i = node.as_integer()) value = static_cast<double>(i->get());
    if (const auto* f = node.as_floating_point()) value = f->get();
    if (!value) {
        error(node, "'" + std::string(key) + "' must be a number, got " + type_of(node));
        return std::nullopt;
    }
    // TOML spells inf and nan; neither makes sense anywhere in a scene.
    if (!std::isfinite(*value)) {
        error(node, "'" + std::string(key) + "' must be a finite number, got " + number_text(node));
        return std::nullopt;
    }
    return value;
}

std::optional<double> TomlReader::positive(const toml::node& node, std::string_view key) {
    const auto value = number_value(node, key);
    if (value && *value <= 0.0) {
        error(node, "'" + std::string(key) + "' must be > 0, got " + number_text(node));
        return std::nullopt;
    }
    if (value && !fits_single_precision(node, key, *value)) return std::nullopt;
    return value;
}

// The scene's numbers reach the GPU as floats: one that is 0 or infinite there (1e-320, 1e300)
// would give a blank frame with nothing said, so it is refused at its line.
bool TomlReader::fits_single_precision(const toml::node& node, std::string_view key, double value) {
    const double magnitude = std::abs(value);
    if (magnitude == 0.0 || (magnitude >= std::numeric_limits<float>::min() && magnitude <= std::numeric_limits<float>::max()))
        return true;
    error(node, "'" + std::string(key) + "' = " + number_text(node) + " is " +
                    (magnitude > 1.0 ? "infinite" : "zero or denormal") +
                    " in single precision, which the GPU computes in, and the frame would be blank; "
                    "magnitudes from 1.2e-38 to 3.4e38 are representable");
    return false;
}

std::optional<std::vector<double>> TomlReader::numbers(const toml::node& node, std::string_view key,
                                                           std::size_t min_count, std::size_t max_count,
                                                           bool booleans) {
    std::string expected = "'" + std::string(key) + "' must be an array of " + std::to_string(min_count);
    if (max_count == min_count + 1) expected += " or " + std::to_string(max_count);
    else if (max_count > min_count) expected += " to " + std::to_string(max_count);
    expected += " numbers";

    const auto* array = node.as_array();
    if (!array) {
        error(node, expected + ", got " + type_of(node));
        return std::nullopt;
    }
    if (array->size() < min_count || array->size() > max_count) {
        error(node, expected + ", got " + std::to_string(array->size()));
        return std::nullopt;
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& element = *array->get(i);
        const std::string at = " at element " + std::to_string(i + 1);
        if (const auto* n = element.as_integer()) values.push_back(static_cast<double>(n->get()));
        else if (const auto* f = element.as_floating_point()) values.push_back(f->get());
        else if (const auto* b = element.as_boolean(); b && booleans) values.push_back(b->get() ? 1.0 : 0.0);
        else {
            error(element, expected + "; got " + type_of(element) + at);
            return std::nullopt;
        }
        if (!std::isfinite(values.back())) {
            error(element, expected + "; got " + number_text(element) + at);
            return std::nullopt;
        }
    }
    return values;
}

std::optional<glm::dvec3> TomlReader::vec3(const toml::node& node, std::string_view key) {
    const auto values = numbers(node, key, 3, 3);
    if (!values) return std::nullopt;
    for (std::size_t i = 0; i < 3; ++i)
        if (!fits_single_precision(*node.as_array()->get(i), key, (*values)[i])) return std::nullopt;
    return glm::dvec3((*values)[0], (*values)[1], (*values)[2]);
}

std::optional<std::size_t> TomlReader::pick(const toml::node& node, std::string_view key,
                                            const std::vector<std::string>& names) {
    const std::string expected = "'" + std::string(key) + "' must be one of " + join(names);
    const auto* s = node.as_string();
    if (!s) {
        error(node, expected + "; got " + type_of(node));
        return std::nullopt;
    }
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == s->get()) return k;
    error(node, expected + "; got '" + s->get() + "'" + suggestion(s->get(), names));
    return std::nullopt;
}

// A colour: one number (grey) or three.
std::optional<glm::dvec3> TomlReader::colour(const toml::node& node, std::string_view key) {
    if (node.is_number()) {
        const auto grey = number_value(node, key);
        return grey ? std::optional(glm::dvec3(*grey)) : std::nullopt;
    }
    const auto values = numbers(node, key, 1, 3);
    if (!values) return std::nullopt;
    if (values->size() == 2) {
        error(node, "'" + std::string(key) + "' must be a number or an array of 3 numbers, got 2 numbers");
        return std::nullopt;
    }
    if (values->size() == 1) return glm::dvec3((*values)[0]);
    return glm::dvec3((*values)[0], (*values)[1], (*values)[2]);
}

// The pass table's ranges print as written by hand ("0.015625" for 1/64, "4" for 4.0).
static std::string range_text(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

std::optional<double> TomlReader::ranged_number(const toml::node& node, std::string_view key, double low, double high) {
    std::optional<double> value;
    if (const auto* i = node.as_integer()) value = static_cast<double>(i->get());
    if (const auto* f = node.as_floating_point()) value = f->get();
    if (!value || !std::isfinite(*value) || *value < low || *value > high) {
        error(node, "'" + std::string(key) + "' must be a number in [" + range_text(low) + ", " + range_text(high) +
                        "], got " + (value ? range_text(*value) : std::string(type_of(node))));
        return std::nullopt;
    }
    return value;
}

std::optional<int> TomlReader::ranged_integer(const toml::node& node, std::string_view key, int low, int high) {
    const auto* i = node.as_integer();
    if (!i || i->get() < low || i->get() > high) {
        error(node, "'" + std::string(key) + "' must be an integer in " + std::to_string(low) + ".." +
                        std::to_string(high) + ", got " + (i ? std::to_string(i->get()) : std::string(type_of(node))));
        return std::nullopt;
    }
    return static_cast<int>(i->get());
}

}  // namespace tamarin
