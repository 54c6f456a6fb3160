#include "app/session.h"

#include <algorithm>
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

std::unique_ptr<Session> open_session(const SessionOptions& options) {
    auto session = std::make_unique<Session>();
    session->plugins = make_registry(options.plugin_dirs);
    auto workspace = load_workspace(options.workspace);
    if (!workspace) {
        print_diagnostic(workspace.error());
        return nullptr;
    }
    if (!options.techniques.empty())
        std::erase_if(workspace->techniques, [&](const TechniqueDesc& t) {
            return std::find(options.techniques.begin(), options.techniques.end(), t.name) == options.techniques.end();
        });
    const ReplayDesc replay = workspace->replay;
    auto plan = plan_workspace(std::move(*workspace), *session->plugins,
                               ShaderLibrary::default_library(), options.technique,
                               options.keep_going ? &session->failed : nullptr);
    for (const auto& f : session->failed) print_diagnostic(f.error);
    if (!plan) {
        if (session->failed.empty()) print_diagnostic(plan.error());  // else it is the first of those
        return options.keep_going && !session->failed.empty() ? std::move(session) : nullptr;
    }

    GlContextRequest request;
    request.profile = plan->needs_compatibility() ? GlProfile::compatibility : GlProfile::core;
    request.device_index = options.device_index;
    const int width = options.width > 0 ? options.width : replay.width;
    const int height = options.height > 0 ? options.height : replay.height;
    auto backend = options.window
                       ? create_window_backend(request, width, height, "Tamarin — " + plan->workspace.name)
                       : create_headless_backend(request);
    if (!backend) {
        print_diagnostic(backend.error());
        return nullptr;
    }
    session->backend = std::move(*backend);
    session->backend->make_current();

    Diagnostics report;
    session->renderer = WorkspaceRenderer::create(std::move(*plan), width, height, frame_precision(replay),
                                                  report, options.keep_going ? &session->failed : nullptr);
    print_diagnostics(report);
    if (!session->renderer && !(options.keep_going && !session->failed.empty())) return nullptr;
    return session;
}

}  // namespace tamarin
