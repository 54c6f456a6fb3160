#include "app/session.h"

#include <cstdio>

namespace tamarin {

namespace {
bool g_verbose = false;
}

void set_verbose(bool verbose) { g_verbose = verbose; }
bool verbose() { return g_verbose; }

void print_diagnostic(const Diagnostic& d) {
    if (d.severity == Severity::note && !g_verbose) return;
    // Like gcc's "cc1: error: …", a problem with no file is attributed to the program.
    std::fprintf(stderr, "%s%s\n", d.file.empty() ? "tamarin: " : "", format_diagnostic(d).c_str());
}

void print_diagnostics(const Diagnostics& diagnostics) {
    for (const auto& d : diagnostics) print_diagnostic(d);
}

std::unique_ptr<PluginRegistry> make_registry(const std::vector<std::filesystem::path>& plugin_dirs) {
    std::vector<std::filesystem::path> path = plugin_dirs;
    for (auto& dir : PluginRegistry::default_search_path()) path.push_back(dir);
    return std::make_unique<PluginRegistry>(std::move(path), [](const Diagnostic& d) {
        print_diagnostic(d);
    });
}

FramePrecision frame_precision(const ReplayDesc& replay) {
    return replay.format == ImageFormat::exr ? FramePrecision::float32 : FramePrecision::srgb8;
}

namespace {

std::unique_ptr<WorkspaceRenderer> build(Session& session, const SessionOptions& options,
                                         std::optional<WorkspacePlan>* plan_out) {
    auto workspace = load_workspace(options.workspace);
    if (!workspace) {
        print_diagnostic(workspace.error());
        return nullptr;
    }
    const ReplayDesc replay = workspace->replay;
    auto plan = plan_workspace(std::move(*workspace), *session.plugins,
                               ShaderLibrary::default_library(), options.technique);
    if (!plan) {
        print_diagnostic(plan.error());
        return nullptr;
    }
    if (plan_out) {
        *plan_out = std::move(*plan);
        return nullptr;
    }
    Diagnostics report;
    auto renderer = WorkspaceRenderer::create(
        std::move(*plan), options.width > 0 ? options.width : replay.width,
        options.height > 0 ? options.height : replay.height,
        frame_precision(replay), report);
    print_diagnostics(report);
    return renderer;
}

}  // namespace

std::unique_ptr<Session> open_session(const SessionOptions& options) {
    auto session = std::make_unique<Session>();
    session->plugins = make_registry(options.plugin_dirs);
    std::optional<WorkspacePlan> plan;
    build(*session, options, &plan);
    if (!plan) return nullptr;

    GlContextRequest request;
    request.profile = plan->needs_compatibility() ? GlProfile::compatibility : GlProfile::core;
    const ReplayDesc& replay = plan->workspace.replay;
    auto backend = options.window
                       ? create_window_backend(request, options.width > 0 ? options.width : replay.width,
                                               options.height > 0 ? options.height : replay.height,
                                               "Tamarin — " + plan->workspace.name)
                       : create_headless_backend(request);
    if (!backend) {
        print_diagnostic(backend.error());
        return nullptr;
    }
    session->backend = std::move(*backend);
    session->backend->make_current();

    Diagnostics report;
    session->renderer = WorkspaceRenderer::create(
        std::move(*plan), options.width > 0 ? options.width : replay.width,
        options.height > 0 ? options.height : replay.height,
        frame_precision(replay), report);
    print_diagnostics(report);
    if (!session->renderer) return nullptr;
    return session;
}

std::unique_ptr<WorkspaceRenderer> rebuild_renderer(Session& session, const SessionOptions& options) {
    // A fresh registry so rebuilt plugins are loaded anew; the old one stays alive in the
    // session until the new renderer is known to work.
    auto plugins = make_registry(options.plugin_dirs);
    std::swap(plugins, session.plugins);
    auto renderer = build(session, options, nullptr);
    if (!renderer) std::swap(plugins, session.plugins);
    return renderer;
}

}  // namespace tamarin
