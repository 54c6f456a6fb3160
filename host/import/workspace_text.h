// The importer's draft of a workspace (scene, techniques, passes, targets, textures as the
// translator decides them) and its workspace.toml text, written through the manifest's one
// escaper and number format (manifest/manifest_writer.h).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "import/effect_project.h"
#include "import/gl_states.h"
#include "manifest/manifest_writer.h"

namespace tamarin::import {

// Every string and number goes through the one writer (manifest/manifest_writer.h). A value a
// project holds as NaN or infinity (a corrupt state) is written as 0, as the importer always
// has: the manifest it writes must load.
inline std::string number(double value) { return toml_number(std::isfinite(value) ? value : 0.0); }

inline std::string numbers(const std::vector<double>& values) {
    if (values.size() == 1) return number(values[0]);
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + number(values[i]);
    return out + "]";
}

template <std::size_t N>
std::string numbers(const std::array<double, N>& values, std::size_t count = N) {
    return numbers(std::vector<double>(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(count)));
}

// `text` with every byte that is not part of a well-formed UTF-8 sequence replaced by '?': a
// project's names may be in any code page, and TOML (comments included) must be UTF-8.
inline std::string valid_utf8(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const auto byte = static_cast<unsigned char>(text[i]);
        const std::size_t length = byte < 0x80 ? 1 : (byte >> 5) == 0x6 ? 2 : (byte >> 4) == 0xE ? 3 : (byte >> 3) == 0x1E ? 4 : 0;
        bool ok = length != 0 && i + length <= text.size() && !(length == 2 && byte < 0xC2);
        for (std::size_t k = 1; ok && k < length; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
        if (ok) out.append(text.substr(i, length)), i += length;
        else out += '?', ++i;
    }
    return out;
}

// TOML bare keys are [A-Za-z0-9_-]; anything else (RenderMonkey allows spaces) is quoted.
inline std::string key(std::string_view name) { return toml_key(valid_utf8(name)); }

struct PassDraft {
    std::string name;
    std::vector<std::string> vertex, fragment;     // workspace-relative files
    std::string target;                            // "" = the frame
    std::string clear = "default";                 // "default" | "none" | "color_depth" …
    std::array<double, 4> clear_color{0, 0, 0, 1};
    double clear_depth = 1.0;
    PassStates states;
    std::string geometry;                          // "" = the scene's mesh; or a model file
    std::string project_name;                      // the pass's name in the project, when it differs
    std::vector<std::pair<std::string, std::string>> samplers;  // sampler -> render target
};

struct TargetDraft {
    std::string name;
    uint32_t width = 0, height = 0;                // 0: the frame's size
    bool mipmaps = false;
    std::string format = "rgba8";
};

struct TextureDraft {
    std::string sampler;
    std::string inline_table;                      // { file = … } or { generate = … } or { target = … }
};

struct WidgetDraft {
    std::string uniform;
    std::optional<double> min, max, step;
    bool color = false;
};

struct TechniqueDraft {
    std::string name;
    std::vector<PassDraft> passes;
    std::vector<TargetDraft> targets;
    std::vector<TextureDraft> textures;
    std::vector<std::pair<std::string, std::vector<double>>> uniforms;
    std::vector<std::pair<std::string, std::string>> semantics;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::vector<WidgetDraft> widgets;
    std::optional<FixedMaterial> material;
    int assume_version = 0;                        // 0: none written (GLSL's own 110)
    int source_line = 0;
};

struct SceneDraft {
    std::optional<std::string> model_file;         // workspace-relative
    std::string stand_in_kind;                     // when the model is missing
    std::optional<Camera> camera;
    bool frame_camera = false;
    std::optional<std::array<double, 4>> clear_color;
    std::optional<double> spin_degrees_per_second;
    std::optional<FixedFunctionState> lights;      // Shader Designer's eight lights
};

// The whole manifest: a header naming `project` and its `version`, then [scene] and each
// technique with its targets, passes, textures, uniforms, semantics, attributes, widgets and
// material.
std::string workspace_toml(const std::filesystem::path& project, const std::string& version, const SceneDraft& scene,
                           const std::vector<TechniqueDraft>& techniques);

}  // namespace tamarin::import
