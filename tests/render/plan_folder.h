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

}  // namespace tamarin::testing
