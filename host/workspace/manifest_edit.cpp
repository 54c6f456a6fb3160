// Edits are planned against the original text (byte ranges from toml++'s source regions) and
// applied from the end backwards, so every planned range stays valid while the text changes.
#include "workspace/manifest_edit.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <toml++/toml.h>

#include "workspace/manifest_limits.h"

namespace tamarin {

namespace {

// Byte offset of toml++'s (1-based line, 1-based column in code points) within `text`.
std::size_t offset_of(std::string_view text, const toml::source_position& at) {
    std::size_t offset = 0;
    for (toml::source_index line = 1; line < at.line && offset < text.size(); ++line) {
        const std::size_t newline = text.find('\n', offset);
        offset = newline == std::string_view::npos ? text.size() : newline + 1;
    }
    for (toml::source_index column = 1; column < at.column && offset < text.size(); ++column) {
        ++offset;  // past the lead byte, then past its continuation bytes
        while (offset < text.size() && (static_cast<unsigned char>(text[offset]) & 0xC0) == 0x80) ++offset;
    }
    return offset;
}

// Offset just past the end of the line holding `offset` (its newline included).
std::size_t end_of_line(std::string_view text, std::size_t offset) {
    const std::size_t newline = text.find('\n', offset);
    return newline == std::string_view::npos ? text.size() : newline + 1;
}

std::size_t start_of_line(std::string_view text, toml::source_index line) {
    return offset_of(text, toml::source_position{line, 1});
}

std::string format_value(const std::vector<double>& values) {
    if (values.size() == 1) return format_toml_number(values[0]);
    std::string out = "[";
    for (std::size_t k = 0; k < values.size(); ++k) out += (k ? ", " : "") + format_toml_number(values[k]);
    return out + "]";
}

// Bare keys stay bare; anything else is quoted (GLSL names are bare, but be safe).
std::string format_key(const std::string& key) {
    const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
    return bare ? key : "\"" + key + "\"";
}

// The lines on which a table is opened by a [header] or [[header]]: where one section ends.
void collect_header_lines(const toml::node& node, std::set<toml::source_index>& lines) {
    if (const toml::table* table = node.as_table()) {
        if (!table->is_inline() && table->source().begin.line > 0) lines.insert(table->source().begin.line);
        for (const auto& [key, child] : *table) collect_header_lines(child, lines);
    } else if (const toml::array* array = node.as_array()) {
        for (const auto& child : *array) collect_header_lines(child, lines);
    }
}

struct Replacement {
    std::size_t begin, end;
    std::string text;
};

bool opened_by_header(std::string_view text, const toml::table& table) {
    const std::size_t at = offset_of(text, table.source().begin);
    return at < text.size() && text[at] == '[';
}

// The last line of the technique's section: before the next header that is not its own.
toml::source_index section_last_line(std::string_view text, const toml::table& technique,
                                     const std::set<toml::source_index>& all_headers) {
    std::set<toml::source_index> own;
    collect_header_lines(technique, own);
    const toml::source_index begin = technique.source().begin.line;
    toml::source_index next = 0;
    for (toml::source_index line : all_headers)
        if (line > begin && !own.contains(line)) {
            next = line;
            break;
        }
    // Count the lines when the section runs to the end of the text.
    toml::source_index lines = 1;
    for (char c : text)
        if (c == '\n') ++lines;
    if (!text.empty() && text.back() == '\n') --lines;
    toml::source_index last = next > 0 ? next - 1 : lines;
    // Blank and comment lines that precede the next section belong to it (they describe it).
    while (last > begin) {
        const std::size_t from = start_of_line(text, last);
        const std::string_view line = text.substr(from, end_of_line(text, from) - from);
        const std::size_t first = line.find_first_not_of(" \t\r\n");
        if (first != std::string_view::npos && line[first] != '#') break;
        --last;
    }
    return last;
}

}  // namespace

std::string format_toml_number(double value) {
    char buffer[64];
    const float narrow = static_cast<float>(value);
    const auto result = static_cast<double>(narrow) == value
                            ? std::to_chars(buffer, buffer + sizeof buffer, narrow)
                            : std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string text(buffer, result.ptr);
    if (text == "inf" || text == "-inf" || text == "nan" || text == "-nan") return text;
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
}

Expected<std::string> apply_uniform_edits(std::string_view text, const std::vector<UniformEdit>& edits,
                                          const std::string& path) {
    if (auto nesting = check_manifest_nesting(text, path); !nesting) return nesting.error();
    toml::table document;
#if TOML_EXCEPTIONS
    try {
        document = toml::parse(text, std::string_view(path));
    } catch (const toml::parse_error& e) {
        return Diagnostic::error(path, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column),
                                 "malformed TOML: " + std::string(e.description()));
    }
#else
    toml::parse_result result = toml::parse(text, std::string_view(path));
    if (!result)
        return Diagnostic::error(path, static_cast<int>(result.error().source().begin.line),
                                 static_cast<int>(result.error().source().begin.column),
                                 "malformed TOML: " + std::string(result.error().description()));
    document = std::move(result).table();
#endif
    std::set<toml::source_index> headers;
    collect_header_lines(document, headers);
    const toml::array* techniques = document["technique"].as_array();

    // Edits grouped by technique, in the order given, so new keys keep that order.
    std::vector<Replacement> replacements;
    using Section = std::pair<const toml::table*, std::string>;  // a technique, one of its tables
    std::map<Section, std::vector<const UniformEdit*>> missing;
    std::vector<Section> order;
    for (const UniformEdit& edit : edits) {
        const toml::table* technique = nullptr;
        for (std::size_t i = 0; techniques && i < techniques->size(); ++i) {
            const toml::table* t = techniques->get(i)->as_table();
            if (!t) continue;
            const auto name = (*t)["name"].value<std::string>();
            const auto plugin = (*t)["plugin"].value<std::string>();
            if (name ? *name == edit.technique : plugin && *plugin == edit.technique) {
                technique = t;
                break;
            }
        }
        if (!technique)
            return Diagnostic::error(path, 0, 0, "cannot save uniform '" + edit.uniform + "': expected a [[technique]] named '" +
                                                     edit.technique + "' in the manifest");
        if (edit.values.empty())
            return Diagnostic::error(path, 0, 0, "cannot save uniform '" + edit.uniform + "': it has no value");
        const toml::table* uniforms = (*technique)[edit.table].as_table();
        if (const toml::node* value = uniforms ? uniforms->get(edit.uniform) : nullptr) {
            replacements.push_back({offset_of(text, value->source().begin), offset_of(text, value->source().end),
                                    format_value(edit.values)});
            continue;
        }
        const Section section{technique, edit.table};
        if (!missing.contains(section)) order.push_back(section);
        missing[section].push_back(&edit);
    }

    for (const Section& section : order) {
        const auto& [technique, table] = section;
        const auto& keys = missing[section];
        const toml::node* uniforms_node = (*technique).get(table);
        const toml::table* uniforms = uniforms_node ? uniforms_node->as_table() : nullptr;
        if (uniforms_node && !uniforms) {
            const auto at = uniforms_node->source().begin;
            return Diagnostic::error(path, static_cast<int>(at.line), static_cast<int>(at.column),
                                     "cannot save " + table + ": expected '" + table + "' to be a table");
        }
        if (uniforms && uniforms->is_inline()) {
            // `uniforms = { a = 1.0 }`: the new keys go before the closing brace.
            const std::size_t close = offset_of(text, uniforms->source().end) - 1;
            std::string added;
            for (const UniformEdit* edit : keys)
                added += (uniforms->empty() && added.empty() ? " " : ", ") + format_key(edit->uniform) + " = " +
                         format_value(edit->values);
            std::size_t at = close;
            while (at > 0 && text[at - 1] == ' ') --at;  // keep the space before the brace
            replacements.push_back({at, at, added});
            continue;
        }
        std::string lines;
        std::size_t at = 0;
        if (uniforms) {
            // After the last key of the table; a table opened by dotted keys gets dotted keys.
            toml::source_index last = uniforms->source().begin.line;
            for (const auto& [key, child] : *uniforms) last = std::max(last, child.source().end.line);
            const bool header = opened_by_header(text, *uniforms);
            at = end_of_line(text, start_of_line(text, last));
            for (const UniformEdit* edit : keys)
                lines += (header ? "" : table + ".") + format_key(edit->uniform) + " = " + format_value(edit->values) + "\n";
        } else {
            at = end_of_line(text, start_of_line(text, section_last_line(text, *technique, headers)));
            lines = "[technique." + table + "]\n";
            for (const UniformEdit* edit : keys)
                lines += format_key(edit->uniform) + " = " + format_value(edit->values) + "\n";
        }
        if (at > 0 && text[at - 1] != '\n') lines = "\n" + lines;
        replacements.push_back({at, at, lines});
    }

    std::stable_sort(replacements.begin(), replacements.end(),
                     [](const Replacement& a, const Replacement& b) { return a.begin > b.begin; });
    std::string out(text);
    for (const Replacement& r : replacements) out.replace(r.begin, r.end - r.begin, r.text);
    return out;
}

}  // namespace tamarin
