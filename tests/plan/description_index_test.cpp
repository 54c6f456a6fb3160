// The plan's index of a description: what a search by name from the front finds, once.
#include <gtest/gtest.h>

#include <utility>

#include "plan/description_index.h"

namespace tamarin {
namespace {

TechniqueDescription two_of_each() {
    TechniqueDescription d;
    for (const char* name : {"scene", "gbuffer", "scene"}) d.render_targets.emplace_back().name = name;
    d.render_targets[1].color_attachments = 2;
    for (tam_uniform_type type : {TAM_TYPE_FLOAT, TAM_TYPE_VEC2}) {
        UniformDescription& u = d.uniforms.emplace_back();
        u.name = "u_a";
        u.type = type;
    }
    for (const auto& [sampler, target] : {std::pair{"color", ""}, std::pair{"normals", "gbuffer.1"}, std::pair{"lit", "scene"}}) {
        TextureDescription& t = d.textures.emplace_back();
        t.sampler = sampler;
        t.render_target = target;
    }
    return d;
}

TEST(DescriptionIndex, FindsByNameAsASearchFromTheFront) {
    const TechniqueDescription d = two_of_each();
    const DescriptionIndex index(d);
    ASSERT_NE(index.target("scene"), nullptr);
    EXPECT_EQ(index.target("scene"), &d.render_targets[0]);  // the first of two
    EXPECT_EQ(index.target("gbuffer"), &d.render_targets[1]);
    EXPECT_EQ(index.uniform("u_a"), &d.uniforms[0]);
    EXPECT_EQ(index.texture("normals"), &d.textures[1]);
    EXPECT_EQ(index.target("Scene"), nullptr);
    EXPECT_EQ(index.uniform("u_b"), nullptr);
    EXPECT_EQ(index.texture(""), nullptr);
}

TEST(DescriptionIndex, SplitsEachSlotsTargetReferenceOnce) {
    const TechniqueDescription d = two_of_each();
    const DescriptionIndex index(d);
    EXPECT_EQ(index.slot_target(0).target, "");  // an image slot
    EXPECT_EQ(index.slot_target(1).target, "gbuffer");
    EXPECT_EQ(index.slot_target(1).attachment, 1u);
    EXPECT_EQ(index.slot_target(2).target, "scene");
    EXPECT_EQ(index.slot_target(2).attachment, 0u);
}

TEST(DescriptionIndex, TargetNamesInTheDescriptionsOrderForMessages) {
    const TechniqueDescription d = two_of_each();
    EXPECT_EQ(DescriptionIndex(d).target_names(), (std::vector<std::string>{"scene", "gbuffer", "scene"}));
}

}  // namespace
}  // namespace tamarin
