// The plan decides every value uniform's value without GL: the plugin's default, then the
// workspace's (count, integers and range checked against the declaration), elements on their
// own, and the periodic reduction only where the sampler's wrap makes it exact.
#include <gtest/gtest.h>

#include "plan/uniform_plan.h"

namespace tamarin {
namespace {

UniformDescription declared(const std::string& name, tam_uniform_type type, std::vector<double> defaults,
                            unsigned array_length = 0) {
    UniformDescription u;
    u.name = name;
    u.type = type;
    u.default_value = std::move(defaults);
    u.array_length = array_length;
    return u;
}

UniformSetting setting(const std::string& name, std::vector<double> values, int line,
                       std::vector<std::size_t> shape = {}) {
    UniformSetting s;
    s.name = name;
    s.values = std::move(values);
    s.shape = shape.empty() ? std::vector<std::size_t>{s.values.size()} : std::move(shape);
    s.where = {"workspace.toml", line, 1};
    return s;
}

const PlannedValue* find(const std::vector<PlannedValue>& values, const std::string& name) {
    for (const auto& v : values)
        if (v.name == name) return &v;
    return nullptr;
}

TEST(UniformPlan, TheWorkspaceValueReplacesThePluginDefaultAndAnElementReplacesItsElement) {
    TechniqueDescription description;
    description.uniforms.push_back(declared("u_gain", TAM_TYPE_FLOAT, {1.0}));
    description.uniforms.push_back(declared("u_weights", TAM_TYPE_FLOAT, {0.25, 0.5, 0.75}, 3));
    description.uniforms.push_back(declared("u_seed", TAM_TYPE_UINT, {7.0}));
    TechniqueDesc entry;
    entry.uniforms = {setting("u_gain", {2.0}, 4), setting("u_weights[1]", {5.0}, 5), setting("u_other", {3.0}, 6)};
    auto values = plan_uniform_values(entry, DescriptionIndex(description));
    ASSERT_TRUE(values.ok()) << format_diagnostic(values.error());
    EXPECT_EQ(find(*values, "u_gain")->values, std::vector<double>{2.0});
    EXPECT_EQ(find(*values, "u_weights")->values, (std::vector<double>{0.25, 5.0, 0.75}));
    EXPECT_EQ(find(*values, "u_seed")->values, std::vector<double>{7.0});
    // Not declared: kept for the renderer, which knows its GLSL type.
    ASSERT_NE(find(*values, "u_other"), nullptr);
    EXPECT_FALSE(find(*values, "u_other")->declared.has_value());
}

TEST(UniformPlan, ADeclaredArrayOfTheWrongLengthIsAnErrorNamingTheLength) {
    TechniqueDescription description;
    description.uniforms.push_back(declared("Offset", TAM_TYPE_VEC2, std::vector<double>(18, 0.0), 9));
    TechniqueDesc entry;
    entry.uniforms = {setting("Offset", {1, 2, 3, 4}, 7, {2, 2})};
    auto values = plan_uniform_values(entry, DescriptionIndex(description));
    ASSERT_FALSE(values.ok());
    EXPECT_EQ(format_diagnostic(values.error()),
              "workspace.toml:7:1: error: uniform 'Offset' is a vec2[9] in the plugin; expected 18 numbers "
              "(9 elements of 2, nested [[…], …] or flat), got 4");
}

// An element key that is not NAME[N] with a plain decimal N is refused at its line, never
// neither applied nor refused.
TEST(UniformPlan, AMalformedElementKeyIsRefusedAtItsLine) {
    TechniqueDescription description;
    description.uniforms.push_back(declared("w", TAM_TYPE_FLOAT, {0.25, 0.5, 0.75}, 3));
    for (const std::string key : {"w[ 1]", "w[01]", "w[-1]", "w[4294967296]", "w[]"}) {
        TechniqueDesc entry;
        entry.uniforms = {setting(key, {1.0}, 4)};
        auto values = plan_uniform_values(entry, DescriptionIndex(description));
        ASSERT_FALSE(values.ok()) << key;
        EXPECT_EQ(format_diagnostic(values.error()).rfind("workspace.toml:4:1: error: uniform '" + key + "'", 0), 0u)
            << format_diagnostic(values.error());
    }
    TechniqueDesc good;
    good.uniforms = {setting("w[0]", {1.0}, 4), setting("w[2]", {2.0}, 5)};
    EXPECT_TRUE(plan_uniform_values(good, DescriptionIndex(description)).ok());
}

TEST(UniformPlan, NestedValuesMustNestByElements) {
    // 18 numbers, but as 6 rows of 3: not 9 elements of vec2.
    EXPECT_EQ(value_shape_error("Offset", std::vector<double>(18, 0.0), {6, 3}, TAM_TYPE_VEC2, 9, "in a.frag"),
              "uniform 'Offset' is a vec2[9] in a.frag; its nested value has 6 entries at the outer level, expected 9 "
              "(the array's length)");
    EXPECT_EQ(value_shape_error("m", {1, 2, 3, 4, 5, 6}, {3, 2}, TAM_TYPE_MAT3X2, 0, ""), std::nullopt);
    EXPECT_EQ(value_shape_error("m", {1, 2, 3, 4, 5, 6}, {2, 3}, TAM_TYPE_MAT3X2, 0, ""),
              "uniform 'm' is a mat3x2; its nested value has 2 entries at the outer level, expected 3 (the columns)");
}

TEST(UniformPlan, IntegersMustBeWholeAndInRange) {
    EXPECT_EQ(value_shape_error("u", {4294967295.0}, {}, TAM_TYPE_UINT, 0, ""), std::nullopt);
    EXPECT_EQ(value_shape_error("u", {4294967296.0}, {}, TAM_TYPE_UINT, 0, ""),
              "uniform 'u' is a uint; expected integers in [0, 4294967295], got 4294967296");
    EXPECT_EQ(value_shape_error("b", {2.0}, {}, TAM_TYPE_BOOL, 0, ""),
              "uniform 'b' is a bool; expected true, false, 0 or 1, got 2");
}

TEST(UniformPlan, APeriodicOffsetIsReducedOnlyWhereItsSamplerRepeats) {
    TechniqueDescription description;
    UniformDescription offset = declared("u_offset", TAM_TYPE_VEC2, {0.0, 0.0});
    offset.period = 1.0;
    offset.period_sampler = "tex";
    description.uniforms.push_back(offset);
    TextureDescription texture;
    texture.sampler = "tex";
    description.textures.push_back(texture);
    const auto planned = [&](std::optional<TextureWrap> wrap) {
        TechniqueDesc entry;
        entry.uniforms = {setting("u_offset", {100000.25, 1.6}, 3)};
        if (wrap) {
            TextureBinding binding;
            binding.sampler = "tex";
            binding.wrap = wrap;
            entry.textures.push_back(binding);
        }
        auto values = plan_uniform_values(entry, DescriptionIndex(description));
        EXPECT_TRUE(values.ok());
        return values.ok() ? find(*values, "u_offset")->values : std::vector<double>{};
    };
    const auto repeat = planned(std::nullopt);  // the plugin's default wrap: repeat
    EXPECT_DOUBLE_EQ(repeat[0], 0.25);
    EXPECT_NEAR(repeat[1], 0.6, 1e-12);
    const auto mirror = planned(TextureWrap::mirror);  // repeats every 2
    EXPECT_DOUBLE_EQ(mirror[0], 0.25);
    EXPECT_NEAR(mirror[1], 1.6, 1e-12);
    const auto clamp = planned(TextureWrap::clamp);  // never repeats
    EXPECT_EQ(clamp, (std::vector<double>{100000.25, 1.6}));
}

}  // namespace
}  // namespace tamarin
