// The SDK's commands as a user runs them, without a GL context: `plugins --verbose` and
// `describe` say what a technique takes, a plugin found twice is reported with both paths, and
// `new-plugin` refuses what it cannot write well.
#include <gtest/gtest.h>

#include "run_tamarin.h"

#include <fstream>

namespace tamarin::testing {
namespace {

using SdkCli = ScratchFolder;

TEST_F(SdkCli, DescribeListsPathPassesUniformsTexturesAndReference) {
    const RunResult r = run_tamarin("describe basic_texture");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("path: " TAMARIN_PLUGIN_DIR "/basic_texture.so"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("reference shading: yes"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("main           basic_texture/basic_texture.vert + basic_texture/basic_texture.frag"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("u_model_view_projection  mat4   semantic model_view_projection"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("u_texcoord_scale         vec2   default (1, 1)  range [-1024, 1024]"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("u_texcoord_offset        vec2   default (0, 0)  period 1"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("tex                      2D   default checker, trilinear, repeat"), std::string::npos)
        << r.output;
}

TEST_F(SdkCli, VerboseListingSaysWhichTechniquesAreNotScored) {
    const RunResult r = run_tamarin("plugins --verbose");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::size_t dynamic = r.output.find("dynamic_cube_map");
    ASSERT_NE(dynamic, std::string::npos) << r.output;
    EXPECT_NE(r.output.find("reference shading: no", dynamic), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("surroundings             cube 128×128 per face, rgba16f"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("cubeMap                  cube render target 'surroundings', trilinear, seamless clamp"), std::string::npos)
        << r.output;
}

TEST_F(SdkCli, APluginFoundTwiceIsListedWithBothPathsAndWhichIsUsed) {
    fs::copy_file(fs::path(TAMARIN_PLUGIN_DIR) / "basic_texture.so", m_dir / "basic_texture.so");
    const RunResult r = run_tamarin("plugins --plugin-path " + quoted(m_dir));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("found 2 times on the plugin path; the first is used"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("used:     " + (m_dir / "basic_texture.so").string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("shadowed: " TAMARIN_PLUGIN_DIR "/basic_texture.so"), std::string::npos) << r.output;
}

TEST_F(SdkCli, DescribeOfAnUnknownPluginListsWhatThereIs) {
    const RunResult r = run_tamarin("describe basic_textur");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("plugin 'basic_textur' not found"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("available: basic_texture"), std::string::npos) << r.output;
}

TEST_F(SdkCli, NewPluginRefusesBadNamesTakenNamesAndExistingFolders) {
    RunResult r = run_tamarin("new-plugin Rim " + quoted(m_dir / "a"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("expected a plugin name [a-z][a-z0-9_]*"), std::string::npos) << r.output;
    r = run_tamarin("new-plugin basic_texture " + quoted(m_dir / "b"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("a plugin named 'basic_texture' is already on the plugin path"), std::string::npos)
        << r.output;
    fs::create_directories(m_dir / "c");
    r = run_tamarin("new-plugin rim " + quoted(m_dir / "c"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("the folder exists; nothing was written"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(m_dir / "c"));
    EXPECT_FALSE(fs::exists(m_dir / "a") || fs::exists(m_dir / "b"));
    // A parent that is a file is said to be one, not "does not exist".
    std::ofstream(m_dir / "file") << "x";
    r = run_tamarin("new-plugin rim " + quoted(m_dir / "file/rim"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("cannot create the folder in '" + (m_dir / "file").string() + "': it is not a folder"),
              std::string::npos) << r.output;
    r = run_tamarin("new-plugin rim " + quoted(m_dir / "none/rim"));
    EXPECT_NE(r.output.find("': it does not exist"), std::string::npos) << r.output;
}

TEST_F(SdkCli, NewPluginWritesEveryFileOfTheFolder) {
    const RunResult r = run_tamarin("new-plugin rim " + quoted(m_dir / "rim"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* file : {"rim.c", "shaders/rim/rim.vert", "shaders/rim/rim.frag", "CMakeLists.txt",
                             "workspace/workspace.toml", "README.md"})
        EXPECT_TRUE(fs::is_regular_file(m_dir / "rim" / file)) << file;
    EXPECT_EQ(read_bytes(m_dir / "rim/rim.c").find("@NAME@"), std::string::npos);
    EXPECT_NE(read_bytes(m_dir / "rim/CMakeLists.txt").find("tamarin_add_plugin(rim SOURCES rim.c SHADERS shaders)"),
              std::string::npos);
    // Nothing but the folder: no staging folder left beside it.
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(m_dir)) ++entries;
    EXPECT_EQ(entries, 1);
}

}  // namespace
}  // namespace tamarin::testing
