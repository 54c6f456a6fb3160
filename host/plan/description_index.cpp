#include "plan/description_index.h"

namespace tamarin {

namespace {

template <class T, class Name>
void index_by(const std::vector<T>& items, Name name, std::unordered_map<std::string, std::size_t>& out) {
    out.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) out.emplace(name(items[i]), i);  // the first keeps it
}

template <class T>
const T* lookup(const std::vector<T>& items, const std::unordered_map<std::string, std::size_t>& index,
                const std::string& name) {
    const auto it = index.find(name);
    return it == index.end() ? nullptr : &items[it->second];
}

}  // namespace

DescriptionIndex::DescriptionIndex(const TechniqueDescription& description) : m_description(&description) {
    index_by(description.render_targets, [](const RenderTargetDescription& t) { return t.name; }, m_targets);
    index_by(description.uniforms, [](const UniformDescription& u) { return u.name; }, m_uniforms);
    index_by(description.textures, [](const TextureDescription& t) { return t.sampler; }, m_textures);
    for (const auto& t : description.render_targets) m_target_names.push_back(t.name);
    for (const auto& t : description.textures) {
        if (t.render_target.empty()) {
            m_slot_targets.emplace_back();
            continue;
        }
        auto [name, attachment] = split_target_reference(t.render_target);
        m_slot_targets.push_back({std::move(name), attachment});
    }
}

const RenderTargetDescription* DescriptionIndex::target(const std::string& name) const {
    return lookup(m_description->render_targets, m_targets, name);
}

const UniformDescription* DescriptionIndex::uniform(const std::string& name) const {
    return lookup(m_description->uniforms, m_uniforms, name);
}

const TextureDescription* DescriptionIndex::texture(const std::string& sampler) const {
    return lookup(m_description->textures, m_textures, sampler);
}

}  // namespace tamarin
