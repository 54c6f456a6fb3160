// The names editors leave beside a file are ignored; names that could be real files are not.
#include <gtest/gtest.h>

#include "reload/editor_noise.h"

namespace tamarin {
namespace {

TEST(ReloadEditorNoise, KnownTemporariesAreNoise) {
    for (const char* name : {"shader.frag~", ".shader.frag.swp", ".shader.frag.swo", ".shader.frag.swn",
                             ".shader.frag.swx", "shader.frag.swpx", "4913", "5036", "6143",
                             ".#shader.frag", "#shader.frag#", "shader.frag.kate-swp",
                             "shader.frag.tmp", ".frame.png.tmp-1234-7.png", ".goutputstream-X1B2C3",
                             "shader.frag___jb_tmp___", "shader.frag___jb_old___"})
        EXPECT_TRUE(is_editor_noise(name)) << name;
}

TEST(ReloadEditorNoise, RealNamesAreNotNoise) {
    for (const char* name : {"shader.frag", "basic.vert", "workspace.toml", "4914", "49130", "123",
                             "template.tmpl", "swp.glsl", "#include.glsl", "tmp", "a.tmpfile",
                             "~shader.frag", ".hidden.glsl", "wood.png", "basic_texture.so", ""})
        EXPECT_FALSE(is_editor_noise(name)) << name;
}

TEST(ReloadEditorNoise, VersionControlFoldersAreSkipped) {
    EXPECT_TRUE(is_skipped_folder(".git"));
    EXPECT_TRUE(is_skipped_folder(".hg"));
    EXPECT_TRUE(is_skipped_folder(".svn"));
    EXPECT_FALSE(is_skipped_folder("shaders"));
    EXPECT_FALSE(is_skipped_folder(".github"));
}

}  // namespace
}  // namespace tamarin
