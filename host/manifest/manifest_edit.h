// Targeted edits of workspace.toml: the window's "save" writes tweaked uniform values (and the
// scene's lights) back into the manifest by replacing the text of exactly those values (or inserting the missing keys),
// so comments, key order, spacing and every other value stay byte for byte as the user wrote
// them. No GL, no files: text in, text out (the caller writes it atomically).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/expected.h"

namespace tamarin {

// One value of one technique, to be written as `uniform = value` (one number) or
// `uniform = [a, b, …]` under that technique's [technique.uniforms] (or the sub-table `table`
// names: "material" for [technique.material]'s ambient, diffuse, specular and shininess).
struct UniformEdit {
    std::string technique;  // the technique's name (its `name`, else its plugin's)
    std::string uniform;    // the key
    std::vector<double> values;
    std::string table = "uniforms";
};

// Applies `edits` to the manifest `text`. A key that exists has its value's text replaced
// (whatever it spanned, multi-line arrays included); a missing key is added after the last key
// of the technique's table (uniforms, material), which is created at the end of the
// technique's section when it has none. Errors (named after `path`) when the text does not parse or a technique is
// not in it; the text is then not changed at all.
Expected<std::string> apply_uniform_edits(std::string_view text, const std::vector<UniformEdit>& edits,
                                          const std::string& path);

// One key of a table addressed by its path ("scene.light", "scene.lights[2]": an entry of an
// array of tables by index): set to numbers or a string, or removed. What the light editor
// saves, where changing a light's type renames `position` to `direction` and drops spot keys.
struct TableEdit {
    enum class Action { numbers, text, remove };
    std::string table;
    std::string key;
    Action action = Action::numbers;
    std::vector<double> numbers;  // Action::numbers: one number, or an array
    std::string text;             // Action::text: written as a TOML basic string

    static TableEdit set(std::string table, std::string key, std::vector<double> numbers) {
        return {std::move(table), std::move(key), Action::numbers, std::move(numbers), {}};
    }
    static TableEdit set_text(std::string table, std::string key, std::string text) {
        return {std::move(table), std::move(key), Action::text, {}, std::move(text)};
    }
    static TableEdit remove(std::string table, std::string key) {
        return {std::move(table), std::move(key), Action::remove, {}, {}};
    }
};

// Applies `edits` to the manifest `text` as apply_uniform_edits does: a key that exists has its
// value's text replaced; a missing key is added after the table's last key (or after its
// header, for a table without keys; inside the braces of an inline table; with the same
// prefix where the table is opened by dotted keys); a removed key loses its whole line (its
// comment too), or in an inline table its `key = value` and one comma. Removing a key that is
// not there changes nothing. Errors (named after `path`, at the table's line where it has one)
// when the text does not parse or a table is not in it; the text is then not changed at all.
Expected<std::string> apply_table_edits(std::string_view text, const std::vector<TableEdit>& edits,
                                        const std::string& path);

}  // namespace tamarin
