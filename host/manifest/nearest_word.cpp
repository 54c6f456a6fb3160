// "Did you mean …?" for misspelt keys and enum values.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "manifest/nearest_word.h"

namespace tamarin {

namespace {

// Levenshtein distance that also counts swapping two neighbours as one edit (optimal string
// alignment), since "tarnslate" is a far more common typo than two substitutions.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    // Three rows suffice: the transposition looks two rows back.
    std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
    for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                current[j] = std::min(current[j], before[j - 2] + 1);
        }
        std::swap(before, previous);
        std::swap(previous, current);
    }
    return previous[m];
}

}  // namespace

std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates) {
    if (word.empty()) return {};
    const std::string* best = nullptr;
    std::size_t best_distance = 0;
    for (const auto& candidate : candidates) {
        if (candidate.empty()) continue;
        const std::size_t distance = edit_distance(word, candidate);
        // A third of the longer word may be wrong; beyond that a suggestion is noise.
        const std::size_t limit = std::max<std::size_t>(1, std::max(word.size(), candidate.size()) / 3);
        if (distance > limit) continue;
        if (!best || distance < best_distance) {
            best = &candidate;
            best_distance = distance;
        }
    }
    return best ? *best : std::string{};
}

}  // namespace tamarin
