#include "window/tweak_set.h"

namespace tamarin {

void TweakSet::set(const std::string& technique, const std::string& uniform, std::vector<double> value,
                   const std::vector<double>& original) {
    auto [it, added] = m_tweaks[technique].try_emplace(uniform, Tweak{value, original});
    if (!added) it->second.value = std::move(value);
}

std::vector<std::pair<std::string, std::vector<double>>> TweakSet::values_of(const std::string& technique) const {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    if (auto it = m_tweaks.find(technique); it != m_tweaks.end())
        for (const auto& [uniform, tweak] : it->second) out.emplace_back(uniform, tweak.value);
    return out;
}

std::vector<std::pair<std::string, std::vector<double>>> TweakSet::originals_of(const std::string& technique) const {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    if (auto it = m_tweaks.find(technique); it != m_tweaks.end())
        for (const auto& [uniform, tweak] : it->second) out.emplace_back(uniform, tweak.original);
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
        for (const auto& [uniform, tweak] : tweaks)
            if (tweak.value != tweak.original) out.push_back({technique, uniform, tweak.value});
    return out;
}

}  // namespace tamarin
