// A workspace folder built twice: by GL, for the frames under test, and by the double-precision
// reference renderer, for what its first technique should look like. For the hard-case tests
// that measure techniques against the reference.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "bench/reference_renderer.h"
#include "render/workspace_renderer.h"
#include "manifest/load_workspace.h"

namespace tamarin::testing {

struct ReferenceScene {
    std::unique_ptr<WorkspaceRenderer> renderer;  // null when anything failed (test failures say why)
    ReferenceFrame reference;                     // of technique 0, clamped like an 8-bit frame
};

// Loads `folder`'s workspace.toml with the shipped plugins and shader library, and builds both
// at size × size.
inline ReferenceScene build_reference_scene(const std::filesystem::path& folder, int size) {
    ReferenceScene scene;
    auto workspace = load_workspace(folder);
    EXPECT_TRUE(workspace.ok()) << format_diagnostic(workspace.error());
    if (!workspace) return scene;
    PluginRegistry plugins({std::filesystem::path(TAMARIN_PLUGIN_DIR)}, nullptr);
    auto plan = plan_workspace(*workspace, plugins, ShaderLibrary::default_library(), "");
    EXPECT_TRUE(plan.ok()) << format_diagnostic(plan.error());
    if (!plan) return scene;
    // The 8-bit frame clamps, so the reference does too.
    auto reference = render_reference(plan->techniques[0], *workspace, size, size, 0.0, true);
    EXPECT_TRUE(reference.ok()) << format_diagnostic(reference.error());
    if (!reference) return scene;
    Diagnostics report;
    scene.renderer = WorkspaceRenderer::create(std::move(*plan), size, size, FramePrecision::srgb8, report);
    for (const auto& d : report) EXPECT_NE(d.severity, Severity::error) << format_diagnostic(d);
    scene.reference = std::move(*reference);
    return scene;
}

}  // namespace tamarin::testing
