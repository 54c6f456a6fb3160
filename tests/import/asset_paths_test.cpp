// Finding the files a Windows-era project names, on a case-sensitive file system, without
// reaching outside the folders the import may read.
#include <gtest/gtest.h>

#include "import/asset_paths.h"
#include "temp_folder.h"

namespace fs = std::filesystem;
using namespace tamarin::import;
using tamarin::testing::TempFolder;

TEST(AssetPaths, WindowsSeparatorsDotsAndDriveLettersAreFolded) {
    EXPECT_EQ(normalise_windows_path("..\\textures\\base.tga"), "../textures/base.tga");
    EXPECT_EQ(normalise_windows_path(".\\Art\\.\\rag.jpg"), "Art/rag.jpg");
    EXPECT_EQ(normalise_windows_path("a\\b\\..\\..\\..\\c"), "../c");
    EXPECT_EQ(normalise_windows_path("C:\\Program Files\\AMD\\..\\x.3ds"), "/Program Files/x.3ds");
    EXPECT_EQ(normalise_windows_path(""), "");
}

TEST(AssetPaths, TheMediaPartIsWhatFollowsTheLastMediaFolder) {
    EXPECT_EQ(render_monkey_media_part(normalise_windows_path(
                  "..\\..\\..\\Program Files\\AMD\\RenderMonkey 1.81\\Examples\\Media\\Models\\ButterflyWings.3ds")),
              "Models/ButterflyWings.3ds");
    EXPECT_EQ(render_monkey_media_part("../media/Textures/toon.bmp"), "Textures/toon.bmp");
    EXPECT_EQ(render_monkey_media_part("../textures/hatch1.jpg"), "");
}

TEST(AssetPaths, FindsFilesBesideTheProjectIgnoringCaseAsWindowsDid) {
    TempFolder folder;
    folder.write("project/Textures/Base.TGA", "x");
    auto found = find_asset("textures\\base.tga", {folder.path() / "project", {}, {folder.path()}});
    ASSERT_TRUE(found.file.has_value());
    EXPECT_EQ(*found.file, folder.path() / "project/Textures/Base.TGA");
    // "..\\" from the project folder, inside the roots given.
    folder.write("textures/hatch1.jpg", "x");
    auto above = find_asset("..\\textures\\hatch1.jpg", {folder.path() / "project", {}, {folder.path()}});
    ASSERT_TRUE(above.file.has_value());
    EXPECT_EQ(*above.file, folder.path() / "textures/hatch1.jpg");
}

TEST(AssetPaths, RenderMonkeyInstallPathsAreLookedUpInTheMediaFolderTheUserNames) {
    TempFolder folder;
    folder.write("RM/Media/models/Teapot.3ds", "x");
    std::string written = "..\\..\\..\\Program Files\\AMD\\RenderMonkey 1.71\\Examples\\Media\\models\\Teapot.3ds";
    auto without = find_asset(written, {folder.path() / "project", {}, {}});
    EXPECT_FALSE(without.file.has_value());
    auto with = find_asset(written, {folder.path() / "project", folder.path() / "RM/Media", {}});
    ASSERT_TRUE(with.file.has_value());
    EXPECT_EQ(*with.file, folder.path() / "RM/Media/models/Teapot.3ds");
    EXPECT_EQ(with.tried.back(), folder.path() / "RM/Media" / "models/Teapot.3ds");
}

TEST(AssetPaths, AFileOutsideTheRootsIsNotUsedEvenThroughASymlink) {
    TempFolder folder;
    folder.write("secret/key.png", "x");
    folder.write("project/a.gdp", "x");
    fs::create_symlink(folder.path() / "secret/key.png", folder.path() / "project/link.png");
    AssetSearch search{folder.path() / "project", {}, {}};
    auto up = find_asset("..\\secret\\key.png", search);
    EXPECT_FALSE(up.file.has_value());
    ASSERT_TRUE(up.outside.has_value());
    EXPECT_FALSE(find_asset("link.png", search).file.has_value());
    EXPECT_FALSE(find_asset("C:\\etc\\passwd", search).file.has_value());
}

// Projects reach out of their folder ("..\Textures\Earth.jpg"): once the .rfx is copied away
// from that layout, --media is searched by the path's trailing components, longest first.
TEST(AssetPaths, ARelativePathOutsideAMediaFolderIsFoundUnderMediaByItsLastComponents) {
    TempFolder folder;
    folder.write("Media/Textures/earth.JPG", "earth");
    folder.write("Media/hatch0.jpg", "hatch");
    folder.write("Media/Models/Teapot.3ds", "teapot");
    AssetSearch search{folder.path() / "project", folder.path() / "Media", {}};
    auto earth = find_asset("..\\Textures\\Earth.jpg", search);
    ASSERT_TRUE(earth.file.has_value());
    EXPECT_EQ(*earth.file, folder.path() / "Media/Textures/earth.JPG");
    // The longest suffix first: Textures/hatch0.jpg is absent, hatch0.jpg is there.
    auto hatch = find_asset("..\\textures\\hatch0.jpg", search);
    ASSERT_TRUE(hatch.file.has_value());
    EXPECT_EQ(*hatch.file, folder.path() / "Media/hatch0.jpg");
    EXPECT_EQ(hatch.tried.at(hatch.tried.size() - 2), folder.path() / "Media" / "textures/hatch0.jpg");
    // An absolute path of another machine too.
    auto teapot = find_asset("D:\\Work\\Models\\teapot.3ds", search);
    ASSERT_TRUE(teapot.file.has_value());
    EXPECT_EQ(*teapot.file, folder.path() / "Media/Models/Teapot.3ds");
    // Without --media nothing is searched there.
    EXPECT_FALSE(find_asset("..\\Textures\\Earth.jpg", {folder.path() / "project", {}, {}}).file.has_value());
}
