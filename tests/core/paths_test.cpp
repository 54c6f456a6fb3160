// Folder lists as $TAMARIN_SHADER_PATH and $TAMARIN_PLUGIN_PATH are written.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/paths.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

TEST(PathList, ColonSeparatedFoldersInOrder) {
    EXPECT_EQ(split_path_list("/a:/b/c:rel"), (std::vector<fs::path>{"/a", "/b/c", "rel"}));
}

TEST(PathList, EmptyEntriesNameNoFolder) {
    EXPECT_EQ(split_path_list("::/a::/b:"), (std::vector<fs::path>{"/a", "/b"}));
    EXPECT_TRUE(split_path_list("").empty());
    EXPECT_TRUE(split_path_list(":").empty());
}

TEST(PathList, UnsetVariableGivesNoFolders) {
    ::unsetenv("TAMARIN_TEST_PATH_LIST");
    EXPECT_TRUE(path_list_from_env("TAMARIN_TEST_PATH_LIST").empty());
    ::setenv("TAMARIN_TEST_PATH_LIST", "/x:/y", 1);
    EXPECT_EQ(path_list_from_env("TAMARIN_TEST_PATH_LIST"), (std::vector<fs::path>{"/x", "/y"}));
    ::unsetenv("TAMARIN_TEST_PATH_LIST");
}

}  // namespace
}  // namespace tamarin
