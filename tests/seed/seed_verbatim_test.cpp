// The thesis's shaders are in the legacy workspaces character for character: every file under
// workspaces/*/seed/ must appear, byte for byte, in the thesis text (../shared/seed beside the
// checkout, where CI and the developers have it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(SeedVerbatim, LegacyWorkspaceShadersAreTheThesisText) {
    const fs::path source(TAMARIN_SOURCE_DIR);
    fs::path thesis;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(source.parent_path() / "shared/seed", ec))
        if (entry.path().extension() == ".txt") thesis = entry.path();
    if (thesis.empty()) GTEST_SKIP() << "the thesis text (../shared/seed/*.txt) is not beside this checkout";
    const std::string text = read(thesis);

    int checked = 0;
    for (const auto& workspace : fs::directory_iterator(source / "workspaces")) {
        const fs::path seed = workspace.path() / "seed";
        if (!fs::is_directory(seed)) continue;
        for (const auto& file : fs::directory_iterator(seed)) {
            std::string shader = read(file.path());
            ASSERT_FALSE(shader.empty()) << file.path();
            if (shader.back() == '\n') shader.pop_back();  // the file ends where the listing's line does
            EXPECT_NE(text.find(shader), std::string::npos)
                << file.path() << " is not verbatim thesis text";
            ++checked;
        }
    }
    EXPECT_EQ(checked, 8);  // §2.1, §2.2, §2.3 and §2.4: a vertex and a fragment shader each
}

}  // namespace
