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
