// Targeted edits of workspace.toml: the window's "save" writes tweaked uniform values back into
// the manifest by replacing the text of exactly those values (or inserting the missing keys),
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

// How a value is written: the shortest text that reads back as the same float (the precision
// the GPU gets) or, for a double a float cannot hold, the same double; always with a decimal
// point or exponent, so it stays a TOML float.
std::string format_toml_number(double value);

}  // namespace tamarin
