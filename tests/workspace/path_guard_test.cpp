#include <filesystem>

#include <gtest/gtest.h>

#include "temp_folder.h"
#include "workspace/workspace.h"
#include "manifest/path_guard.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

const SourceLocation where{"ws/workspace.toml", 7, 12};

// The diagnostic must point where the manifest named the path.
void expect_rejected(const fs::path& root, const std::string& relative, const std::string& message) {
    const auto result = resolve_inside(root, relative, where);
    ASSERT_FALSE(result.ok()) << relative << " was accepted as " << result->string();
    EXPECT_EQ(result.error().file, "ws/workspace.toml");
    EXPECT_EQ(result.error().line, 7);
    EXPECT_EQ(result.error().column, 12);
    EXPECT_EQ(result.error().message, message);
}

TEST(WorkspacePathGuard, PlainRelativePathResolvesInsideEvenIfMissing) {
    testing::TempFolder folder;
    const auto result = resolve_inside(folder.path(), "textures/wood.png", where);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(*result, folder.path() / "textures" / "wood.png");
}

TEST(WorkspacePathGuard, DotDotThatStaysInsideIsNormalised) {
    testing::TempFolder folder;
    const auto result = resolve_inside(folder.path(), "a/../b/./c.glsl", where);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(*result, folder.path() / "b" / "c.glsl");
}

TEST(WorkspacePathGuard, RejectsEmptyPath) {
    testing::TempFolder folder;
    expect_rejected(folder.path(), "", "path is empty; expected a path relative to the workspace folder");
}

TEST(WorkspacePathGuard, RejectsAbsolutePath) {
    testing::TempFolder folder;
    expect_rejected(folder.path(), "/etc/passwd",
                    "'/etc/passwd' is absolute; paths are relative to the workspace folder");
}

TEST(WorkspacePathGuard, RejectsDotDotLeavingTheFolder) {
    testing::TempFolder folder;
    expect_rejected(folder.path(), "..", "'..' leaves the workspace folder");
    expect_rejected(folder.path(), "../x", "'../x' leaves the workspace folder");
    expect_rejected(folder.path(), "a/../../x", "'a/../../x' leaves the workspace folder");
    expect_rejected(folder.path(), "./a/b/../../../x", "'./a/b/../../../x' leaves the workspace folder");
}

TEST(WorkspacePathGuard, NameStartingWithDotsIsNotParent) {
    testing::TempFolder folder;
    const auto result = resolve_inside(folder.path(), "..hidden", where);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(*result, folder.path() / "..hidden");
}

TEST(WorkspacePathGuard, RejectsNulCharacter) {
    testing::TempFolder folder;
    expect_rejected(folder.path(), std::string("a\0b", 3), "path contains a NUL character");
}

TEST(WorkspacePathGuard, RejectsSymlinkToOutside) {
    testing::TempFolder folder;
    const auto root = folder.path() / "ws";
    fs::create_directories(root);
    folder.write("outside/secret.txt", "secret");
    fs::create_directory_symlink(folder.path() / "outside", root / "link");
    fs::create_symlink(folder.path() / "outside" / "secret.txt", root / "file_link");

    const auto through_folder = resolve_inside(root, "link/secret.txt", where);
    ASSERT_FALSE(through_folder.ok());
    EXPECT_EQ(through_folder.error().line, 7);
    EXPECT_NE(through_folder.error().message.find("'link/secret.txt' leads outside the workspace folder"),
              std::string::npos)
        << through_folder.error().message;
    EXPECT_FALSE(resolve_inside(root, "file_link", where).ok());
    // A file that does not exist yet behind the link is still outside.
    EXPECT_FALSE(resolve_inside(root, "link/not_yet.txt", where).ok());
}

TEST(WorkspacePathGuard, SiblingWithSamePrefixIsOutside) {
    // "/tmp/x/ws2" starts with the string "/tmp/x/ws" but is not inside it.
    testing::TempFolder folder;
    const auto root = folder.path() / "ws";
    fs::create_directories(root);
    folder.write("ws2/a.png", "png");
    fs::create_directory_symlink(folder.path() / "ws2", root / "sibling");
    EXPECT_FALSE(resolve_inside(root, "sibling/a.png", where).ok());
}

TEST(WorkspacePathGuard, SymlinkStayingInsideIsAccepted) {
    testing::TempFolder folder;
    folder.write("textures/real/wood.png", "png");
    fs::create_directory_symlink("real", folder.path() / "textures" / "alias");
    const auto result = resolve_inside(folder.path(), "textures/alias/wood.png", where);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(*result, folder.path() / "textures" / "real" / "wood.png");
}

TEST(WorkspacePathGuard, SymlinkedRootIsFollowed) {
    testing::TempFolder folder;
    folder.write("real_ws/a.png", "png");
    fs::create_directory_symlink(folder.path() / "real_ws", folder.path() / "ws_link");
    const auto result = resolve_inside(folder.path() / "ws_link", "a.png", where);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(*result, folder.path() / "real_ws" / "a.png");
}

TEST(WorkspacePathGuard, RelativeRootIsResolvedFromTheCurrentFolder) {
    testing::TempFolder folder;
    fs::create_directories(folder.path() / "ws");
    const auto previous = fs::current_path();
    fs::current_path(folder.path());
    const auto inside = resolve_inside("ws", "a.png", where);
    const auto outside = resolve_inside("ws", "../a.png", where);
    fs::current_path(previous);
    ASSERT_TRUE(inside.ok()) << inside.error().message;
    EXPECT_EQ(*inside, folder.path() / "ws" / "a.png");
    EXPECT_FALSE(outside.ok());
}

}  // namespace
}  // namespace tamarin
