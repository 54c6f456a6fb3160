// `tamarin watch` end to end: a user's editor saves files in the workspace while watch runs,
// and the images follow. Each editor save style is seen; bursts end in the last content; an
// include rebuilds exactly its dependants; a broken or deleted file never changes the image it
// had, and fixing it recovers.
#include "watch_fixture.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace tamarin::testing {
namespace {

// The ways editors save (see tests/reload for what the watcher sees of each).
enum class SaveStyle { in_place, truncate_write, temp_rename, backup_rename, delete_create };

bool write_fd(const fs::path& file, const std::string& bytes, int flags, bool truncate_after = false) {
    const int fd = ::open(file.c_str(), flags | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    bool ok = ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
    if (truncate_after) ok = ::ftruncate(fd, static_cast<off_t>(bytes.size())) == 0 && ok;
    return ::close(fd) == 0 && ok;
}

bool save(const fs::path& file, const std::string& bytes, SaveStyle style) {
    const fs::path temp = file.parent_path() / ("." + file.filename().string() + ".tmp-save");
    const fs::path backup = file.parent_path() / (file.filename().string() + "~");
    switch (style) {
    case SaveStyle::in_place:  // same inode, no O_TRUNC: overwritten from the start
        return write_fd(file, bytes, O_WRONLY, true);
    case SaveStyle::truncate_write:
        return write_fd(file, bytes, O_WRONLY | O_TRUNC);
    case SaveStyle::temp_rename:  // VS Code, vim backupcopy=no, JetBrains safe write, emacs
        return write_fd(temp, bytes, O_WRONLY | O_CREAT | O_TRUNC) && std::rename(temp.c_str(), file.c_str()) == 0;
    case SaveStyle::backup_rename:  // vim's writebackup: the old file moves aside, a new one is made
        return std::rename(file.c_str(), backup.c_str()) == 0 &&
               write_fd(file, bytes, O_WRONLY | O_CREAT | O_EXCL) && ::unlink(backup.c_str()) == 0;
    case SaveStyle::delete_create:
        return ::unlink(file.c_str()) == 0 && write_fd(file, bytes, O_WRONLY | O_CREAT | O_EXCL);
    }
    return false;
}

class WatchSaveStyle : public WatchTest, public ::testing::WithParamInterface<SaveStyle> {};

TEST_P(WatchSaveStyle, EverySaveRendersTheNewContent) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    ASSERT_TRUE(save(ws("a.frag"), colour_shader(k_green_rgb), GetParam()));
    EXPECT_TRUE(shows("a", k_green));
    // And again: the watch survives the style (a rename leaves no stale watch behind).
    ASSERT_TRUE(save(ws("a.frag"), colour_shader(k_blue_rgb), GetParam()));
    EXPECT_TRUE(shows("a", k_blue));
}

INSTANTIATE_TEST_SUITE_P(Styles, WatchSaveStyle,
                         ::testing::Values(SaveStyle::in_place, SaveStyle::truncate_write, SaveStyle::temp_rename,
                                           SaveStyle::backup_rename, SaveStyle::delete_create),
                         [](const ::testing::TestParamInfo<SaveStyle>& style) {
                             switch (style.param) {
                             case SaveStyle::in_place: return "in_place";
                             case SaveStyle::truncate_write: return "truncate_write";
                             case SaveStyle::temp_rename: return "temp_rename";
                             case SaveStyle::backup_rename: return "backup_rename";
                             case SaveStyle::delete_create: return "delete_create";
                             }
                             return "unknown";
                         });

using Watch = WatchTest;

TEST_F(Watch, ABurstOfSavesEndsInTheLastContent) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    constexpr int saves = 100;
    for (int i = 0; i < saves; ++i) {
        const std::string& rgb = i == saves - 1 ? k_green_rgb : i % 2 ? k_red_rgb : k_blue_rgb;
        ASSERT_TRUE(save(ws("a.frag"), colour_shader(rgb, "save " + std::to_string(i)), SaveStyle::truncate_write));
    }
    ASSERT_TRUE(shows("a", k_green));
    ASSERT_EQ(m_watch->finish(SIGTERM), 0) << output();
    // Coalesced: far fewer images than saves, and the one left is the last content.
    const std::size_t renders = written("a") - 1;
    std::printf("%d saves in a burst: %zu re-render(s)\n", saves, renders);
    EXPECT_GE(renders, 1u);
    EXPECT_LT(renders, static_cast<std::size_t>(saves)) << output();
    EXPECT_EQ(centre_colour(image("a")), k_green);
}

// A save is built at its first event, before its burst has settled (LiveWorkspace::update);
// what that build says is held until the burst is over, and dropped when the
// burst went on. With a settle window of 3 s, the second step below lands inside it.
TEST_F(Watch, ABrokenSaveFixedWithinTheSettleWindowSaysNothing) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start({"--settle", "3000"}));
    ASSERT_TRUE(shows("a", k_red));
    write("ws/a.frag", "#version 450 core\nout vec4 c;\nvoid main() {\n    c = nope;\n}\n");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    write("ws/a.frag", colour_shader(k_green_rgb));
    ASSERT_TRUE(shows("a", k_green));
    ASSERT_EQ(m_watch->finish(SIGTERM), 0) << output();
    EXPECT_EQ(output().find("error"), std::string::npos) << output();
    EXPECT_EQ(written("a"), 2u) << output();  // the first build, then the burst's end alone
}

TEST_F(Watch, AFileRenamedAsideAndWrittenAgainWithinTheSettleWindowIsNotCalledDeleted) {
    // vim's writebackup, slowed down: between the two steps the file is gone.
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start({"--settle", "3000"}));
    ASSERT_TRUE(shows("a", k_red));
    fs::rename(ws("a.frag"), ws("a.frag~"));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    write("ws/a.frag", colour_shader(k_green_rgb));
    fs::remove(ws("a.frag~"));
    ASSERT_TRUE(shows("a", k_green));
    ASSERT_EQ(m_watch->finish(SIGTERM), 0) << output();
    EXPECT_EQ(output().find("deleted"), std::string::npos) << output();
    EXPECT_EQ(written("a"), 2u) << output();
}

TEST_F(Watch, AnIncludeRebuildsExactlyItsDependants) {
    workspace(technique("a", "a.frag") + technique("b", "b.frag"));
    write("ws/a.frag", "#version 450 core\n#include \"common.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
    write("ws/common.glsl", "vec4 colour() {\n    return vec4(1.0, 0.0, 0.0, 1.0);\n}\n");
    write("ws/b.frag", colour_shader(k_blue_rgb));
    write("ws/notes.txt", "not read by any technique\n");
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    ASSERT_TRUE(shows("b", k_blue));

    write("ws/notes.txt", "still not read by any technique\n");
    write("ws/common.glsl", "vec4 colour() {\n    return vec4(0.0, 1.0, 0.0, 1.0);\n}\n");
    ASSERT_TRUE(shows("a", k_green));
    write("ws/b.frag", colour_shader(k_green_rgb));
    ASSERT_TRUE(shows("b", k_green));
    ASSERT_EQ(m_watch->finish(SIGTERM), 0) << output();
    // Each image: the first build, then one rebuild for the one change that reached it.
    EXPECT_EQ(written("a"), 2u) << output();
    EXPECT_EQ(written("b"), 2u) << output();
}

// What a technique reads is learnt again from each of its rebuilds (the engine keeps a file →
// techniques index): an #include that a save added is followed from then on.
TEST_F(Watch, AnIncludeThatASaveAddsIsFollowedFromThen) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    write("ws/extra.glsl", "vec4 colour() {\n    return vec4(0.0, 1.0, 0.0, 1.0);\n}\n");
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));

    write("ws/a.frag", "#version 450 core\n#include \"extra.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
    ASSERT_TRUE(shows("a", k_green));
    write("ws/extra.glsl", "vec4 colour() {\n    return vec4(0.0, 0.0, 1.0, 1.0);\n}\n");
    EXPECT_TRUE(shows("a", k_blue)) << output();
}

TEST_F(Watch, ABrokenShaderKeepsTheLastImageAndAFixRecovers) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    const std::string before = read_bytes(image("a"));

    write("ws/a.frag", "#version 450 core\nout vec4 c;\nvoid main() {\n    c = nope;\n}\n");
    // The column is the driver's (Mesa points just past the '=').
    ASSERT_TRUE(said("error: `nope' undeclared"));
    EXPECT_NE(output().find(ws("a.frag").string() + ":4:"), std::string::npos) << output();
    EXPECT_EQ(read_bytes(image("a")), before) << "a broken save changed the image";
    EXPECT_EQ(written("a"), 1u) << output();

    write("ws/a.frag", colour_shader(k_green_rgb));
    EXPECT_TRUE(shows("a", k_green));
}

// A pass's geometry shader is a dependency like its vertex and fragment shaders: a save
// rebuilds the technique, and an error points into the geometry shader's own file.
TEST_F(Watch, AGeometryShaderIsWatchedAndItsErrorsPointIntoIt) {
    const auto geometry = [](const std::string& rgb, const std::string& extra = "") {
        return "#version 450 core\nlayout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n"
               "out vec3 g_colour;\nvoid main() {\n    for (int i = 0; i < 3; ++i) {\n"
               "        gl_Position = gl_in[i].gl_Position;\n        g_colour = vec3(" + rgb + ")" + extra + ";\n"
               "        EmitVertex();\n    }\n}\n";
    };
    workspace("[[technique]]\nname = \"g\"\n[[technique.pass]]\nvertex = \"fullscreen.vert\"\n"
              "geometry_shader = \"g.geom\"\nfragment = \"g.frag\"\ngeometry = \"fullscreen\"\n");
    write("ws/g.frag", "#version 450 core\nin vec3 g_colour;\nout vec4 c;\nvoid main() { c = vec4(g_colour, 1.0); }\n");
    write("ws/g.geom", geometry(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("g", k_red));

    write("ws/g.geom", geometry(k_blue_rgb));
    ASSERT_TRUE(shows("g", k_blue));
    write("ws/g.geom", geometry(k_blue_rgb, " * missing"));
    ASSERT_TRUE(said(ws("g.geom").string() + ":8:"));
    EXPECT_NE(output().find("error: `missing' undeclared"), std::string::npos) << output();
    write("ws/g.geom", geometry(k_green_rgb));
    EXPECT_TRUE(shows("g", k_green));
}

TEST_F(Watch, AnErrorInsideAnIncludePointsIntoTheInclude) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", "#version 450 core\n#include \"lib/common.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
    write("ws/lib/common.glsl", "vec4 colour() {\n    return vec4(1.0, 0.0, 0.0, 1.0);\n}\n");
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    const std::string before = read_bytes(image("a"));

    write("ws/lib/common.glsl", "vec4 colour() {\n    return vec4(1.0, 0.0, 0.0, 1.0) * missing;\n}\n");
    ASSERT_TRUE(said(ws("lib/common.glsl").string() + ":2:"));
    EXPECT_NE(output().find("error: `missing' undeclared"), std::string::npos) << output();
    EXPECT_EQ(read_bytes(image("a")), before);

    write("ws/lib/common.glsl", "vec4 colour() {\n    return vec4(0.0, 0.0, 1.0, 1.0);\n}\n");
    EXPECT_TRUE(shows("a", k_blue));
}

TEST_F(Watch, AMissingIncludeThatAppearsInANewFolderIsPickedUp) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    const std::string before = read_bytes(image("a"));

    // The include does not exist yet: an error at the directive, and the image stays.
    write("ws/a.frag", "#version 450 core\n#include \"sub/common.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
    ASSERT_TRUE(said(ws("a.frag").string() + ":2:"));
    EXPECT_EQ(read_bytes(image("a")), before);
    // A new folder with the file in it: the failed technique is tried again.
    write("ws/sub/common.glsl", "vec4 colour() {\n    return vec4(0.0, 1.0, 0.0, 1.0);\n}\n");
    ASSERT_TRUE(shows("a", k_green));
    // And the new folder is watched from now on.
    write("ws/sub/common.glsl", "vec4 colour() {\n    return vec4(0.0, 0.0, 1.0, 1.0);\n}\n");
    EXPECT_TRUE(shows("a", k_blue));
}

TEST_F(Watch, ADeletedFileKeepsTheLastImageUntilItReturns) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", "#version 450 core\n#include \"common.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
    write("ws/common.glsl", "vec4 colour() {\n    return vec4(1.0, 0.0, 0.0, 1.0);\n}\n");
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    const std::string before = read_bytes(image("a"));

    fs::remove(ws("common.glsl"));
    ASSERT_TRUE(said(ws("common.glsl").string() + ": note: deleted; keeping the last good state until it returns"));
    EXPECT_EQ(read_bytes(image("a")), before);
    EXPECT_EQ(output().find("error"), std::string::npos) << "a deletion is not an error:\n" << output();
    write("ws/common.glsl", "vec4 colour() {\n    return vec4(0.0, 1.0, 0.0, 1.0);\n}\n");
    ASSERT_TRUE(shows("a", k_green));

    fs::remove(ws("a.frag"));
    ASSERT_TRUE(said(ws("a.frag").string() + ": note: deleted"));
    write("ws/a.frag", colour_shader(k_blue_rgb));
    EXPECT_TRUE(shows("a", k_blue));
}

TEST_F(Watch, ATextureFileIsReadAgainWhenItChanges) {
    workspace(technique("a", "a.frag", "solid", "[technique.textures]\ntex = \"colour.png\"\n"));
    write("ws/a.frag", "#version 450 core\nuniform sampler2D tex;\nout vec4 c;\nvoid main() { c = texture(tex, vec2(0.5)); }\n");
    const auto solid_image = [](std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        Image image = make_image(4, 4, 3, PixelType::u8, ColorEncoding::srgb);
        for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
            image.pixels[i] = r;
            image.pixels[i + 1] = g;
            image.pixels[i + 2] = b;
        }
        return image;
    };
    ASSERT_TRUE(save_image(solid_image(255, 0, 0), ws("colour.png")).ok());
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    // save_image writes a temporary and renames it over, like an image editor's safe save.
    ASSERT_TRUE(save_image(solid_image(0, 0, 255), ws("colour.png")).ok());
    EXPECT_TRUE(shows("a", k_blue));
}

TEST_F(Watch, AModelFileIsImportedAgainWhenItChanges) {
    // A full-screen triangle in clip space whose vertex colours are the picture: a new colour
    // in the file can only reach the image through a re-import.
    const auto triangle = [](const char* rgb) {
        return std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n") +
               "-1 -1 0 " + rgb + "\n3 -1 0 " + rgb + "\n-1 3 0 " + rgb + "\n3 0 1 2\n";
    };
    write("ws/workspace.toml", "[scene.mesh]\nfile = \"tri.ply\"\n[replay]\nsize = [16, 16]\n"
                               "[[technique]]\nplugin = \"basic_texture\"\nname = \"a\"\nvertex = \"colour.vert\"\n"
                               "fragment = \"a.frag\"\n");
    write("ws/colour.vert", "#version 450 core\nin vec3 a_position;\nin vec4 a_color;\nout vec4 v_color;\n"
                            "void main() { v_color = a_color; gl_Position = vec4(a_position, 1.0); }\n");
    write("ws/a.frag", "#version 450 core\nin vec4 v_color;\nout vec4 c;\nvoid main() { c = v_color; }\n");
    write("ws/tri.ply", triangle("255 0 0"));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    write("ws/tri.ply", triangle("0 0 255"));
    EXPECT_TRUE(shows("a", k_blue));
    // A broken model is an error naming it, and the last good picture stays.
    write("ws/tri.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
    EXPECT_TRUE(said("tri.ply: error: cannot import the model"));
    EXPECT_TRUE(shows("a", k_blue));
    write("ws/tri.ply", triangle("0 255 0"));
    EXPECT_TRUE(shows("a", k_green));
}

TEST_F(Watch, AVerticesFileIsReadAgainWhenItChanges) {
    // The same full-screen triangle written as data; its colour attribute is the picture.
    const auto triangle = [](const char* rgb) {
        return std::string("[attributes]\na_position = { type = \"vec3\", data = [[-1, -1, 0], [3, -1, 0], [-1, 3, 0]] }\n"
                           "a_color = { type = \"vec3\", data = [[") + rgb + "], [" + rgb + "], [" + rgb + "]] }\n";
    };
    write("ws/workspace.toml", "[scene.mesh]\nvertices = \"tri.toml\"\n[replay]\nsize = [16, 16]\n"
                               "[[technique]]\nname = \"a\"\n[[technique.pass]]\nvertex = \"colour.vert\"\n"
                               "fragment = \"a.frag\"\n");
    write("ws/colour.vert", "#version 450 core\nin vec3 a_position;\nin vec3 a_color;\nout vec4 v_color;\n"
                            "void main() { v_color = vec4(a_color, 1.0); gl_Position = vec4(a_position, 1.0); }\n");
    write("ws/a.frag", "#version 450 core\nin vec4 v_color;\nout vec4 c;\nvoid main() { c = v_color; }\n");
    write("ws/tri.toml", triangle("1, 0, 0"));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    write("ws/tri.toml", triangle("0, 0, 1"));
    EXPECT_TRUE(shows("a", k_blue));
    // A broken file is an error at its line, and the last good picture stays.
    write("ws/tri.toml", "[attributes]\na_position = { type = \"vec3\", data = [1, 2] }\n");
    EXPECT_TRUE(said("tri.toml:2:38: error: 'data' of attribute 'a_position' has 2 numbers"));
    EXPECT_TRUE(shows("a", k_blue));
    write("ws/tri.toml", triangle("0, 1, 0"));
    EXPECT_TRUE(shows("a", k_green));
}

TEST_F(Watch, AManifestChangeReloadsTheWorkspaceAndABrokenOneKeepsIt) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    write("ws/b.frag", colour_shader(k_green_rgb));
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));

    workspace(technique("a", "b.frag"));
    ASSERT_TRUE(shows("a", k_green));
    const std::string before = read_bytes(image("a"));

    workspace(technique("a", "a.frag", "solid", "fragmnet = \"b.frag\"\n"));
    ASSERT_TRUE(said(ws("workspace.toml").string() + ":10:1: error: unknown key 'fragmnet'"));
    EXPECT_EQ(read_bytes(image("a")), before);

    workspace(technique("a", "a.frag"));
    EXPECT_TRUE(shows("a", k_red));
}

TEST_F(Watch, StopsCleanlyOnSigint) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start());
    EXPECT_EQ(m_watch->finish(SIGINT), 0) << output();
}

TEST_F(Watch, ExitAfterStopsByItself) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start({"--exit-after", "1"}));
    write("ws/a.frag", colour_shader(k_green_rgb));
    EXPECT_EQ(m_watch->finish(0), 0) << output();
    EXPECT_EQ(centre_colour(image("a")), k_green);
}

TEST_F(Watch, AWorkspaceThatDoesNotBuildYetIsWaitedFor) {
    workspace(technique("a", "a.frag"));
    ASSERT_NO_FATAL_FAILURE(start());
    EXPECT_TRUE(said("tamarin: the workspace does not build yet"));
    write("ws/a.frag", colour_shader(k_green_rgb));
    EXPECT_TRUE(shows("a", k_green));
}

TEST_F(Watch, ATechniqueThatDoesNotBuildLeavesTheOthersDrawn) {
    // One broken shader on the first build: the other technique is drawn at once, the broken
    // one is named, and fixing it brings it in.
    workspace(technique("a", "a.frag") + technique("b", "b.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    write("ws/b.frag", "#version 450 core\nout vec4 c;\nvoid main() {\n    c = nope;\n}\n");
    ASSERT_NO_FATAL_FAILURE(start());
    EXPECT_TRUE(shows("a", k_red));
    EXPECT_TRUE(said("tamarin: not drawn until they build: b"));
    EXPECT_NE(output().find(ws("b.frag").string() + ":4:"), std::string::npos) << output();
    EXPECT_FALSE(fs::exists(image("b")));

    write("ws/b.frag", colour_shader(k_green_rgb));
    EXPECT_TRUE(shows("b", k_green));
    EXPECT_EQ(centre_colour(image("a")), k_red);
}

// A save that makes a frame take minutes: the watchdog stops that technique, the session goes
// on with the others drawn, and the technique's next save is tried again.
TEST_F(Watch, AFrameOverTheBudgetLeavesOnlyItsTechniqueOutUntilItsNextSave) {
    workspace(technique("a", "a.frag") + technique("b", "b.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    write("ws/b.frag", colour_shader(k_green_rgb));
    ASSERT_NO_FATAL_FAILURE(start({"--size", "512x512", "--frame-timeout", "1"}));
    ASSERT_TRUE(shows("b", k_green));
    // 60,000 dependent sines a pixel (llvmpipe bounds a loop at 65,535 iterations).
    write("ws/b.frag", "#version 450 core\nout vec4 c;\nvoid main() {\n    vec4 acc = gl_FragCoord * 0.001;\n"
                       "    for (int i = 0; i < 60000; ++i) acc = sin(acc * 1.0001 + 0.1);\n    c = acc;\n}\n");
    EXPECT_TRUE(said("error: technique 'b' took longer to draw frame 0 than the frame budget of 1 s"));
    EXPECT_TRUE(said("tamarin: not drawn until they build: b"));
    EXPECT_TRUE(said("tamarin: watching", 2));
    EXPECT_EQ(centre_colour(image("a")), k_red);
    write("ws/b.frag", colour_shader(k_blue_rgb));
    EXPECT_TRUE(shows("b", k_blue));
}

TEST_F(Watch, AMissingIncludeOrPluginLeavesOnlyItsTechniqueOut) {
    // b's shader includes a file that does not exist yet and c's plugin is nowhere: a is drawn
    // all the same. (A shader file the manifest names must exist: that is a manifest error.)
    workspace(technique("a", "a.frag") + technique("b", "b.frag") + technique("c", "a.frag", "no_such_plugin"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    write("ws/b.frag", "#version 450 core\n#include \"lib/colour.glsl\"\nout vec4 c;\nvoid main() { c = colour(); }\n");
    ASSERT_NO_FATAL_FAILURE(start());
    EXPECT_TRUE(shows("a", k_red));
    EXPECT_TRUE(said("tamarin: not drawn until they build: b, c"));
    EXPECT_TRUE(said("plugin 'no_such_plugin' not found"));

    write("ws/lib/colour.glsl", "vec4 colour() { return vec4(0.0, 0.0, 1.0, 1.0); }\n");
    EXPECT_TRUE(shows("b", k_blue));
    EXPECT_TRUE(said("tamarin: not drawn until they build: c"));
    EXPECT_FALSE(fs::exists(image("c")));
}

TEST_F(Watch, AManifestThatBreaksOneTechniqueKeepsTheCompleteWorkspace) {
    // Once every technique has built, a workspace.toml that breaks one of them is not adopted
    // in part: both keep their last good build.
    workspace(technique("a", "a.frag") + technique("b", "b.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    write("ws/b.frag", colour_shader(k_green_rgb));
    write("ws/broken.frag", "#version 450 core\nout vec4 c;\nvoid main() {\n    c = nope;\n}\n");
    ASSERT_NO_FATAL_FAILURE(start());
    ASSERT_TRUE(shows("a", k_red));
    ASSERT_TRUE(shows("b", k_green));

    workspace(technique("a", "b.frag") + technique("b", "broken.frag"));
    ASSERT_TRUE(said("error: `nope' undeclared"));
    EXPECT_EQ(written("a"), 1u) << output();
    EXPECT_EQ(written("b"), 1u) << output();

    workspace(technique("a", "b.frag") + technique("b", "a.frag"));
    EXPECT_TRUE(shows("a", k_green));
    EXPECT_TRUE(shows("b", k_red));
}

TEST_F(Watch, AMissingFolderIsAnError) {
    ChildProcess watch(k_tamarin, {"watch", (m_dir / "missing").string(), "--out", (m_dir / "out").string()},
                       m_dir / "watch.log");
    EXPECT_EQ(watch.finish(0), 2) << watch.output();
    EXPECT_NE(watch.output().find("cannot watch the workspace"), std::string::npos) << watch.output();
    EXPECT_FALSE(fs::exists(m_dir / "out"));
}

}  // namespace
// Written images are not watched, so an output folder holding the workspace would hide every
// save: refused with the reason. One inside the workspace is watched around.
TEST_F(Watch, AnOutputFolderHoldingTheWorkspaceIsRefusedAndOneInsideItWorks) {
    workspace(technique("a", "a.frag"));
    write("ws/a.frag", colour_shader(k_red_rgb));
    for (const fs::path& out : {ws(""), m_dir}) {
        ChildProcess watch(k_tamarin, {"watch", ws("").string(), "--out", out.string(), "--plugin-path", TAMARIN_WATCH_PLUGIN_DIR},
                           m_dir / "refused.log");
        EXPECT_EQ(watch.finish(0), 2) << watch.output();
        EXPECT_NE(watch.output().find("holds the workspace"), std::string::npos) << watch.output();
        EXPECT_NE(watch.output().find("no save would be noticed"), std::string::npos) << watch.output();
    }
    EXPECT_FALSE(fs::exists(ws("a")));

    ChildProcess inside(k_tamarin, {"watch", ws("").string(), "--out", ws("out").string(), "--plugin-path", TAMARIN_WATCH_PLUGIN_DIR},
                        m_dir / "inside.log");
    ASSERT_TRUE(eventually([&] { return fs::exists(ws("out/a/frame_0000.png")); })) << inside.output();
    write("ws/a.frag", colour_shader(k_green_rgb));
    EXPECT_TRUE(eventually([&] { return centre_colour(ws("out/a/frame_0000.png")) == k_green; })) << inside.output();
    EXPECT_EQ(inside.finish(SIGINT), 0) << inside.output();
}

}  // namespace tamarin::testing
