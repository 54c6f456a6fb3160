#include <gtest/gtest.h>

#include "workspace/workspace.h"
#include "manifest/nearest_word.h"

namespace tamarin {
namespace {

const std::vector<std::string> mesh_keys = {"kind", "segments", "rings", "radius", "minor_radius"};

TEST(WorkspaceNearestWord, SuggestsTheKeyOneEditAway) {
    EXPECT_EQ(nearest_word("segmnts", mesh_keys), "segments");
    EXPECT_EQ(nearest_word("radiuss", mesh_keys), "radius");
    EXPECT_EQ(nearest_word("Kind", mesh_keys), "kind");
}

TEST(WorkspaceNearestWord, CountsASwapOfNeighboursAsOneEdit) {
    EXPECT_EQ(nearest_word("rnigs", mesh_keys), "rings");
    EXPECT_EQ(nearest_word("tarnslate", {"translate", "rotate", "scale", "spin"}), "translate");
}

TEST(WorkspaceNearestWord, ExactWordIsItsOwnNearest) {
    EXPECT_EQ(nearest_word("rings", mesh_keys), "rings");
}

TEST(WorkspaceNearestWord, PicksTheClosestOfSeveral) {
    EXPECT_EQ(nearest_word("minor_radis", mesh_keys), "minor_radius");
    EXPECT_EQ(nearest_word("sphere", {"plane", "cube", "uv_sphere", "torus"}), "uv_sphere");
}

TEST(WorkspaceNearestWord, NothingCloseGivesEmpty) {
    EXPECT_EQ(nearest_word("colour", mesh_keys), "");
    EXPECT_EQ(nearest_word("x", mesh_keys), "");
    EXPECT_EQ(nearest_word("near", {"far"}), "");
    EXPECT_EQ(nearest_word("", mesh_keys), "");
    EXPECT_EQ(nearest_word("kind", {}), "");
    EXPECT_EQ(nearest_word("a", {""}), "");
}

TEST(WorkspaceNearestWord, ShortWordsAllowOneEdit) {
    EXPECT_EQ(nearest_word("eey", {"eye", "up"}), "eye");
    EXPECT_EQ(nearest_word("upp", {"eye", "up"}), "up");
    EXPECT_EQ(nearest_word("fxr", {"far"}), "far");
    EXPECT_EQ(nearest_word("fxx", {"far"}), "");
}

}  // namespace
}  // namespace tamarin
