// Plugins reload under `tamarin watch`: a rebuilt library is loaded (from a private copy), the
// values the workspace set survive it, a broken build is refused with the reason while the old
// one keeps rendering, and a plugin that appears makes a workspace that needed it build.
#include "watch_fixture.h"

#include <cstdio>

namespace tamarin::testing {
namespace {

const fs::path k_variants{TAMARIN_VARIANT_DIR};

class WatchPlugin : public WatchTest {
protected:
    // plugins/swap.so becomes `bytes`: rewritten in place (cp), or written beside and renamed
    // over (what linkers and install do).
    void install_bytes(const std::string& bytes, bool rename_over) {
        const fs::path target = m_dir / "plugins/swap.so";
        if (!rename_over) {
            write("plugins/swap.so", bytes);
            return;
        }
        write("plugins/.swap.so.tmp-install", bytes);
        ASSERT_EQ(std::rename((m_dir / "plugins/.swap.so.tmp-install").c_str(), target.c_str()), 0);
    }
    void install(const std::string& variant, bool rename_over = false) {
        const std::string bytes = read_bytes(k_variants / ("swap_" + variant + ".so"));
        ASSERT_GT(bytes.size(), 1000u) << "missing test plugin variant " << variant;
        install_bytes(bytes, rename_over);
    }
    void swap_workspace(const std::string& uniforms = "") {
        workspace(technique("s", "swap.frag", "swap", uniforms));
    }
};

constexpr const char* k_swap_shader =
    "#version 450 core\nuniform vec4 u_color;\nuniform float u_green;\nout vec4 c;\n"
    "void main() { c = vec4(u_color.r, u_green, u_color.b, 1.0); }\n";

TEST_F(WatchPlugin, ARebuiltPluginReloadsAndKeepsTheWorkspaceValues) {
    swap_workspace("[technique.uniforms]\nu_green = 1.0\n");
    write("ws/swap.frag", k_swap_shader);
    ASSERT_NO_FATAL_FAILURE(install("red"));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("s", k_yellow));  // red from the plugin, green from the workspace

    ASSERT_NO_FATAL_FAILURE(install("blue"));
    ASSERT_TRUE(shows("s", k_cyan));
    EXPECT_TRUE(said("note: reloaded plugin 'swap'"));

    ASSERT_NO_FATAL_FAILURE(install("red", true));
    EXPECT_TRUE(shows("s", k_yellow));
}

TEST_F(WatchPlugin, ABrokenRebuildRollsBackAndTheOldPluginKeepsRendering) {
    swap_workspace();
    write("ws/swap.frag", k_swap_shader);
    ASSERT_NO_FATAL_FAILURE(install("red"));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("s", k_red));
    const std::string before = read_bytes(image("s"));

    // Half a library: caught while being written, refused until the rest arrives.
    const std::string blue = read_bytes(k_variants / "swap_blue.so");
    ASSERT_NO_FATAL_FAILURE(install_bytes(blue.substr(0, blue.size() / 2), false));
    ASSERT_TRUE(said("plugin 'swap' is not a complete library"));
    EXPECT_EQ(read_bytes(image("s")), before);

    // A complete library the host must refuse: the reason is printed, the old one stays.
    ASSERT_NO_FATAL_FAILURE(install("wrong_abi"));
    ASSERT_TRUE(said("plugin ABI version 99 does not match host ABI version 1"));
    EXPECT_TRUE(said("keeping the loaded version"));
    EXPECT_EQ(read_bytes(image("s")), before);
    // The message names the library the user built, not the private copy.
    EXPECT_EQ(output().find("tamarin-shadow-"), std::string::npos) << output();

    // The old plugin still serves rebuilds: u_color is still its red.
    write("ws/swap.frag", "#version 450 core\nuniform vec4 u_color;\nout vec4 c;\n"
                          "void main() { c = vec4(u_color.r, 1.0, u_color.b, 1.0); }\n");
    ASSERT_TRUE(shows("s", k_yellow));

    ASSERT_NO_FATAL_FAILURE(install("blue"));
    EXPECT_TRUE(shows("s", k_cyan));
}

TEST_F(WatchPlugin, APluginThatAppearsMakesTheWorkspaceBuild) {
    swap_workspace();
    write("ws/swap.frag", k_swap_shader);
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(said("plugin 'swap' not found"));
    EXPECT_FALSE(fs::exists(image("s")));
    ASSERT_NO_FATAL_FAILURE(install("blue", true));
    EXPECT_TRUE(shows("s", k_blue));
}

}  // namespace
}  // namespace tamarin::testing
