// Edits are planned against the original text (byte ranges from toml++'s source regions) and
// applied from the end backwards, so every planned range stays valid while the text changes.
#include "manifest/manifest_edit.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <toml++/toml.h>

#include "manifest/manifest_limits.h"
#include "manifest/manifest_writer.h"

namespace tamarin {

namespace {

constexpr std::string_view k_byte_order_mark = "\xEF\xBB\xBF";

// Byte offset of toml++'s (1-based line, 1-based column in code points) within `text`.
// toml++ counts line 1's columns after a byte-order mark, so the offsets do too.
std::size_t offset_of(std::string_view text, const toml::source_position& at) {
    std::size_t offset = text.starts_with(k_byte_order_mark) ? k_byte_order_mark.size() : 0;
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
    if (prefix.find('{') != std::string::npos) {
        // Keys dotted inside an inline table (`u = { l.x = 1.0 }`): `, l.y = …` after its last
        // value, with the dotted part of the prefix.
        const std::size_t cut = prefix.find_last_of("{,");
        std::string dotted = prefix.substr(cut + 1);
        dotted.erase(0, std::min(dotted.size(), dotted.find_first_not_of(" \t")));
        std::size_t end = 0;
        for (const auto& [key, child] : table) end = std::max(end, offset_of(text, child.source().end));
        std::string added;
        for (const auto& [key, value] : pairs) added += ", " + dotted + key + " = " + value;
        return {end, end, added};
    }
    const std::size_t at = end_of_line(text, start_of_line(text, last));
    std::string lines;
    for (const auto& [key, value] : pairs) lines += prefix + key + " = " + value + "\n";
    if (at > 0 && text[at - 1] != '\n') lines = "\n" + lines;
    return {at, at, lines};
}

// The last line any value of `node` reaches (multi-line strings and arrays included).
toml::source_index last_value_line(const toml::node& node) {
    toml::source_index last = node.source().end.line;
    if (const toml::table* table = node.as_table())
        for (const auto& [key, child] : *table) last = std::max(last, last_value_line(child));
    else if (const toml::array* array = node.as_array())
        for (const auto& child : *array) last = std::max(last, last_value_line(child));
    return last;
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
    // Blank and comment lines that precede the next section belong to it (they describe it),
    // but a line of a value (a multi-line string's "# …" line) is never one of them.
    const toml::source_index floor = std::max(begin, last_value_line(technique));
    while (last > floor) {
        const std::size_t from = start_of_line(text, last);
        const std::string_view line = text.substr(from, end_of_line(text, from) - from);
        const std::size_t first = line.find_first_not_of(" \t\r\n");
        if (first != std::string_view::npos && line[first] != '#') break;
        --last;
    }
    return last;
}

// The file's own line ending: CRLF when its first line ends so, else LF.
bool uses_crlf(std::string_view text) {
    const std::size_t newline = text.find('\n');
    return newline != std::string_view::npos && newline > 0 && text[newline - 1] == '\r';
}

// Applied from the end backwards, so every planned range stays valid while the text changes;
// the lines added end as the file's lines do.
std::string replaced(std::string_view text, std::vector<Replacement> replacements) {
    std::stable_sort(replacements.begin(), replacements.end(),
                     [](const Replacement& a, const Replacement& b) { return a.begin > b.begin; });
    const bool crlf = uses_crlf(text);
    std::string out(text);
    for (Replacement& r : replacements) {
        if (crlf)
            for (std::size_t at = r.text.find('\n'); at != std::string::npos; at = r.text.find('\n', at + 2))
                r.text.insert(at, 1, '\r');
        out.replace(r.begin, r.end - r.begin, r.text);
    }
    return out;
}

// Where a uniform's value lives inside its section table: a struct's member "l.position" or
// "lights[2].color" in the table of members the manifest gives it (`[technique.uniforms.l]`,
// `l = { position = … }`), else the key itself. Returns the table and the key within it.
template <typename Table>
std::pair<Table*, std::string> member_slot(Table* table, const std::string& name) {
    std::string_view rest = name;
    while (!table->contains(rest)) {
        const std::size_t cut = rest.find_first_of(".[");
        if (cut == std::string_view::npos || cut == 0) break;
        auto* child = table->get(rest.substr(0, cut));
        std::string_view after = rest.substr(cut);
        if (after[0] == '[') {
            const std::size_t close = after.find(']');
            std::size_t index = 0;
            const auto digits = after.substr(1, close == std::string_view::npos ? 0 : close - 1);
            auto* array = child ? child->as_array() : nullptr;
            if (!array || digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string_view::npos ||
                (digits.size() > 1 && digits[0] == '0'))
                break;
            std::from_chars(digits.data(), digits.data() + digits.size(), index);
            child = index < array->size() ? array->get(index) : nullptr;
            after = after.substr(close + 1);
        }
        auto* next = child ? child->as_table() : nullptr;
        if (!next || after.size() < 2 || after[0] != '.') break;
        table = next;
        rest = after.substr(1);
    }
    return {table, std::string(rest)};
}

// The value node `numbers` or `text` reads back as: what toml++ parses from the writer's text.
toml::node_view<toml::node> parsed_value(toml::table& holder, const std::string& value_text) {
    holder = toml::parse("v = " + value_text);
    return holder["v"];
}

// The read-back check: the edited text must parse, through the same parser, to the original
// document with exactly the edited keys changed. `expect` makes those changes in `expected`.
Status check_reads_back(std::string_view edited, const std::string& path, toml::table expected) {
    auto reread = parse_document(edited, path);
    if (!reread) return Diagnostic::error(path, reread.error().line, reread.error().column,
                                          "the save was not written: the edited text would not read back (" +
                                              reread.error().message + ")");
    if (!(*reread == expected))
        return Diagnostic::error(path, 0, 0,
                                 "the save was not written: the edited text would not read back as the values shown "
                                 "(the manifest's layout is one the targeted edit cannot keep); edit the value in the file");
    return ok_status();
}

Status check_finite(const std::vector<double>& values, const std::string& path, const std::string& what) {
    for (double value : values)
        if (!std::isfinite(value))
            return Diagnostic::error(path, 0, 0, "cannot save " + what + ": its value is not a finite number (" +
                                                     toml_number(value) + "); nothing was written");
    return ok_status();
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
    toml::table expected = document;  // what the edited text must read back as
    std::set<toml::source_index> headers;
    collect_header_lines(document, headers);
    const toml::array* techniques = document["technique"].as_array();

    // Edits grouped by technique, in the order given, so new keys keep that order.
    std::vector<Replacement> replacements;
    using Section = std::pair<const toml::table*, std::string>;  // a technique, one of its tables
    std::map<Section, std::vector<const UniformEdit*>> missing;
    std::vector<Section> order;
    std::map<const toml::table*, std::vector<std::pair<std::string, std::string>>> missing_members;
    std::vector<const toml::table*> member_order;
    for (const UniformEdit& edit : edits) {
        const toml::table* technique = nullptr;
        std::size_t technique_index = 0;
        for (std::size_t i = 0; techniques && i < techniques->size(); ++i) {
            const toml::table* t = techniques->get(i)->as_table();
            if (!t) continue;
            const auto name = (*t)["name"].value<std::string>();
            const auto plugin = (*t)["plugin"].value<std::string>();
            if (name ? *name == edit.technique : plugin && *plugin == edit.technique) {
                technique = t;
                technique_index = i;
                break;
            }
        }
        if (!technique)
            return Diagnostic::error(path, 0, 0, "cannot save uniform '" + edit.uniform + "': expected a [[technique]] named '" +
                                                     edit.technique + "' in the manifest");
        if (edit.values.empty())
            return Diagnostic::error(path, 0, 0, "cannot save uniform '" + edit.uniform + "': it has no value");
        if (auto finite = check_finite(edit.values, path, "uniform '" + edit.uniform + "'"); !finite) return finite.error();
        const std::string value = toml_numbers(edit.values);
        toml::table holder;
        {
            toml::table& expected_technique = *expected["technique"].as_array()->get(technique_index)->as_table();
            if (!expected_technique.contains(edit.table)) expected_technique.insert(edit.table, toml::table{});
            if (toml::table* section = expected_technique[edit.table].as_table()) {
                auto [slot, key] = member_slot(section, edit.uniform);
                slot->insert_or_assign(key, *parsed_value(holder, value).node());
            }
        }
        const toml::table* uniforms = (*technique)[edit.table].as_table();
        if (uniforms) {
            const auto [slot, key] = member_slot(uniforms, edit.uniform);
            if (const toml::node* existing = slot->get(key)) {
                replacements.push_back({offset_of(text, existing->source().begin), offset_of(text, existing->source().end), value});
            } else if (slot != uniforms) {
                if (!missing_members.contains(slot)) member_order.push_back(slot);
                missing_members[slot].emplace_back(toml_key(key), value);
            } else {
                const Section section{technique, edit.table};
                if (!missing.contains(section)) order.push_back(section);
                missing[section].push_back(&edit);
            }
            continue;
        }
        const Section section{technique, edit.table};
        if (!missing.contains(section)) order.push_back(section);
        missing[section].push_back(&edit);
    }
    for (const toml::table* slot : member_order) replacements.push_back(insertion_into(text, *slot, missing_members[slot]));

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

    std::string out = replaced(text, std::move(replacements));
    if (auto reads_back = check_reads_back(out, path, std::move(expected)); !reads_back) return reads_back.error();
    return out;
}

Expected<std::string> apply_table_edits(std::string_view text, const std::vector<TableEdit>& edits,
                                        const std::string& path) {
    auto parsed = parse_document(text, path);
    if (!parsed) return parsed.error();
    const toml::table& document = *parsed;
    toml::table expected = document;  // what the edited text must read back as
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
        if (auto finite = check_finite(edit.numbers, path, "'" + edit.key + "' of [" + edit.table + "]"); !finite)
            return finite.error();
        const std::string value = edit.action == TableEdit::Action::text ? toml_string(edit.text) : toml_numbers(edit.numbers);
        if (toml::table* expected_table = toml::at_path(expected, edit.table).as_table()) {
            toml::table holder;
            if (edit.action == TableEdit::Action::remove) expected_table->erase(edit.key);
            else expected_table->insert_or_assign(edit.key, *parsed_value(holder, value).node());
        }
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
    std::string out = replaced(text, std::move(replacements));
    if (auto reads_back = check_reads_back(out, path, std::move(expected)); !reads_back) return reads_back.error();
    return out;
}

}  // namespace tamarin
