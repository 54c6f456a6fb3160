#include "render/workspace_renderer.h"

#include <algorithm>
#include <optional>

#include "scene/mesh.h"

namespace tamarin {

bool WorkspacePlan::needs_compatibility() const {
    for (const auto& t : techniques)
        if (t.needs_compatibility()) return true;
    return false;
}

Expected<WorkspacePlan> plan_workspace(Workspace workspace, PluginRegistry& plugins,
                                       const ShaderLibrary& library, const std::string& only,
                                       std::vector<TechniqueFailure>* failed) {
    WorkspacePlan plan;
    std::optional<Diagnostic> first_error;
    for (const auto& entry : workspace.techniques) {
        if (!only.empty() && entry.name != only) continue;
        auto technique = plan_technique(entry, plugins, library);
        if (!technique) {
            if (!failed) return technique.error();
            if (!first_error) first_error = technique.error();
            failed->push_back({entry.name, technique.error()});
            continue;
        }
        plan.techniques.push_back(std::move(*technique));
    }
    if (first_error && plan.techniques.empty()) return *first_error;
    if (!only.empty() && plan.techniques.empty()) {
        std::vector<std::string> names;
        std::string list;
        for (const auto& t : workspace.techniques) {
            names.push_back(t.name);
            list += (list.empty() ? "" : ", ") + t.name;
        }
        const std::string suggestion = nearest_word(only, names);
        return Diagnostic::error(workspace.manifest.string(), 0, 0,
                                 "no technique named '" + only + "'" +
                                     (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?") +
                                     " (techniques: " + list + ")");
    }
    plan.workspace = std::move(workspace);
    return plan;
}

std::unique_ptr<WorkspaceRenderer> WorkspaceRenderer::create(WorkspacePlan plan, int width,
                                                             int height, FramePrecision precision,
                                                             Diagnostics& report,
                                                             std::vector<TechniqueFailure>* failed) {
    std::unique_ptr<WorkspaceRenderer> renderer(new WorkspaceRenderer());
    renderer->m_workspace = std::move(plan.workspace);
    renderer->m_mesh = std::make_unique<GpuMesh>(build_mesh(renderer->m_workspace.scene.mesh));
    renderer->m_fullscreen = std::make_unique<GpuMesh>(fullscreen_triangle());
    renderer->m_target = std::make_unique<FrameTarget>(width, height, precision);
    renderer->m_width = width;
    renderer->m_height = height;
    bool ok = true;
    for (auto& technique : plan.techniques) {
        const std::string name = technique.entry.name;
        const std::size_t reported = report.items().size();
        auto t = TechniqueRenderer::create(
            std::move(technique), renderer->m_workspace,
            SharedResources{*renderer->m_mesh, *renderer->m_fullscreen, renderer->m_textures, width, height},
            report);
        if (t) {
            renderer->m_techniques.push_back(std::move(t));
            continue;
        }
        ok = false;
        if (!failed) continue;
        const auto& items = report.items();
        const auto first_error = std::find_if(items.begin() + static_cast<std::ptrdiff_t>(reported), items.end(),
                                              [](const Diagnostic& d) { return d.severity == Severity::error; });
        failed->push_back({name, first_error != items.end()
                                     ? *first_error
                                     : Diagnostic::error("", 0, 0, "technique '" + name + "' did not build")});
    }
    if (failed ? renderer->m_techniques.empty() : !ok) return nullptr;
    return renderer;
}

bool WorkspaceRenderer::replace_technique(std::size_t i, TechniquePlan plan, Diagnostics& report) {
    auto t = TechniqueRenderer::create(
        std::move(plan), m_workspace, SharedResources{*m_mesh, *m_fullscreen, m_textures, m_width, m_height},
        report);
    if (!t) return false;
    m_techniques[i] = std::move(t);
    return true;
}

Expected<Image> WorkspaceRenderer::render_image(std::size_t i, const FrameInfo& frame) {
    if (auto status = m_techniques[i]->render(frame, *m_target); !status) return status.error();
    return m_target->read();
}

}  // namespace tamarin
