#include "platform/gl_backend.h"

namespace tamarin::platform {

namespace {

using CreateFn = Expected<std::unique_ptr<GlBackend>> (*)(const GlContextRequest&, int, int, const std::string&);

const struct {
    BackendKind kind;
    CreateFn create;
} k_backends[] = {
    {BackendKind::headless,
     [](const GlContextRequest& request, int, int, const std::string&) { return create_headless_backend(request); }},
    {BackendKind::window, create_window_backend},
};

}  // namespace

Expected<std::unique_ptr<GlBackend>> create_backend(BackendKind kind, const GlContextRequest& request, int width,
                                                    int height, const std::string& title) {
    for (const auto& backend : k_backends)
        if (backend.kind == kind) return backend.create(request, width, height, title);
    return Diagnostic::error("no GL backend of the kind asked for");
}

}  // namespace tamarin::platform
