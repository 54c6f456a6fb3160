// tamarin run: the workspace in a window. It draws only when something changed (a key, a
// damaged window, or a program that reads time), and otherwise blocks in the event wait.
#include <chrono>
#include <cstdio>

#include "app/commands.h"

namespace tamarin {

namespace fs = std::filesystem;

int run_command(const RunOptions& options) {
    SessionOptions session_options = options.session;
    session_options.window = true;
    auto session = open_session(session_options);
    if (!session) return k_exit_error;
    GlBackend& window = *session->backend;

    std::size_t current = 0;
    bool dirty = true;
    bool screenshot = false;
    bool reload = false;
    bool quit = false;
    window.set_callbacks({[&](Key key) {
                              const std::size_t n = session->renderer->technique_count();
                              if (key == Key::escape) quit = true;
                              if (key == Key::right || key == Key::space) current = (current + 1) % n;
                              if (key == Key::left) current = (current + n - 1) % n;
                              if (key == Key::s) screenshot = true;
                              if (key == Key::r) reload = true;
                              dirty = true;
                          },
                          [&] { dirty = true; }});

    const auto start = std::chrono::steady_clock::now();
    double last_time = 0.0;
    std::uint32_t frame = 0;
    while (!window.should_close() && !quit) {
            if (reload) {
                reload = false;
                if (auto renderer = rebuild_renderer(*session, session_options)) {
                    session->renderer = std::move(renderer);
                    current = std::min(current, session->renderer->technique_count() - 1);
                    std::fprintf(stderr, "reloaded %s\n", session->renderer->workspace().name.c_str());
                }
            }
            WorkspaceRenderer& renderer = *session->renderer;
            TechniqueRenderer& technique = renderer.technique(current);
            if (dirty || technique.is_time_dependent()) {
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                auto status = technique.render({frame++, now, now - last_time}, renderer.target());
                last_time = now;
                window.set_title("Tamarin — " + renderer.workspace().name + " — " + technique.name() +
                                 (status ? "" : " — error"));
                if (!status) print_diagnostic(status.error());
                int w = 0, h = 0;
                window.framebuffer_size(w, h);
                glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
                glDisable(GL_FRAMEBUFFER_SRGB);  // the target already holds encoded values
                glClearColor(0, 0, 0, 1);
                glClear(GL_COLOR_BUFFER_BIT);
                renderer.target().blit_to_default(w, h);
                window.present();
                if (screenshot) {
                    screenshot = false;
                    const fs::path dir = options.screenshot_dir.empty()
                                             ? fs::path("out") / renderer.workspace().name
                                             : options.screenshot_dir;
                    const fs::path file = dir / (technique.name() + "_screenshot.png");
                    if (auto saved = save_image(renderer.target().read(), file); saved)
                        std::printf("%s\n", file.string().c_str());
                    else
                        print_diagnostic(saved.error());
                }
                dirty = false;
            }
            window.wait_events(technique.is_time_dependent() ? 0.0 : -1.0);
    }
    return k_exit_ok;
}

}  // namespace tamarin
