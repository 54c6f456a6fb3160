// Descriptor validation, field by field: each rule refuses with the plugin, the field and what
// was expected; zeroed fields take their documented defaults.
#include <gtest/gtest.h>

#include <cstring>

#include "plugin/technique_description.h"

namespace tamarin {
namespace {

struct DescriptorFixture : ::testing::Test {
    tam_pass_desc pass{};
    tam_uniform_desc uniforms[2]{};
    tam_texture_desc texture{};
    tam_technique_desc desc{};

    void SetUp() override {
        pass.vertex_shader = "a.vert";
        pass.fragment_shader = "a.frag";
        desc.struct_size = sizeof desc;
        desc.passes = &pass;
        desc.pass_count = 1;
        // As the TAM_SET_* helpers write them: this header's element sizes.
        desc.pass_size = sizeof pass;
        desc.uniform_size = sizeof uniforms[0];
        desc.texture_size = sizeof texture;
        desc.render_target_size = sizeof(tam_render_target_desc);
    }
    std::string error() {
        auto result = validate_description(desc, "p", "p.so");
        EXPECT_FALSE(result.ok());
        return result.ok() ? "" : result.error().message;
    }
};

using PluginDescriptor = DescriptorFixture;

TEST_F(PluginDescriptor, ZeroMeansDefault) {
    auto result = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(result.ok());
    const PassDescription& p = result->passes[0];
    EXPECT_EQ(p.name, "pass0");
    EXPECT_EQ(p.clear, TAM_CLEAR_COLOR_DEPTH);
    EXPECT_EQ(p.depth, TAM_DEPTH_LESS_WRITE);
    EXPECT_EQ(p.blend, TAM_BLEND_OPAQUE);
    EXPECT_EQ(p.cull, TAM_CULL_BACK);
    EXPECT_FALSE(p.clear_color.has_value());
}

// The window's panel reads these; an older plugin (a smaller uniform_size) gets zeros.
TEST_F(PluginDescriptor, WidgetHintsAreReadAndAnOlderUniformSizeLeavesThemZero) {
    uniforms[0].name = "u_tint";
    uniforms[0].type = TAM_TYPE_VEC4;
    uniforms[0].widget_hints = TAM_WIDGET_COLOR | TAM_WIDGET_LOGARITHMIC;
    uniforms[0].widget_step = 0.5f;
    desc.uniforms = uniforms;
    desc.uniform_count = 1;
    auto result = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(result->uniforms[0].widget_hints, TAM_WIDGET_COLOR | TAM_WIDGET_LOGARITHMIC);
    EXPECT_EQ(result->uniforms[0].widget_step, 0.5f);
    desc.uniform_size = TAM_UNIFORM_DESC_V1_SIZE;
    auto v1 = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(v1.ok()) << v1.error().message;
    EXPECT_EQ(v1->uniforms[0].widget_hints, 0u);
    EXPECT_EQ(v1->uniforms[0].widget_step, 0.0f);
}

TEST_F(PluginDescriptor, UnknownWidgetHintsAreRefused) {
    uniforms[0].name = "u_tint";
    uniforms[0].type = TAM_TYPE_VEC4;
    uniforms[0].widget_hints = 1u << 7;
    desc.uniforms = uniforms;
    desc.uniform_count = 1;
    EXPECT_EQ(error(), "plugin 'p': uniforms[0] 'u_tint'.widget_hints: expected TAM_WIDGET_* flags, got 128");
}

TEST_F(PluginDescriptor, NoPasses) {
    desc.pass_count = 0;
    EXPECT_EQ(error(), "plugin 'p': pass_count: expected at least one pass, got 0");
}

TEST_F(PluginDescriptor, NullPassArray) {
    desc.passes = nullptr;
    EXPECT_EQ(error(), "plugin 'p': passes: expected an array of 1 passes, got NULL");
}

TEST_F(PluginDescriptor, MissingVertexShader) {
    pass.vertex_shader = "";
    EXPECT_EQ(error(), "plugin 'p': passes[0].vertex_shader: expected a shader path, got NULL");
}

TEST_F(PluginDescriptor, OutOfRangeEnum) {
    int bogus = 42;
    std::memcpy(&pass.blend, &bogus, sizeof bogus);  // what a buggy C plugin can hand over
    EXPECT_EQ(error(), "plugin 'p': passes[0].blend: expected a tam_blend value, got 42");
}

TEST_F(PluginDescriptor, UniformNeedsIdentifierAndType) {
    uniforms[0].name = "2bad";
    uniforms[0].type = TAM_TYPE_FLOAT;
    desc.uniforms = uniforms;
    desc.uniform_count = 1;
    EXPECT_EQ(error(), "plugin 'p': uniforms[0].name: expected a GLSL identifier, got '2bad'");
    uniforms[0].name = "u_x";
    uniforms[0].type = TAM_TYPE_INVALID;
    EXPECT_EQ(error(), "plugin 'p': uniforms[0] 'u_x'.type: expected a tam_uniform_type, got 0");
}

TEST_F(PluginDescriptor, SemanticMustFitType) {
    uniforms[0] = {};
    uniforms[0].name = "u_model";
    uniforms[0].type = TAM_TYPE_VEC3;
    uniforms[0].semantic = TAM_SEMANTIC_MODEL;
    desc.uniforms = uniforms;
    desc.uniform_count = 1;
    EXPECT_EQ(error(), "plugin 'p': uniforms[0] 'u_model'.semantic: semantic 'model' cannot feed a vec3");
}

TEST_F(PluginDescriptor, DuplicateNames) {
    uniforms[0].name = "u_x";
    uniforms[0].type = TAM_TYPE_FLOAT;
    uniforms[1] = uniforms[0];
    desc.uniforms = uniforms;
    desc.uniform_count = 2;
    EXPECT_EQ(error(), "plugin 'p': uniforms[1] 'u_x'.name: expected a unique name, it is declared twice");
}

TEST_F(PluginDescriptor, DefaultOutsideRange) {
    uniforms[0].name = "u_gain";
    uniforms[0].type = TAM_TYPE_FLOAT;
    uniforms[0].default_value[0] = 5.0f;
    uniforms[0].min_value = 0.0f;
    uniforms[0].max_value = 4.0f;
    desc.uniforms = uniforms;
    desc.uniform_count = 1;
    EXPECT_NE(error().find("'u_gain'.default_value: expected values within [0"), std::string::npos);
}

TEST_F(PluginDescriptor, TextureDefaultImageMustBeKnown) {
    texture.sampler = "tex";
    texture.default_image = "http://example.invalid/x.png";
    desc.textures = &texture;
    desc.texture_count = 1;
    EXPECT_NE(error().find("textures[0] 'tex'.default_image: expected NULL, \"generate:checker\""),
              std::string::npos);
}

TEST_F(PluginDescriptor, TypedGeneratorAndItsDeprecatedStringAgree) {
    texture.sampler = "tex";
    texture.default_generator = TAM_GENERATOR_CHECKER;
    desc.textures = &texture;
    desc.texture_count = 1;
    auto typed = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(typed.ok());
    texture.default_generator = TAM_GENERATOR_NONE;
    texture.default_image = "generate:checker";
    auto spelled = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(spelled.ok());
    EXPECT_EQ(typed->textures[0].default_image, spelled->textures[0].default_image);
    texture.default_generator = TAM_GENERATOR_GRADIENT;  // both: which one was meant?
    EXPECT_NE(error().find("'tex'.default_image: expected NULL when default_generator is set"),
              std::string::npos);
    texture.default_image = nullptr;
    texture.default_generator = TAM_GENERATOR_COUNT_;
    EXPECT_NE(error().find("'tex'.default_generator: expected a tam_generator, got 4"),
              std::string::npos);
    texture.kind = TAM_TEXTURE_CUBE;
    texture.default_generator = TAM_GENERATOR_CHECKER;
    EXPECT_NE(error().find("a cube slot's default image must be TAM_GENERATOR_ENVIRONMENT"),
              std::string::npos);
}

TEST_F(PluginDescriptor, ElementSizeBelowV1IsRefusedAndZeroIsV1) {
    desc.pass_size = TAM_PASS_DESC_V1_SIZE - 8;
    EXPECT_NE(error().find("pass_size: expected 0 or the plugin's sizeof of the element (at least " +
                           std::to_string(TAM_PASS_DESC_V1_SIZE)),
              std::string::npos);
    desc.pass_size = 0;
    EXPECT_TRUE(validate_description(desc, "p", "p.so").ok());
    desc.uniform_size = 3;
    EXPECT_NE(error().find("uniform_size: expected 0"), std::string::npos);
}

TEST_F(PluginDescriptor, FieldsBeyondAV1ElementSizeAreNotRead) {
    texture.sampler = "tex";
    texture.default_generator = TAM_GENERATOR_COUNT_;  // would be refused if it were read
    desc.textures = &texture;
    desc.texture_count = 1;
    desc.texture_size = 0;  // a plugin built before default_generator existed
    auto result = validate_description(desc, "p", "p.so");
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(result->textures[0].default_image, "");
}

TEST_F(PluginDescriptor, V1SizesAreTheSizesV1Shipped) {
    // The frozen sizes must not follow the structs as fields are appended: these are the
    // sizeof values of the v1 header of 2026-12-12 on LP64 (tests/plugin/abi/v1_2026_12_12).
    if constexpr (sizeof(void*) == 8) {
        EXPECT_EQ(TAM_PASS_DESC_V1_SIZE, 72u);
        EXPECT_EQ(TAM_UNIFORM_DESC_V1_SIZE, 96u);
        EXPECT_EQ(TAM_TEXTURE_DESC_V1_SIZE, 40u);
        EXPECT_EQ(TAM_RENDER_TARGET_DESC_V1_SIZE, 24u);
    }
    // Appended fields start past the v1 sizeof, never in its tail padding (plugin.h, "How to
    // append a field"): else a struct_size check could not tell a v1 host from a newer one.
    EXPECT_EQ(TAM_TEXTURE_DESC_V1_SIZE, offsetof(tam_texture_desc, default_generator));
    EXPECT_EQ(TAM_UNIFORM_DESC_V1_SIZE, offsetof(tam_uniform_desc, widget_hints));
    EXPECT_EQ(offsetof(tam_uniform_sink_api, struct_size), sizeof(void*));
    if constexpr (sizeof(void*) == 8) {
        EXPECT_EQ(offsetof(tam_technique_desc, pass_size), 80u);
    }
}

TEST(PluginSemantics, NamesRoundTrip) {
    for (const auto& name : semantic_names()) {
        auto semantic = semantic_from_name(name);
        ASSERT_TRUE(semantic.has_value()) << name;
        EXPECT_EQ(semantic_name(*semantic), name);
    }
    EXPECT_FALSE(semantic_from_name("none").has_value());
    EXPECT_FALSE(semantic_from_name("modle").has_value());
}

}  // namespace
}  // namespace tamarin
