// A technique's family (which techniques solve the same problem, for bench's Pareto fronts):
// read when the plugin gives it, refused when it is no name, and never written by
// TAM_SET_FAMILY into a host's struct that lacks the field.
#include <gtest/gtest.h>

#include "plugin/technique_description.h"
#include "tamarin/plugin_helpers.h"

namespace tamarin {
namespace {

struct FamilyFixture : ::testing::Test {
    tam_pass_desc pass{};
    tam_technique_desc desc{};
    void SetUp() override {
        pass.vertex_shader = "a.vert";
        pass.fragment_shader = "a.frag";
        desc.struct_size = sizeof desc;
        desc.passes = &pass;
        desc.pass_count = 1;
        desc.pass_size = sizeof pass;
    }
};

using TechniqueFamily = FamilyFixture;

TEST_F(TechniqueFamily, IsReadWhenGivenAndEmptyWhenNot) {
    auto none = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(none.ok()) << none.error().message;
    EXPECT_EQ(none->family, "");
    TAM_SET_FAMILY(&desc, "environment mapping");
    auto given = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(given.ok()) << given.error().message;
    EXPECT_EQ(given->family, "environment mapping");
}

TEST_F(TechniqueFamily, AnEmptyOrOverlongNameIsRefusedNamingTheField) {
    const std::string long_name(65, 'x');
    for (const char* family : {"", long_name.c_str(), "tab\there"}) {
        desc.family = family;
        auto result = validate_description(desc, "p", "p.so");
        ASSERT_FALSE(result.ok()) << family;
        EXPECT_NE(result.error().message.find("family: expected a name of 1 to 64 printable characters"),
                  std::string::npos) << result.error().message;
    }
}

TEST_F(TechniqueFamily, TheHelperLeavesAnOlderHostsStructAlone) {
    // An older host's struct ends before the field: the helper must not write past it.
    desc.struct_size = static_cast<uint32_t>(offsetof(tam_technique_desc, family));
    TAM_SET_FAMILY(&desc, "environment mapping");
    EXPECT_EQ(desc.family, nullptr);
    // And the host never reads it from such a struct.
    desc.family = "stale bytes";
    auto result = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(result->family, "");
}

}  // namespace
}  // namespace tamarin
