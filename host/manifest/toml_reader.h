// The one node reader of workspace.toml (and of a vertices file): positions, type names, "did
// you mean", the unknown-key check from a section's rows (manifest_fields.h) and the typed reads
// every section's reader is built from. Each problem is appended to an error list as a
// Diagnostic at its node; a read returns nullopt and the caller carries on, so that the problem
// nearest the top of the file can be reported. toml++ is private to manifest/: only its .cpp
// files include this header.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <toml++/toml.h>

#include "core/diagnostic.h"
#include "core/expected.h"
#include "core/gl_state_names.h"
#include "manifest/manifest_fields.h"
#include "manifest/manifest_names.h"
#include "workspace/workspace.h"

namespace tamarin {

struct Pos {
    int line = 0;
    int column = 0;
};
Pos pos_of(const toml::source_region& region);

const char* type_name(const toml::node& node);          // "string", "table" …
const char* type_with_article(const toml::node& node);  // "a string", "a table" …
std::string number_text(const toml::node& node);         // a number node as the user wrote it
std::string join(const std::vector<std::string>& words);
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);  // "; did you mean 'x'?"
bool matches(std::string_view text, bool (*allowed)(char));

struct Entry {
    const toml::key* key;
    const toml::node* node;
};
// toml::table is ordered by key; the manifest's own order is what users expect for lists
// (textures, uniforms) and for which unknown key is reported first.
std::vector<Entry> in_file_order(const toml::table& table);

// A key of a section by its row: `field(table, CameraKey::eye)`.
template <class Key>
const toml::node* field(const toml::table& table, Key key) {
    return table.get(key_text(key));
}

template <class E>
using Choices = std::initializer_list<std::pair<std::string_view, E>>;

// TOML text of a manifest or a vertices file, its nesting bounded first (toml++ recurses).
Expected<toml::table> parse_toml(const std::string& text, const std::string& file);

// One of replay's own small TOML files (a suite, an expectations list), read whole and parsed;
// `what` names the flag in errors ("--suite: cannot read the file").
Expected<toml::table> read_small_toml_file(const std::filesystem::path& path, const std::string& what);

// How a node's type is named in "got …": the manifest's sections say "got string", the pass
// table (written later, with its own reader until they merged) "got a string". Both are kept
// as they are: the tests and users' scripts quote them.
enum class TypeWording { bare, article };

class TomlReader {
public:
    TomlReader(std::string file, std::vector<Diagnostic>& errors, TypeWording wording = TypeWording::bare)
        : m_file(std::move(file)), m_sink(errors), m_wording(wording) {}

    const std::string& file() const { return m_file; }
    SourceLocation location(Pos at) const { return {m_file, at.line, at.column}; }
    SourceLocation where(const toml::node& node) const { return location(pos_of(node.source())); }
    SourceLocation where(const toml::key& key) const { return location(pos_of(key.source())); }
    std::size_t error_count() const { return m_sink.size(); }

    void error(Pos at, std::string message) {
        m_sink.push_back(Diagnostic::error(m_file, at.line, at.column, std::move(message)));
    }
    void error(const SourceLocation& at, std::string message) {
        m_sink.push_back(Diagnostic::error(at.file, at.line, at.column, std::move(message)));
    }
    void error(const toml::node& node, std::string message) { error(pos_of(node.source()), std::move(message)); }
    void error(const toml::key& key, std::string message) { error(pos_of(key.source()), std::move(message)); }
    void error(Diagnostic diagnostic) { m_sink.push_back(std::move(diagnostic)); }

    const char* type_of(const toml::node& node) const {
        return m_wording == TypeWording::article ? type_with_article(node) : type_name(node);
    }

    // Every key of `table` that is not a row of `section`: "unknown key 'x' in [scene]; did you mean …".
    void check_keys(const toml::table& table, const ManifestSection& section) {
        check_keys(table, std::string(section.context), section);
    }
    // The same, with the context said for this table ("in texture 'u_sky'").
    void check_keys(const toml::table& table, const std::string& context, const ManifestSection& section);

    const toml::table* table_value(const toml::node& node, std::string_view key);
    std::optional<std::string> string_value(const toml::node& node, std::string_view key);
    std::optional<bool> boolean_value(const toml::node& node, std::string_view key);
    // "must be an integer, got …" then "must be in low..high, got …".
    std::optional<int> integer_in(const toml::node& node, std::string_view key, int low, int high);
    std::optional<double> number_value(const toml::node& node, std::string_view key);  // finite
    std::optional<double> positive(const toml::node& node, std::string_view key);      // > 0, a float's range
    bool fits_single_precision(const toml::node& node, std::string_view key, double value);
    std::optional<std::vector<double>> numbers(const toml::node& node, std::string_view key, std::size_t min_count,
                                               std::size_t max_count, bool booleans = false);
    std::optional<glm::dvec3> vec3(const toml::node& node, std::string_view key);
    // A colour: one number (grey) or three.
    std::optional<glm::dvec3> colour(const toml::node& node, std::string_view key);
    // A string naming one of `choices`; a near miss gets "did you mean".
    // `choices` are a table of manifest_names.h or a list written at the call.
    template <class E>
    std::optional<E> choice(const toml::node& node, std::string_view key, std::span<const std::pair<std::string_view, E>> choices);
    template <class E>
    std::optional<E> choice(const toml::node& node, std::string_view key, Choices<E> choices) {
        return choice<E>(node, key, std::span<const std::pair<std::string_view, E>>(choices.begin(), choices.size()));
    }
    template <class E, std::size_t N>
    std::optional<E> choice(const toml::node& node, std::string_view key, const NameRow<E> (&rows)[N]) {
        return choice<E>(node, key, std::span<const NameRow<E>>(rows));
    }
    // A GL state by its manifest name (core/gl_state_names.h); "default" is not spelt.
    template <class E, std::size_t N>
    std::optional<E> named(const toml::node& node, std::string_view key, const GlStateName<E> (&rows)[N]);

    // The pass table's reads: one message for type and range together.
    std::optional<double> ranged_number(const toml::node& node, std::string_view key, double low, double high);
    std::optional<int> ranged_integer(const toml::node& node, std::string_view key, int low, int high);
    // An array of exactly `count` elements, each read by `element`.
    template <class T, class F>
    std::optional<std::vector<T>> array(const toml::node& node, std::string_view key, std::size_t count,
                                        const char* what, F element);

protected:
    std::string m_file;

private:
    std::optional<std::size_t> pick(const toml::node& node, std::string_view key, const std::vector<std::string>& names);

    std::vector<Diagnostic>& m_sink;
    TypeWording m_wording;
};

template <class E>
std::optional<E> TomlReader::choice(const toml::node& node, std::string_view key,
                                    std::span<const std::pair<std::string_view, E>> choices) {
    std::vector<std::string> names;
    for (const auto& option : choices) names.emplace_back(option.first);
    const auto k = pick(node, key, names);
    if (!k) return std::nullopt;
    return choices[*k].second;
}

template <class E, std::size_t N>
std::optional<E> TomlReader::named(const toml::node& node, std::string_view key, const GlStateName<E> (&rows)[N]) {
    std::vector<std::string> names;
    for (std::size_t k = 1; k < N; ++k) names.emplace_back(rows[k].name);
    const auto k = pick(node, key, names);
    if (!k) return std::nullopt;
    return rows[*k + 1].value;
}

template <class T, class F>
std::optional<std::vector<T>> TomlReader::array(const toml::node& node, std::string_view key, std::size_t count,
                                                const char* what, F element) {
    const auto* a = node.as_array();
    if (!a || a->size() != count) {
        error(node, "'" + std::string(key) + "' must be an array of " + std::to_string(count) + " " + what + ", got " +
                        (a ? std::to_string(a->size()) + " elements" : std::string(type_of(node))));
        return std::nullopt;
    }
    std::vector<T> out;
    for (std::size_t k = 0; k < count; ++k) {
        auto v = element(*a->get(k), std::string(key) + "[" + std::to_string(k) + "]");
        if (!v) return std::nullopt;
        out.push_back(*v);
    }
    return out;
}

}  // namespace tamarin
