// The one rule for "a folder or a manifest file" that load, live, watch and default_output use.
#include <filesystem>

#include <gtest/gtest.h>

#include "manifest/load_workspace.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

TEST(ResolveManifest, AFolderNamesItsWorkspaceToml) {
    testing::TempFolder folder;
    const auto at = resolve_manifest(folder.path());
    EXPECT_TRUE(at.names_folder);
    EXPECT_EQ(at.folder, folder.path());
    EXPECT_EQ(at.manifest, folder.path() / "workspace.toml");
}

TEST(ResolveManifest, AManifestFileNamesItselfAndItsFolder) {
    testing::TempFolder folder;
    folder.write("other.toml", "");
    const auto at = resolve_manifest(folder.path() / "other.toml");
    EXPECT_FALSE(at.names_folder);
    EXPECT_EQ(at.folder, folder.path());
    EXPECT_EQ(at.manifest, folder.path() / "other.toml");
    EXPECT_EQ(resolve_manifest("workspace.toml").folder, fs::path("."));  // a bare file name: here
}

TEST(ResolveManifest, SomethingMissingIsAFolderUnlessItEndsInToml) {
    testing::TempFolder folder;
    const auto missing_folder = resolve_manifest(folder.path() / "missing");
    EXPECT_TRUE(missing_folder.names_folder);
    EXPECT_EQ(missing_folder.manifest, folder.path() / "missing" / "workspace.toml");
    const auto missing_file = resolve_manifest(folder.path() / "missing.toml");
    EXPECT_FALSE(missing_file.names_folder);
    EXPECT_EQ(missing_file.folder, folder.path());
}

}  // namespace
}  // namespace tamarin
