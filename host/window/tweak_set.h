// The values the artist changed in the panel, per technique and uniform, beside the value the
// manifest gave each: what the renderer draws with, what "save" writes (only the values that
// differ from the file) and what "revert" undoes. They outlive a rebuild of the technique (a
// shader save) and are applied again to the new one.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "workspace/manifest_edit.h"

namespace tamarin {

class TweakSet {
public:
    // `original` is kept from the first change of this uniform: the value revert restores.
    void set(const std::string& technique, const std::string& uniform, std::vector<double> value,
             const std::vector<double>& original);
    // The tweaked values of one technique, to apply to a freshly built renderer.
    std::vector<std::pair<std::string, std::vector<double>>> values_of(const std::string& technique) const;
    // The values revert restores: the file's, for every tweaked uniform of `technique`.
    std::vector<std::pair<std::string, std::vector<double>>> originals_of(const std::string& technique) const;
    std::vector<std::string> techniques() const;
    // What save writes: the uniforms whose value differs from the file's, in name order.
    std::vector<UniformEdit> edits() const;
    bool has_changes() const { return !edits().empty(); }
    void clear() { m_tweaks.clear(); }

private:
    struct Tweak {
        std::vector<double> value, original;
    };
    std::map<std::string, std::map<std::string, Tweak>> m_tweaks;  // technique → uniform
};

}  // namespace tamarin
