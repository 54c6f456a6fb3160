#include "manifest/numbered_files.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace tamarin {

Expected<std::vector<std::string>> match_numbered_files(const std::vector<std::string>& files,
                                                        const std::string& pattern, int first, std::size_t most,
                                                        const std::string& where) {
    const std::size_t star = pattern.find('*');
    if (star == std::string::npos || pattern.find('*', star + 1) != std::string::npos)
        return Diagnostic::error(where + " must have one '*' standing for the number");
    const std::string prefix = pattern.substr(0, star), suffix = pattern.substr(star + 1);
    // In name order, so which of two files of one number is named first does not depend on the listing.
    std::vector<std::string> sorted = files;
    std::sort(sorted.begin(), sorted.end());
    std::map<long, std::string> by_number;
    for (const auto& name : sorted) {
        if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
        // Nine digits at most: a number, not a hash or a date someone named a file by.
        if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
            continue;
        const long number = std::stol(digits);
        if (auto [it, added] = by_number.emplace(number, name); !added)
            return Diagnostic::error(where + ": '" + it->second + "' and '" + name + "' are both number " +
                                     std::to_string(number));
    }
    if (by_number.empty()) return Diagnostic::error(where + " matches no file");
    if (by_number.size() > most)
        return Diagnostic::error(where + " matches " + std::to_string(by_number.size()) + " files; at most " +
                                 std::to_string(most));
    long expected = first >= 0 ? first : by_number.begin()->first;
    std::vector<std::string> names;
    for (const auto& [number, name] : by_number) {
        if (number != expected)
            return Diagnostic::error(where + " has no number " + std::to_string(expected) + " (" +
                                     std::string(prefix) + std::to_string(expected) + suffix + "), but has '" + name +
                                     "'");
        names.push_back(name);
        ++expected;
    }
    return names;
}

}  // namespace tamarin
