// The expectations file: what it matches, and its errors at file, line and column.
#include <gtest/gtest.h>

#include "manifest/expectations_file.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

using testing::TempFolder;

TEST(Expectations, MatchesByTechniqueFrameWorkspaceAndDevice) {
    TempFolder dir;
    const auto file = dir.write("x.toml", R"(
[[expectation]]
technique = "cube_map"
frame = 2
device = "mesa-llvmpipe"
status = "failure"
reason = "seams"

[[expectation]]
technique = "glass"
workspace = "effects"
status = "flake"
reason = "races"
)");
    auto loaded = load_expectations(file);
    ASSERT_TRUE(loaded) << loaded.error().message;
    ASSERT_EQ(loaded->entries.size(), 2u);
    const Expectation* e = loaded->find("gallery", "cube_map", 2, "mesa-llvmpipe");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->status, ExpectedStatus::failure);
    EXPECT_EQ(e->file, file.string());
    EXPECT_EQ(e->line, 1);
    EXPECT_EQ(loaded->find("gallery", "cube_map", 1, "mesa-llvmpipe"), nullptr);
    EXPECT_EQ(loaded->find("gallery", "cube_map", 2, "nvidia-corporation-nvidia-h100"), nullptr);
    ASSERT_NE(loaded->find("effects", "glass", 7, "any"), nullptr);
    EXPECT_EQ(loaded->find("effects", "glass", 7, "any")->status, ExpectedStatus::flake);
    EXPECT_EQ(loaded->find("gallery", "glass", 7, "any"), nullptr);
}

TEST(Expectations, ErrorsNameTheLineAndWhatWasExpected) {
    TempFolder dir;
    struct Case {
        const char* text;
        int line;
        const char* says;
    } cases[] = {
        {"[[expectation]]\ntechnique = \"a\"\nstatus = \"broken\"\nreason = \"r\"\n", 3, "\"failure\" or \"flake\""},
        {"[[expectation]]\ntechnique = \"a\"\nreson = \"r\"\n", 3, "unknown key 'reson'"},
        {"[[expectation]]\ntechnique = \"a\"\n", 1, "needs a reason"},
        {"[[expectation]]\ntechnique = \"a\"\nreason = \"r\"\nframe = -1\n", 4, "frame number"},
        {"[[expectation]\n", 1, "malformed TOML"},
    };
    for (const auto& c : cases) {
        const auto file = dir.write("bad.toml", c.text);
        auto loaded = load_expectations(file);
        ASSERT_FALSE(loaded) << c.text;
        EXPECT_EQ(loaded.error().file, file.string());
        EXPECT_EQ(loaded.error().line, c.line) << c.text;
        EXPECT_NE(loaded.error().message.find(c.says), std::string::npos) << loaded.error().message;
    }
}

}  // namespace
}  // namespace tamarin
