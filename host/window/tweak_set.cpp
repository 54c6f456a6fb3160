#include "window/tweak_set.h"

namespace tamarin {

void TweakSet::set(const std::string& technique, const std::string& key, std::vector<double> value,
                   const std::vector<double>& original, const std::string& table) {
    auto [it, added] = m_tweaks[technique].try_emplace(Key{table, key}, Tweak{value, original});
    if (!added) it->second.value = std::move(value);
}

std::vector<std::pair<std::string, std::vector<double>>> TweakSet::values_of(const std::string& technique,
                                                                              const std::string& table) const {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    if (auto it = m_tweaks.find(technique); it != m_tweaks.end())
        for (const auto& [key, tweak] : it->second)
            if (key.first == table) out.emplace_back(key.second, tweak.value);
    return out;
}

std::vector<std::pair<std::string, std::vector<double>>> TweakSet::originals_of(const std::string& technique,
                                                                                 const std::string& table) const {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    if (auto it = m_tweaks.find(technique); it != m_tweaks.end())
        for (const auto& [key, tweak] : it->second)
            if (key.first == table) out.emplace_back(key.second, tweak.original);
    return out;
}

std::vector<std::string> TweakSet::techniques() const {
    std::vector<std::string> out;
    for (const auto& [technique, tweaks] : m_tweaks) out.push_back(technique);
    return out;
}

std::vector<UniformEdit> TweakSet::edits() const {
    std::vector<UniformEdit> out;
    for (const auto& [technique, tweaks] : m_tweaks)
        for (const auto& [key, tweak] : tweaks)
            if (tweak.value != tweak.original) out.push_back({technique, key.second, tweak.value, key.first});
    return out;
}

}  // namespace tamarin
