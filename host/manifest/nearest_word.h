// "Did you mean …?" for misspelt keys, enum values and names.
#pragma once

#include <string>
#include <vector>

namespace tamarin {

// Levenshtein-nearest of `candidates` to `word`, or "" when none is close enough to suggest.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace tamarin
