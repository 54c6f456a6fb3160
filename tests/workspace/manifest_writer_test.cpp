// The writer against the reader: what toml_string, toml_key and toml_number write reads back
// through load_workspace as the same text and the same value, hostile names included.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "manifest/load_workspace.h"
#include "manifest/manifest_writer.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

const std::vector<std::string> k_hostile = {
    "plain",          "with space",          "quote\"inside",     "back\\slash",   "new\nline",
    "tab\there",      "close]bracket",       "equals=sign",       "[[technique]]", "# not a comment",
    "caf\xC3\xA9 \xE2\x9C\x93", "nul\x01" "control\x1f" "del\x7f", "'single'",  "trailing\\",
};

TEST(ManifestWriter, HostileNamesAndTextReadBackAsWritten) {
    testing::TempFolder folder;
    std::string manifest = "[[technique]]\nplugin = \"basic\"\n[technique.semantics]\n";
    for (std::size_t k = 0; k < k_hostile.size(); ++k)
        manifest += toml_key(k_hostile[k]) + " = " + toml_string("semantic " + k_hostile[k]) + "\n";
    folder.write("workspace.toml", manifest);
    const auto workspace = load_workspace(folder.path());
    ASSERT_TRUE(workspace.ok()) << workspace.error().message << "\n" << manifest;
    const auto& semantics = workspace->techniques.at(0).semantics;
    ASSERT_EQ(semantics.size(), k_hostile.size());
    for (std::size_t k = 0; k < k_hostile.size(); ++k) {
        EXPECT_EQ(semantics[k].uniform, k_hostile[k]);
        EXPECT_EQ(semantics[k].semantic, "semantic " + k_hostile[k]);
    }
}

TEST(ManifestWriter, NumbersReadBackAsTheSameValue) {
    const std::vector<double> values = {0.0,  -0.0, 1.0,    2.5,  0.1,   1.0 / 3.0, 1e-7, 123456789.0,
                                        1e300, -1e-300, 0.35, static_cast<double>(0.35f), 16777217.0};
    testing::TempFolder folder;
    std::string manifest = "[[technique]]\nplugin = \"basic\"\n[technique.uniforms]\n";
    for (std::size_t k = 0; k < values.size(); ++k) manifest += "u" + std::to_string(k) + " = " + toml_number(values[k]) + "\n";
    folder.write("workspace.toml", manifest);
    const auto workspace = load_workspace(folder.path());
    ASSERT_TRUE(workspace.ok()) << workspace.error().message << "\n" << manifest;
    const auto& uniforms = workspace->techniques.at(0).uniforms;
    ASSERT_EQ(uniforms.size(), values.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
        SCOPED_TRACE(manifest);
        ASSERT_EQ(uniforms[k].values.size(), 1u);
        const double read = uniforms[k].values[0];
        // A value that is a float reads back as that float (what the GPU gets); any other as itself.
        if (static_cast<double>(static_cast<float>(values[k])) == values[k])
            EXPECT_EQ(static_cast<float>(read), static_cast<float>(values[k])) << toml_number(values[k]);
        else
            EXPECT_EQ(read, values[k]) << toml_number(values[k]);
    }
    EXPECT_EQ(toml_number(1.0), "1.0");  // a float in TOML, not an integer
    EXPECT_EQ(toml_numbers({1.0, 0.5}), "[1.0, 0.5]");
}

// The reader refuses a non-finite value at its line, so the writer spells it as TOML does rather
// than writing a substitute that would change the look with nothing said.
TEST(ManifestWriter, ANonFiniteNumberIsWrittenAsTomlSpellsItAndTheReaderRefusesIt) {
    EXPECT_EQ(toml_number(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(toml_number(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(toml_number(-std::numeric_limits<double>::infinity()), "-inf");
    testing::TempFolder folder;
    folder.write("workspace.toml", "[[technique]]\nplugin = \"basic\"\n[replay]\ntime_step = " +
                                       toml_number(std::numeric_limits<double>::infinity()) + "\n");
    const auto workspace = load_workspace(folder.path());
    ASSERT_FALSE(workspace.ok());
    EXPECT_EQ(workspace.error().line, 4);
    EXPECT_EQ(workspace.error().message, "'time_step' must be a finite number, got inf");
}

}  // namespace
}  // namespace tamarin
