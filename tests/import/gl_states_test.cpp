// RenderMonkey's RmState values as a workspace names them, with every state Tamarin cannot
// apply reported at its line.
#include <gtest/gtest.h>

#include <bit>

#include "import/gl_states.h"

using namespace tamarin;
using namespace tamarin::import;

TEST(GlStates, PassStatesBecomeNamedCullDepthBlendAndPolygonSettings) {
    std::vector<StateValue> states = {
        {"GL_CULL_FACE", 0x0B44, 1, 10},      {"GL_CULL_FACE_MODE", 0x0B45, 0x0404, 11},
        {"GL_DEPTH_WRITEMASK", 0x0B72, 0, 12}, {"GL_DEPTH_FUNC", 0x0B74, 0x0203, 13},
        {"GL_BLEND", 0x0BE2, 1, 14},           {"GL_BLEND_SRC", 0x0BE1, 0x0302, 15},
        {"GL_BLEND_DST", 0x0BE0, 0x0303, 16},  {"GL_POLYGON_MODE", 0x0B40, 0x1B01, 17},
        {"GL_LINE_WIDTH", 0x0B21, std::bit_cast<uint32_t>(2.5f), 18},
    };
    Diagnostics notes;
    auto pass = translate_pass_states(states, "a.rfx", notes);
    EXPECT_TRUE(notes.empty());
    EXPECT_EQ(pass.cull, true);
    EXPECT_EQ(pass.cull_face, "front");
    EXPECT_EQ(pass.depth_write, false);
    EXPECT_EQ(pass.depth_function, "lequal");
    EXPECT_EQ(pass.blend_source, "src_alpha");
    EXPECT_EQ(pass.blend_destination, "one_minus_src_alpha");
    EXPECT_EQ(pass.polygon, "line");
    EXPECT_EQ(pass.line_width, 2.5);
    EXPECT_FALSE(pass.depth_test.has_value());  // not written: GL's default stays
}

TEST(GlStates, UnknownStatesAndInvalidValuesAreWarningsAtTheirLines) {
    Diagnostics notes;
    translate_pass_states({{"GL_FOG", 0x0B60, 1, 21}, {"GL_DEPTH_FUNC", 0x0B74, 0x9999, 22}}, "a.rfx", notes);
    ASSERT_EQ(notes.items().size(), 2u);
    EXPECT_EQ(notes.items()[0].line, 21);
    EXPECT_NE(notes.items()[0].message.find("GL_FOG"), std::string::npos);
    EXPECT_EQ(notes.items()[1].line, 22);
    EXPECT_NE(notes.items()[1].message.find("0x9999"), std::string::npos);
    EXPECT_EQ(notes.items()[1].file, "a.rfx");
}

TEST(GlStates, SamplerStatesReadFiltersPerAxisWrapAndAnisotropyFromItsIeeeBits) {
    Diagnostics notes;
    auto sampler = translate_sampler_states({{"GL_TEXTURE_MIN_FILTER", 0x2801, 0x2703, 1},
                                             {"GL_TEXTURE_WRAP_S", 0x2802, 0x812F, 2},
                                             {"GL_TEXTURE_WRAP_T", 0x2803, 0x8370, 3},
                                             {"GL_TEXTURE_MAX_ANISOTROPY_EXT", 0x84FE, std::bit_cast<uint32_t>(8.0f), 4},
                                             {"GL_TEXTURE_LOD_BIAS", 0x8501, std::bit_cast<uint32_t>(-0.5f), 5}},
                                            "a.rfx", notes);
    EXPECT_TRUE(notes.empty());
    EXPECT_EQ(sampler.filter, "anisotropic");
    EXPECT_EQ(sampler.anisotropy, 8.0);
    EXPECT_EQ(sampler.wrap_s, "clamp");
    EXPECT_EQ(sampler.wrap_t, "mirror");
    EXPECT_EQ(sampler.lod_bias, -0.5);
    EXPECT_EQ(filter_name(0x2600, 0x2600), "nearest");
    EXPECT_EQ(filter_name(0x2601, 0x2601), "bilinear");
}

// What RenderMonkey writes: its own state numbers (GL_CullMode = 8, GL_PolyFrontMode = 28 …)
// and 1-based value lists (cull 1 none, 2 front, 3 back; functions NEVER = 1 … ALWAYS = 8;
// factors ZERO = 1 … SRC_ALPHA_SATURATE = 15), floats as IEEE bits.
TEST(GlStates, RenderMonkeysOwnStateNumbersAndValueListsAreRead) {
    std::vector<StateValue> states = {
        {"GL_CullMode", 8, 2, 1},          {"GL_FrontFace", 7, 2, 2},      {"GL_PolyFrontMode", 28, 2, 3},
        {"GL_PolyBackMode", 29, 2, 4},     {"GL_LineWidth", 26, std::bit_cast<uint32_t>(3.0f), 5},
        {"GL_DepthEnable", 44, 1, 6},      {"GL_DepthFunction", 45, 4, 7}, {"GL_WriteMaskDepth", 54, 0, 8},
        {"GL_BlendEnable", 46, 1, 9},      {"GL_BlendSourceRGB", 48, 7, 10}, {"GL_BlendDestRGB", 49, 8, 11},
        {"GL_BlendEquation", 52, 3, 12},   {"GL_AlphaEnable", 41, 1, 13},  {"GL_AlphaFunction", 42, 5, 14},
        {"GL_AlphaReference", 43, std::bit_cast<uint32_t>(0.5f), 15},
    };
    Diagnostics notes;
    auto pass = translate_pass_states(states, "a.rfx", notes);
    EXPECT_TRUE(notes.empty()) << (notes.empty() ? "" : notes.items()[0].message);
    EXPECT_EQ(pass.cull, true);
    EXPECT_EQ(pass.cull_face, "front");
    EXPECT_EQ(pass.front_face, "cw");
    EXPECT_EQ(pass.polygon, "line");
    EXPECT_EQ(pass.line_width, 3.0);
    EXPECT_EQ(pass.depth_test, true);
    EXPECT_EQ(pass.depth_function, "lequal");
    EXPECT_EQ(pass.depth_write, false);
    EXPECT_EQ(pass.blend, true);
    EXPECT_EQ(pass.blend_source, "src_alpha");
    EXPECT_EQ(pass.blend_destination, "one_minus_src_alpha");
    EXPECT_EQ(pass.blend_equation, "reverse_subtract");
    EXPECT_EQ(pass.alpha_function, "greater");
    EXPECT_EQ(pass.alpha_reference, 0.5);

    Diagnostics none_notes;
    auto none = translate_pass_states({{"GL_CullMode", 8, 1, 1}, {"GL_LineWidth", 26, 2, 2}}, "a.rfx", none_notes);
    EXPECT_EQ(none.cull, false);
    EXPECT_EQ(none.line_width, 2.0);  // written as the integer: no float has those bits
    EXPECT_TRUE(none_notes.empty());

    Diagnostics fog_notes;
    translate_pass_states({{"", 21, 2, 31}, {"GL_CullMode", 8, 9, 32}, {"GL_PolyBackMode", 29, 3, 33},
                           {"GL_PolyFrontMode", 28, 2, 34}},
                          "a.rfx", fog_notes);
    ASSERT_EQ(fog_notes.items().size(), 3u);
    EXPECT_NE(fog_notes.items()[0].message.find("GL_FogMode (RenderMonkey state 21)"), std::string::npos);
    EXPECT_EQ(fog_notes.items()[1].line, 32);
    EXPECT_NE(fog_notes.items()[1].message.find("has value 9"), std::string::npos);
    EXPECT_NE(fog_notes.items()[2].message.find("back faces' polygon mode fill differs from line"), std::string::npos);
}

TEST(GlStates, RenderMonkeysTextureStateNumbersGiveFilterWrapAndBias) {
    Diagnostics notes;
    // GL_TEXTURE_MIN_FILTER = 4 (0 nearest … 6 linear_mipmap_linear), wraps 1 clamp … 5 mirror.
    auto sampler = translate_sampler_states({{"GL_TEXTURE_MIN_FILTER", 4, 0, 1},
                                             {"GL_TEXTURE_MAG_FILTER", 5, 0, 2},
                                             {"GL_TEXTURE_WRAP_S", 1, 2, 3},
                                             {"GL_TEXTURE_WRAP_T", 2, 5, 4},
                                             {"GL_TEXTURE_LOD_BIAS", 12, std::bit_cast<uint32_t>(-1.0f), 5}},
                                            "a.rfx", notes);
    EXPECT_TRUE(notes.empty()) << (notes.empty() ? "" : notes.items()[0].message);
    EXPECT_EQ(sampler.filter, "nearest");
    EXPECT_EQ(sampler.wrap_s, "clamp");
    EXPECT_EQ(sampler.wrap_t, "mirror");
    EXPECT_EQ(sampler.lod_bias, -1.0);
    Diagnostics trilinear_notes;
    EXPECT_EQ(translate_sampler_states({{"", 4, 6, 1}}, "a.rfx", trilinear_notes).filter, "trilinear");
    Diagnostics bad;
    translate_sampler_states({{"", 4, 2, 7}, {"", 6, 0, 8}}, "a.rfx", bad);
    ASSERT_EQ(bad.items().size(), 2u);  // filter 2 is no filter; the border colour is not applied
    EXPECT_EQ(bad.items()[0].line, 7);
    EXPECT_EQ(bad.items()[1].line, 8);
}
