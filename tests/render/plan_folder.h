// A workspace folder planned with no plugins, for the tests whose techniques are all data
// ([[technique.pass]]): test failures say what did not load or plan, and nullopt follows.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "render/workspace_renderer.h"
#include "manifest/load_workspace.h"

namespace tamarin::testing {

inline std::optional<WorkspacePlan> plan_folder_without_plugins(const std::filesystem::path& folder) {
    auto workspace = load_workspace(folder);
    EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
    if (!workspace) return std::nullopt;
    PluginRegistry plugins({}, nullptr);
    auto plan = plan_workspace(std::move(*workspace), plugins, ShaderLibrary::default_library(), "");
    EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format_diagnostic(plan.error()));
    if (!plan) return std::nullopt;
    return std::move(*plan);
}

// Loads, plans (no plugins) and builds `folder` into a renderer of size × size: the first
// error, or warning too when `severity` is warning, of any step as its formatted line, else the
// renderer.
struct BuiltFolder {
    std::unique_ptr<WorkspaceRenderer> renderer;
    std::string first_problem;  // "" when it built with nothing of `severity` or worse said
};
inline BuiltFolder build_folder(const std::filesystem::path& folder, int size, FramePrecision precision,
                                Severity severity = Severity::error) {
    auto workspace = load_workspace(folder);
    if (!workspace) return {nullptr, format_diagnostic(workspace.error())};
    PluginRegistry plugins({}, nullptr);
    auto plan = plan_workspace(std::move(*workspace), plugins, ShaderLibrary::default_library(), "");
    if (!plan) return {nullptr, format_diagnostic(plan.error())};
    Diagnostics report;
    auto renderer = WorkspaceRenderer::create(std::move(*plan), size, size, precision, report);
    for (const auto& d : report)
        if (d.severity == Severity::error || d.severity == severity) return {nullptr, format_diagnostic(d)};
    if (!renderer) return {nullptr, "no renderer"};
    return {std::move(renderer), ""};
}

}  // namespace tamarin::testing
