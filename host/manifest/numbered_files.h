// Finding a texture's numbered files by a pattern: `levels = "wood_*.png"` (the mip levels) or
// `slices = "ct/slice_*.png"` (a volume's slices), `*` standing for a decimal number (`0`, `17`,
// `007`). Pure: it matches names, the caller lists the folder and resolves the files.
#pragma once

#include <string>
#include <vector>

#include "core/expected.h"

namespace tamarin {

// The names among `files` (one folder's, without the folder) that are `pattern` (prefix + '*' +
// suffix, compared with letter case) with a number for the '*', ordered by that number. The
// numbers must run without a gap from `first` (0 for mip levels), or from the smallest found
// when `first` is negative, and no number may be given twice ("7" and "07"); at most `most`
// files. The error says what is missing or doubled, with `where` (the pattern as written).
Expected<std::vector<std::string>> match_numbered_files(const std::vector<std::string>& files,
                                                        const std::string& pattern, int first, std::size_t most,
                                                        const std::string& where);

}  // namespace tamarin
