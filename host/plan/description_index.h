// The technique's description indexed by name, once per plan: planning asks it for targets,
// uniforms and texture slots by name for every pass and every sampler, and for each slot's
// target reference ("gbuffer.1"), which is split here once instead of at each question.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "plugin/technique_description.h"

namespace tamarin {

// A texture slot's reference to a render target's colour attachment: "gbuffer.1" → (gbuffer, 1).
struct TargetReference {
    std::string target;
    uint32_t attachment = 0;
};

// Built after the workspace's passes and targets are laid over the description; it refers to
// that description, which must outlive it and stay as it is. A name given twice finds the
// first, as a search from the front would.
class DescriptionIndex {
public:
    explicit DescriptionIndex(const TechniqueDescription& description);

    const TechniqueDescription& description() const { return *m_description; }
    const RenderTargetDescription* target(const std::string& name) const;
    const UniformDescription* uniform(const std::string& name) const;
    const TextureDescription* texture(const std::string& sampler) const;
    // The target the slot `textures[slot]` reads; empty `target` for an image slot.
    const TargetReference& slot_target(std::size_t slot) const { return m_slot_targets[slot]; }
    const std::vector<std::string>& target_names() const { return m_target_names; }

private:
    const TechniqueDescription* m_description;
    std::unordered_map<std::string, std::size_t> m_targets, m_uniforms, m_textures;
    std::vector<TargetReference> m_slot_targets;
    std::vector<std::string> m_target_names;  // in the description's order, for messages
};

}  // namespace tamarin
