// The conformance tests' fixture (issue 25): a workspace written as a user would (shaders and
// workspace.toml in a folder), planned and rendered by Tamarin in a context of either profile, to
// be compared with a plain GL program drawing the same thing in the same context (plain_gl.h).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "headless_gl.h"
#include "temp_folder.h"
#include "manifest/load_workspace.h"
#include "platform/gl_backend.h"
#include "render/workspace_renderer.h"

namespace tamarin::testing {

inline constexpr int k_size = 32;
inline constexpr float k_clear[4] = {0.0f, 0.0f, 0.0f, 1.0f};

template <GlProfile Profile>
class Conformance : public HeadlessGlOf<Profile> {
protected:
    // Writes the files and plans the workspace; nullopt (and m_report says why) when it does not load or plan.
    std::optional<WorkspacePlan> plan(const std::string& manifest,
                                      const std::vector<std::pair<std::string, std::string>>& files) {
        for (const auto& [name, text] : files) m_folder.write(name, text);
        m_folder.write("workspace.toml", manifest);
        m_report = Diagnostics{};
        auto workspace = load_workspace(m_folder.path());
        if (!workspace) {
            m_report.add(workspace.error());
            return std::nullopt;
        }
        PluginRegistry plugins({}, nullptr);
        auto planned = plan_workspace(std::move(*workspace), plugins, ShaderLibrary::default_library(), "");
        if (!planned) {
            m_report.add(planned.error());
            return std::nullopt;
        }
        return std::move(*planned);
    }
    // The renderer of k_size² frames; null (and m_report says why) when it cannot be made.
    std::unique_ptr<WorkspaceRenderer> build(const std::string& manifest,
                                             const std::vector<std::pair<std::string, std::string>>& files) {
        auto planned = plan(manifest, files);
        if (!planned) return nullptr;
        return WorkspaceRenderer::create(std::move(*planned), k_size, k_size, FramePrecision::srgb8, m_report);
    }
    // Technique `technique`'s frame, RGB bytes top row first; empty (and m_report says why) on failure.
    Image render(const std::string& manifest, const std::vector<std::pair<std::string, std::string>>& files,
                 std::size_t technique = 0) {
        auto renderer = build(manifest, files);
        if (!renderer) return {};
        auto image = renderer->render_image(technique, {0, 0.0, 0.0});
        if (!image) {
            m_report.add(image.error());
            return {};
        }
        return *image;
    }
    std::string report() const {
        std::string text;
        for (const auto& d : m_report) text += format_diagnostic(d) + "\n";
        return text;
    }
    bool reported(Severity severity, const std::string& part) const {
        for (const auto& d : m_report)
            if (d.severity == severity && format_diagnostic(d).find(part) != std::string::npos) return true;
        return false;
    }
    static std::array<int, 3> pixel(const Image& image, int x, int y) {
        const std::size_t p = (static_cast<std::size_t>(y) * image.width + x) * image.channels;
        return {image.pixels[p], image.pixels[p + 1], image.pixels[p + 2]};
    }
    static std::size_t differing_bytes(const Image& a, const Image& b) {
        if (a.pixels.size() != b.pixels.size()) return std::max(a.pixels.size(), b.pixels.size());
        std::size_t n = 0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
        return n;
    }

    TempFolder m_folder{"tamarin_conformance_"};
    Diagnostics m_report;
};

using CoreProfile = Conformance<GlProfile::core>;
using CompatibilityProfile = Conformance<GlProfile::compatibility>;

// One pass over the frame, legacy colour, no depth or culling (what PlainGl sets).
inline std::string pass_manifest(const std::string& mesh, const std::string& technique_keys,
                          const char* vertex = "p.vert", const char* fragment = "p.frag") {
    return "[scene]\nclear_color = [0, 0, 0, 1]\n" + mesh + "\n[[technique]]\nname = \"t\"\ncolor = \"legacy\"\n" +
           technique_keys + "[[technique.pass]]\nvertex = \"" + vertex + "\"\nfragment = \"" + fragment +
           "\"\ncull = \"none\"\ndepth = \"off\"\n[replay]\nsize = [32, 32]\n";
}

inline constexpr const char* k_fullscreen = "[scene.mesh]\nkind = \"fullscreen\"\n";


// A quad over the frame from a_position, with v_uv from 0 to 1 across it.
inline const char* k_array_vert = R"(#version 330 core
in vec2 a_position;
out vec2 v_uv;
void main() { v_uv = a_position * 0.5 + 0.5; gl_Position = vec4(a_position, 0.0, 1.0); }
)";
inline constexpr const char* k_clip_quad = "[scene.mesh]\nkind = \"fullscreen_quad\"\n";


}  // namespace tamarin::testing
