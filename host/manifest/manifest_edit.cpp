// Edits are planned against the original text (byte ranges from toml++'s source regions) and
// applied from the end backwards, so every planned range stays valid while the text changes.
#include "manifest/manifest_edit.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <toml++/toml.h>

#include "manifest/manifest_limits.h"
#include "manifest/manifest_writer.h"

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

Expected<toml::table> parse_document(std::string_view text, const std::string& path) {
    if (auto nesting = check_manifest_nesting(text, path); !nesting) return nesting.error();
#if TOML_EXCEPTIONS
    try {
        return toml::parse(text, std::string_view(path));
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
    return std::move(result).table();
#endif
}

bool opened_by_header(std::string_view text, const toml::table& table) {
    const std::size_t at = offset_of(text, table.source().begin);
    return at < text.size() && text[at] == '[';
}

// New `key = value` pairs (already formatted) for a table that exists: inside an inline
// table's braces, else on lines after its last key (after its header when it has none),
// written with the prefix its keys have where dotted keys open it (`uniforms.a = 1.0`).
// `emptied`: every key the table had is being removed by the same save.
Replacement insertion_into(std::string_view text, const toml::table& table,
                           const std::vector<std::pair<std::string, std::string>>& pairs, bool emptied = false) {
    if (table.is_inline()) {
        // `uniforms = { a = 1.0 }`: the new keys go before the closing brace.
        std::size_t at = offset_of(text, table.source().end) - 1;
        std::string added;
        for (const auto& [key, value] : pairs) added += ((table.empty() || emptied) && added.empty() ? " " : ", ") + key + " = " + value;
        while (at > 0 && text[at - 1] == ' ') --at;  // keep the space before the brace
        return {at, at, added};
    }
    toml::source_index last = table.source().begin.line;
    std::string prefix;
    toml::source_index first_key_line = 0;
    for (const auto& [key, child] : table) {
        // A sub-table with its own [header] ([[header]]) is a later section, not this one's text.
        const toml::array* array = child.as_array();
        if ((child.is_table() && opened_by_header(text, *child.as_table())) ||
            (array && !array->empty() && array->is_array_of_tables() && opened_by_header(text, *array->get(0)->as_table())))
            continue;
        last = std::max(last, child.source().end.line);
        if (!opened_by_header(text, table) && (first_key_line == 0 || key.source().begin.line < first_key_line)) {
            // What precedes the key on its line, less the indentation: `uniforms.` of `uniforms.a`.
            first_key_line = key.source().begin.line;
            const std::size_t from = start_of_line(text, first_key_line);
            const std::size_t key_at = offset_of(text, key.source().begin);
            const std::string_view before = text.substr(from, key_at - from);
            const std::size_t start = before.find_first_not_of(" \t");
            prefix = start == std::string_view::npos ? std::string() : std::string(before.substr(start));
        }
    }
    const std::size_t at = end_of_line(text, start_of_line(text, last));
    std::string lines;
    for (const auto& [key, value] : pairs) lines += prefix + key + " = " + value + "\n";
    if (at > 0 && text[at - 1] != '\n') lines = "\n" + lines;
    return {at, at, lines};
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

// Applied from the end backwards, so every planned range stays valid while the text changes.
std::string replaced(std::string_view text, std::vector<Replacement> replacements) {
    std::stable_sort(replacements.begin(), replacements.end(),
                     [](const Replacement& a, const Replacement& b) { return a.begin > b.begin; });
    std::string out(text);
    for (const Replacement& r : replacements) out.replace(r.begin, r.end - r.begin, r.text);
    return out;
}

// A key and its value taken out: the whole line(s) in a standard table (one pair per line, its
// comment describes it), `key = value` and one comma in an inline table.
Replacement removal_of(std::string_view text, const toml::table& table, const toml::key& key, const toml::node& value) {
    if (!table.is_inline())
        return {start_of_line(text, key.source().begin.line), end_of_line(text, offset_of(text, value.source().end)), ""};
    std::size_t begin = offset_of(text, key.source().begin), end = offset_of(text, value.source().end);
    std::size_t after = end;
    while (after < text.size() && (text[after] == ' ' || text[after] == '\t')) ++after;
    if (after < text.size() && text[after] == ',') {
        end = after + 1;  // `a = 1, b = 2` → `b = 2`
        while (end < text.size() && (text[end] == ' ' || text[end] == '\t')) ++end;
    } else {
        std::size_t before = begin;
        while (before > 0 && (text[before - 1] == ' ' || text[before - 1] == '\t')) --before;
        // `a = 1, b = 2` → `a = 1`; the only key: `{ a = 1 }` → `{ }`, spaces before it too
        begin = before > 0 && text[before - 1] == ',' ? before - 1 : before;
    }
    return {begin, end, ""};
}

}  // namespace

Expected<std::string> apply_uniform_edits(std::string_view text, const std::vector<UniformEdit>& edits,
                                          const std::string& path) {
    auto parsed = parse_document(text, path);
    if (!parsed) return parsed.error();
    const toml::table& document = *parsed;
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
                                    toml_numbers(edit.values)});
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
        if (uniforms) {
            std::vector<std::pair<std::string, std::string>> pairs;
            for (const UniformEdit* edit : keys) pairs.emplace_back(toml_key(edit->uniform), toml_numbers(edit->values));
            replacements.push_back(insertion_into(text, *uniforms, pairs));
            continue;
        }
        const std::size_t at = end_of_line(text, start_of_line(text, section_last_line(text, *technique, headers)));
        std::string lines = "[technique." + table + "]\n";
        for (const UniformEdit* edit : keys) lines += toml_key(edit->uniform) + " = " + toml_numbers(edit->values) + "\n";
        if (at > 0 && text[at - 1] != '\n') lines = "\n" + lines;
        replacements.push_back({at, at, lines});
    }

    return replaced(text, std::move(replacements));
}

Expected<std::string> apply_table_edits(std::string_view text, const std::vector<TableEdit>& edits,
                                        const std::string& path) {
    auto parsed = parse_document(text, path);
    if (!parsed) return parsed.error();
    const toml::table& document = *parsed;
    std::vector<Replacement> replacements;
    std::map<const toml::table*, std::vector<std::pair<std::string, std::string>>> missing;  // table → new pairs
    std::vector<const toml::table*> order;
    std::map<const toml::table*, std::size_t> removed;  // keys that go, per table
    for (const TableEdit& edit : edits) {
        const toml::node_view<const toml::node> node = toml::at_path(document, edit.table);
        const toml::table* table = node.as_table();
        if (!table)
            return Diagnostic::error(path, node ? static_cast<int>(node.node()->source().begin.line) : 0, 0,
                                     "cannot save '" + edit.key + "': expected a table [" + edit.table + "] in the manifest");
        if (edit.action == TableEdit::Action::numbers && edit.numbers.empty())
            return Diagnostic::error(path, static_cast<int>(table->source().begin.line), 0,
                                     "cannot save '" + edit.key + "' of [" + edit.table + "]: it has no value");
        const std::string value = edit.action == TableEdit::Action::text ? toml_string(edit.text) : toml_numbers(edit.numbers);
        const auto existing = std::find_if(table->begin(), table->end(), [&](const auto& pair) { return pair.first.str() == edit.key; });
        if (edit.action == TableEdit::Action::remove) {
            if (existing != table->end()) {
                replacements.push_back(removal_of(text, *table, existing->first, existing->second));
                ++removed[table];
            }
            continue;
        }
        if (existing != table->end()) {
            replacements.push_back({offset_of(text, existing->second.source().begin),
                                    offset_of(text, existing->second.source().end), value});
            continue;
        }
        if (!missing.contains(table)) order.push_back(table);
        missing[table].emplace_back(toml_key(edit.key), value);
    }
    for (const toml::table* table : order)
        replacements.push_back(insertion_into(text, *table, missing[table], removed[table] == table->size()));
    return replaced(text, std::move(replacements));
}

}  // namespace tamarin
