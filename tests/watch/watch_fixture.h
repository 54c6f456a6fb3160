// A scratch workspace of solid-colour techniques and a `tamarin watch` running on it.
#pragma once

#include "watch_process.h"

namespace tamarin::testing {

inline const fs::path k_tamarin{TAMARIN_EXECUTABLE};

constexpr Rgb k_red{255, 0, 0}, k_green{0, 255, 0}, k_blue{0, 0, 255};
constexpr Rgb k_yellow{255, 255, 0}, k_cyan{0, 255, 255};

// Fragment shaders of the same length whatever the colour, so an in-place rewrite that does not
// truncate leaves no stale bytes. `rgb` is e.g. "1.0, 0.0, 0.0".
inline std::string colour_shader(const std::string& rgb, const std::string& comment = "none") {
    return "#version 450 core\nout vec4 c;\n// " + comment + "\nvoid main() {\n    c = vec4(" + rgb +
           ", 1.0);\n}\n";
}
inline const std::string k_red_rgb = "1.0, 0.0, 0.0", k_green_rgb = "0.0, 1.0, 0.0", k_blue_rgb = "0.0, 0.0, 1.0";

class WatchTest : public ScratchTest {
protected:
    void TearDown() override {
        if (m_watch) {
            const int code = m_watch->finish(SIGTERM);
            EXPECT_EQ(code, 0) << "tamarin watch did not stop cleanly on SIGTERM:\n" << m_watch->output();
        }
        ScratchTest::TearDown();
    }

    // ws/workspace.toml: a tiny full-screen scene and `techniques`; ws/fullscreen.vert.
    void workspace(const std::string& techniques) {
        write("ws/workspace.toml", "[scene.mesh]\nkind = \"plane\"\n[replay]\nsize = [16, 16]\n" + techniques);
        write("ws/fullscreen.vert",
              "#version 450 core\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }\n");
    }
    static std::string technique(const std::string& name, const std::string& fragment,
                                 const std::string& plugin = "solid", const std::string& more = "") {
        return "[[technique]]\nplugin = \"" + plugin + "\"\nname = \"" + name +
               "\"\nvertex = \"fullscreen.vert\"\nfragment = \"" + fragment + "\"\n" + more;
    }

    // Starts `tamarin watch` and waits until it watches (the first images are written then).
    void start(const std::vector<std::string>& extra = {}) {
        fs::create_directories(m_dir / "plugins");
        std::vector<std::string> args{"watch", (m_dir / "ws").string(), "--out", (m_dir / "out").string(),
                                      "--plugin-path", TAMARIN_WATCH_PLUGIN_DIR, "--plugin-path",
                                      (m_dir / "plugins").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        m_watch = std::make_unique<ChildProcess>(k_tamarin, args, m_dir / "watch.log");
        ASSERT_TRUE(m_watch->started());
        ASSERT_TRUE(m_watch->wait_for_output("tamarin: watching")) << m_watch->output();
    }

    fs::path image(const std::string& technique) const { return m_dir / "out" / technique / "frame_0000.png"; }
    fs::path ws(const std::string& name) const { return m_dir / "ws" / name; }
    std::string output() const { return m_watch ? m_watch->output() : std::string(); }
    // How many times watch said it wrote technique's image.
    std::size_t written(const std::string& technique) const {
        return count_of(output(), image(technique).string() + "\n");
    }

    // Waits until the technique's image has colour `expected`.
    ::testing::AssertionResult shows(const std::string& technique, const Rgb& expected) {
        if (eventually([&] { return centre_colour(image(technique)) == expected; }))
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << image(technique) << " is "
                                             << describe(centre_colour(image(technique))) << ", expected "
                                             << describe(expected) << "; output:\n"
                                             << output();
    }
    ::testing::AssertionResult said(const std::string& text, std::size_t times = 1) {
        if (m_watch && m_watch->wait_for_output(text, times)) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "expected «" << text << "» in:\n" << output();
    }

    std::unique_ptr<ChildProcess> m_watch;
};

}  // namespace tamarin::testing
