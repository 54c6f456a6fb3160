// Issue 25, gaps 6 and 7 from files: a texture's own stored mip levels (one image per level, a
// DDS file's chain) and 3D textures from a DDS volume or a stack of images, each rendered by
// Tamarin and by a plain GL program uploading the same levels in the same context; the bytes
// must be identical, and each level's or slice's colour is checked where the shader samples it
// at a forced level (textureLod), so a generated chain or a wrong slice order fails. Then the
// samplers that cannot read what they are given, refused at the manifest's line. Every file is
// written here (DDS byte by byte); legacy colour, so a texel is sampled as stored.
//
// [SECTION] Files and the plain GL textures
// [SECTION] A 2D texture's own levels
// [SECTION] 3D textures from files
// [SECTION] Samplers that cannot read what they are given
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <functional>
#include <string>
#include <vector>

#include "conformance_fixture.h"
#include "dds_bytes.h"
#include "plain_gl.h"

namespace tamarin {
namespace {

using namespace testing;
using Rgba = std::array<std::uint8_t, 4>;

// [SECTION] Files and the plain GL textures

// An RGBA8 image, top row first, whose texel (x, y) is `colour(x, y)`.
Image rgba_image(int width, int height, const std::function<Rgba(int, int)>& colour) {
    Image image = make_image(width, height, 4, PixelType::u8, ColorEncoding::srgb);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Rgba c = colour(x, y);
            std::copy(c.begin(), c.end(), image.pixels.begin() + (static_cast<std::ptrdiff_t>(y) * width + x) * 4);
        }
    return image;
}
Image solid(int size, Rgba c) { return rgba_image(size, size, [=](int, int) { return c; }); }

// A chain whose level 0 is top half red, bottom half white (so an upside-down upload shows),
// and whose every other level is one colour of its own, none a mean of level 0.
std::vector<Image> coloured_chain() {
    return {rgba_image(8, 8, [](int, int y) { return y < 4 ? Rgba{255, 0, 0, 255} : Rgba{255, 255, 255, 255}; }),
            solid(4, {0, 200, 0, 255}), solid(2, {0, 0, 180, 255}), solid(1, {200, 100, 50, 255})};
}

// The DDS bytes of `levels` (or of one volume level per entry, `depth` slices at level 0) as
// A8R8G8B8, which stores each texel's B, G, R, A.
std::string bgra_dds(const std::vector<Image>& levels, std::uint32_t depth = 0) {
    DdsHeader h;
    h.width = static_cast<std::uint32_t>(levels[0].width);
    h.height = static_cast<std::uint32_t>(levels[0].height) / std::max(depth, 1u);
    h.depth = depth;
    h.mip_count = static_cast<std::uint32_t>(levels.size());
    std::vector<std::uint8_t> texels;
    for (const Image& level : levels)
        for (std::size_t t = 0; t < level.pixels.size(); t += 4)
            for (const std::size_t c : {2, 1, 0, 3}) texels.push_back(level.pixels[t + c]);
    return dds_file(h, texels);
}

// `image` with each slice of `rows` rows upside down: GL's first row is t = 0, a picture's
// bottom, so a plain program uploads a picture this way.
std::vector<std::uint8_t> bottom_up(const Image& image, int rows) {
    std::vector<std::uint8_t> out(image.pixels.size());
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    for (int y = 0; y < image.height; ++y) {
        const int slice = y / rows, in_slice = y % rows;
        std::copy_n(&image.pixels[static_cast<std::size_t>(y) * row], row,
                    &out[static_cast<std::size_t>(slice * rows + rows - 1 - in_slice) * row]);
    }
    return out;
}

// A texture of `levels` on unit 0, uploaded level by level with glTexImage2D / glTexImage3D
// (depth: level 0's slices, 0 for 2D) and GL_TEXTURE_MAX_LEVEL at the last, then `parameters`.
GLuint plain_texture(const std::vector<Image>& levels, int depth, const std::function<void(GLenum)>& parameters) {
    const GLenum target = depth ? GL_TEXTURE_3D : GL_TEXTURE_2D;
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(target, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t level = 0; level < levels.size(); ++level) {
        const int slices = depth ? std::max(1, depth >> level) : 1, rows = levels[level].height / slices;
        const auto texels = bottom_up(levels[level], rows);
        if (depth)
            glTexImage3D(target, static_cast<GLint>(level), GL_RGBA8, levels[level].width, rows, slices, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, texels.data());
        else
            glTexImage2D(target, static_cast<GLint>(level), GL_RGBA8, levels[level].width, rows, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, texels.data());
    }
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels.size()) - 1);
    parameters(target);
    return texture;
}

std::function<void(GLenum)> filters(GLenum min, GLenum mag) {
    return [=](GLenum target) {
        glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min));
        glTexParameteri(target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag));
    };
}

const char* k_lod_frag = R"(#version 330 core
uniform sampler2D t;
uniform float u_lod;
in vec2 v_uv;
out vec4 colour;
void main() { colour = textureLod(t, v_uv, u_lod); }
)";

const char* k_volume_frag = R"(#version 330 core
uniform sampler3D volume;
uniform float u_r;
uniform float u_lod;
in vec2 v_uv;
out vec4 colour;
void main() { colour = textureLod(volume, vec3(v_uv, u_r), u_lod); }
)";

class TextureFiles : public CoreProfile {
protected:
    // The frame of `fragment` sampling `texture` (a manifest entry) with `uniforms` set.
    Image tamarin(const std::string& texture, const std::string& uniforms, const char* fragment) {
        return render(pass_manifest(k_clip_quad, "uniforms = { " + uniforms + " }\ntextures = { " + texture + " }\n"),
                      {{"p.vert", k_array_vert}, {"p.frag", fragment}});
    }
    // The same draw by a plain program, `texture` bound on unit 0.
    static Image plain(const char* fragment, const std::vector<std::pair<const char*, float>>& uniforms,
                       const std::function<GLuint()>& texture) {
        PlainGl gl(k_size, k_size, k_clear);
        gl.use_program(k_array_vert, fragment, {{0, "a_position"}});
        for (const auto& [name, value] : uniforms) glUniform1f(gl.uniform(name), value);
        const GLuint name = texture();
        gl.attribute(0, 2, {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1});
        glDrawArrays(GL_TRIANGLES, 0, 6);
        Image image = gl.read();
        glDeleteTextures(1, &name);
        return image;
    }
    // An RGBA image's texel as the RGB bytes a legacy-colour frame shows of it.
    static std::array<int, 3> texel(const Image& image, int x, int y) {
        const std::size_t p = (static_cast<std::size_t>(y) * image.width + x) * 4;
        return {image.pixels[p], image.pixels[p + 1], image.pixels[p + 2]};
    }
    // Level `lod` of `chain` at a forced LOD, nearest within the level, by a plain program.
    static Image plain_level(const std::vector<Image>& chain, int lod) {
        return plain(k_lod_frag, {{"u_lod", static_cast<float>(lod)}}, [&] {
            return plain_texture(chain, 0, filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST));
        });
    }
    // Each level at its own forced LOD: Tamarin's frame is plain GL's, and it is that level's
    // colour (a generated chain would give a mean of level 0 instead).
    void expect_levels_sampled(const std::string& entry, const std::vector<Image>& chain) {
        for (int lod = 0; lod < static_cast<int>(chain.size()); ++lod) {
            SCOPED_TRACE("lod " + std::to_string(lod));
            const Image frame = tamarin(entry, "u_lod = " + std::to_string(lod), k_lod_frag);
            ASSERT_FALSE(frame.empty()) << report();
            EXPECT_EQ(differing_bytes(frame, plain_level(chain, lod)), 0u);
            if (lod == 0) {
                EXPECT_EQ(pixel(frame, 16, 2), (std::array<int, 3>{255, 0, 0})) << "the picture's top row at t = 1";
                EXPECT_EQ(pixel(frame, 16, 29), (std::array<int, 3>{255, 255, 255}));
            } else {
                const std::uint8_t* c = chain[static_cast<std::size_t>(lod)].pixels.data();
                EXPECT_EQ(pixel(frame, 16, 16), (std::array<int, 3>{c[0], c[1], c[2]}));
            }
        }
    }
    void write_png(const std::string& name, const Image& image) {
        ASSERT_TRUE(save_image(image, m_folder.path() / name).ok());
    }
};

// [SECTION] A 2D texture's own levels

TEST_F(TextureFiles, OneImageFilePerLevelIsSampledAsThoseLevels) {
    const auto chain = coloured_chain();
    for (std::size_t level = 0; level < chain.size(); ++level) write_png("mip/wood_" + std::to_string(level) + ".png", chain[level]);
    const std::string filter = ", filter = \"nearest_mipmap_nearest\"";
    expect_levels_sampled("t = { levels = [\"mip/wood_0.png\", \"mip/wood_1.png\", \"mip/wood_2.png\", \"mip/wood_3.png\"]" +
                              filter + " }",
                          chain);
    expect_levels_sampled("t = { levels = \"mip/wood_*.png\"" + filter + " }", chain);
}

TEST_F(TextureFiles, ADdsFilesStoredChainIsSampledAsItsLevels) {
    const auto chain = coloured_chain();
    m_folder.write("wood.dds", bgra_dds(chain));
    expect_levels_sampled("t = { file = \"wood.dds\", filter = \"nearest_mipmap_nearest\" }", chain);
}

TEST_F(TextureFiles, APartialChainIsSampledAtItsLastLevelBeyondIt) {
    const auto chain = coloured_chain();
    const std::vector<Image> two(chain.begin(), chain.begin() + 2);
    m_folder.write("two.dds", bgra_dds(two));
    const Image frame = tamarin("t = { file = \"two.dds\", filter = \"nearest_mipmap_nearest\" }", "u_lod = 3", k_lod_frag);
    ASSERT_FALSE(frame.empty()) << report();
    EXPECT_EQ(differing_bytes(frame, plain_level(two, 3)), 0u);
    EXPECT_EQ(pixel(frame, 16, 16), (std::array<int, 3>{0, 200, 0}));
}

TEST_F(TextureFiles, ALevelOfTheWrongSizeOrAShortDdsIsAnErrorNamingTheFile) {
    const auto chain = coloured_chain();
    write_png("a0.png", chain[0]);
    write_png("a1.png", chain[2]);  // 2x2 where level 1 of an 8x8 is 4x4
    EXPECT_TRUE(tamarin("t = { levels = [\"a0.png\", \"a1.png\"] }", "u_lod = 0", k_lod_frag).empty());
    EXPECT_TRUE(reported(Severity::error, (m_folder.path() / "a1.png").string() +
                                              ": error: mip level 1 'a1.png' is 2x2 with 4 channels; level 0 is 8x8, so "
                                              "level 1 must be 4x4"))
        << report();
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:10:14: error: texture 't': ")) << report();

    std::string cut = bgra_dds(chain);
    cut.resize(cut.size() - 3);
    m_folder.write("cut.dds", cut);
    EXPECT_TRUE(tamarin("t = { file = \"cut.dds\" }", "u_lod = 0", k_lod_frag).empty());
    EXPECT_TRUE(reported(Severity::error, (m_folder.path() / "cut.dds").string() +
                                              ": error: corrupt DDS file: truncated: level 3 (1x1) needs 4 bytes"))
        << report();
}

// [SECTION] 3D textures from files

// A 4 × 4 × 4 volume whose level 0 texels are all different (slice z, row y, column x), then
// levels 1 (2 × 2 × 2) and 2 (1 × 1 × 1) of one colour each.
std::vector<Image> volume_chain() {
    return {rgba_image(4, 16, [](int x, int y) {
                return Rgba{static_cast<std::uint8_t>(40 + 50 * x), static_cast<std::uint8_t>(20 + 15 * y),
                            static_cast<std::uint8_t>(y / 4 * 60), 255};
            }),
            rgba_image(2, 4, [](int, int) { return Rgba{10, 250, 90, 255}; }),
            rgba_image(1, 1, [](int, int) { return Rgba{250, 30, 160, 255}; })};
}

class VolumeFiles : public TextureFiles {
protected:
    static Image plain_volume(const std::vector<Image>& levels, int depth, float r, float lod,
                              const std::function<void(GLenum)>& parameters) {
        return plain(k_volume_frag, {{"u_r", r}, {"u_lod", lod}}, [&] { return plain_texture(levels, depth, parameters); });
    }
    Image volume(const std::string& entry, double r, double lod) {
        return tamarin(entry, "u_r = " + std::to_string(r) + ", u_lod = " + std::to_string(lod), k_volume_frag);
    }
    // At r = (z + 0.5) / 4, nearest: the frame shows slice z, each 8 × 8 block of pixels one
    // texel, the picture's top row at the top.
    void expect_slices(const std::string& entry, const Image& level0) {
        for (int z = 0; z < 4; ++z) {
            SCOPED_TRACE("slice " + std::to_string(z));
            const Image frame = volume(entry, (z + 0.5) / 4.0, 0.0);
            ASSERT_FALSE(frame.empty()) << report();
            EXPECT_EQ(differing_bytes(frame, plain_volume({level0}, 4, static_cast<float>((z + 0.5) / 4.0), 0.0f,
                                                          filters(GL_NEAREST, GL_NEAREST))),
                      0u);
            for (const auto& [x, y] : {std::pair{1, 1}, {13, 22}, {30, 30}})
                EXPECT_EQ(pixel(frame, x, y), texel(level0, x / 8, z * 4 + y / 8)) << x << ", " << y;
        }
    }
};

TEST_F(VolumeFiles, ADdsVolumesSlicesAndStoredLevelsSampleAsPlainGl) {
    const auto chain = volume_chain();
    m_folder.write("v.dds", bgra_dds(chain, 4));
    expect_slices("volume = { volume = \"v.dds\", filter = \"nearest\" }", chain[0]);
    // The stored levels at forced LODs, each its own colour.
    for (const int lod : {1, 2}) {
        const Image frame = volume("volume = { volume = \"v.dds\", filter = \"nearest_mipmap_nearest\" }", 0.5, lod);
        ASSERT_FALSE(frame.empty()) << report();
        EXPECT_EQ(differing_bytes(frame, plain_volume(chain, 4, 0.5f, static_cast<float>(lod),
                                                      filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST))),
                  0u);
        EXPECT_EQ(pixel(frame, 16, 16), texel(chain[static_cast<std::size_t>(lod)], 0, 0)) << lod;
    }
}

TEST_F(VolumeFiles, AStackOfImagesIsAVolumeWithThe3DFiltersAndWraps) {
    const auto chain = volume_chain();
    for (int z = 0; z < 4; ++z) {
        Image slice = make_image(4, 4, 4, PixelType::u8, ColorEncoding::srgb);
        std::copy_n(chain[0].pixels.begin() + z * 64, 64, slice.pixels.begin());
        write_png("ct/z_" + std::to_string(z + 1) + ".png", slice);  // numbered from 1, as scanners do
    }
    expect_slices("volume = { slices = \"ct/z_*.png\", filter = \"nearest\" }", chain[0]);
    // Filtered across slices near r = 0, where repeat on r blends slice 3 into slice 0 and clamp
    // and mirror do not (the chain generated below level 0 is the driver's, as plain GL's).
    for (const auto& [wrap, gl_wrap] : {std::pair{"clamp", GL_CLAMP_TO_EDGE}, {"repeat", GL_REPEAT}, {"mirror", GL_MIRRORED_REPEAT}}) {
        SCOPED_TRACE(wrap);
        const Image frame = volume(std::string("volume = { slices = \"ct/z_*.png\", wrap = [\"clamp\", \"clamp\", \"") + wrap +
                                       "\"] }",
                                   0.02, 0.0);
        ASSERT_FALSE(frame.empty()) << report();
        const GLint r_wrap = gl_wrap;
        EXPECT_EQ(differing_bytes(frame, plain_volume({chain[0]}, 4, 0.02f, 0.0f, [&](GLenum target) {
                                      glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 1000);
                                      glGenerateMipmap(target);
                                      filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR)(target);
                                      glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
                                      glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
                                      glTexParameteri(target, GL_TEXTURE_WRAP_R, r_wrap);
                                  })),
                  0u);
    }
    const Image clamped = volume("volume = { slices = \"ct/z_*.png\", wrap = \"clamp\" }", 0.02, 0.0);
    const Image repeated = volume("volume = { slices = \"ct/z_*.png\", wrap = \"repeat\" }", 0.02, 0.0);
    EXPECT_GT(differing_bytes(clamped, repeated), 0u) << "r's wrap reaches the texture";
}

TEST_F(VolumeFiles, SlicesThatDifferAndA2DFileAsAVolumeAreErrorsNamingTheFile) {
    write_png("s/a_0.png", solid(4, {1, 2, 3, 255}));
    write_png("s/a_1.png", solid(2, {1, 2, 3, 255}));
    EXPECT_TRUE(volume("volume = { slices = \"s/a_*.png\" }", 0.5, 0.0).empty());
    EXPECT_TRUE(reported(Severity::error, (m_folder.path() / "s/a_1.png").string() +
                                              ": error: slice 1 'a_1.png' is 2x2 with 4 channels; every slice must be as "
                                              "the first, 4x4 with 4"))
        << report();
    m_folder.write("flat.dds", bgra_dds(coloured_chain()));
    EXPECT_TRUE(volume("volume = { volume = \"flat.dds\" }", 0.5, 0.0).empty());
    EXPECT_TRUE(reported(Severity::error, "'flat.dds' is not a DDS volume")) << report();
    m_folder.write("v.dds", bgra_dds(volume_chain(), 4));
    EXPECT_TRUE(tamarin("t = { file = \"v.dds\" }", "u_lod = 0", k_lod_frag).empty());
    EXPECT_TRUE(reported(Severity::error, "'v.dds' is a 3D volume; bind it as { volume = \"v.dds\" } to a sampler3D"))
        << report();
}

// [SECTION] Samplers that cannot read what they are given

TEST_F(TextureFiles, ASamplerOfAnotherTargetIsRefusedAtItsLineNamingBothTypes) {
    // A sampler3D reading a 2D render target: GL would sample an incomplete texture, black.
    const std::string manifest =
        "[scene]\nclear_color = [0, 0, 0, 1]\n" + std::string(k_clip_quad) +
        "[[technique]]\nname = \"t\"\ncolor = \"legacy\"\nuniforms = { u_r = 0.5, u_lod = 0 }\n"
        "[[technique.target]]\nname = \"flat\"\nsize = [4, 4]\n"
        "[[technique.pass]]\nvertex = \"p.vert\"\nfragment = \"fill.frag\"\ntarget = \"flat\"\ndepth = \"off\"\n"
        "[[technique.pass]]\nvertex = \"p.vert\"\nfragment = \"p.frag\"\ndepth = \"off\"\nsamplers = { volume = \"flat\" }\n";
    const char* fill = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    EXPECT_TRUE(render(manifest, {{"p.vert", k_array_vert}, {"p.frag", k_volume_frag}, {"fill.frag", fill}}).empty());
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:21:23: error: sampler 'volume' of pass 'pass1'")) << report();
    EXPECT_TRUE(reported(Severity::error, "is a sampler3D in") && reported(Severity::error, "but render target 'flat' is 2D; "
                                                                                            "a sampler3D takes a volume"))
        << report();

    const auto refused = [&](const char* declaration, const char* lookup, const std::string& texture) {
        const std::string frag = std::string("#version 330 core\nuniform ") + declaration +
                                 " t;\nin vec2 v_uv;\nout vec4 colour;\nvoid main() { colour = vec4(" + lookup + "); }\n";
        return render(pass_manifest(k_clip_quad, "textures = { t = " + texture + " }\n"),
                      {{"p.vert", k_array_vert}, {"p.frag", frag}})
            .empty();
    };
    EXPECT_TRUE(refused("sampler2DArray", "texture(t, vec3(v_uv, 0.0))", "{ generate = \"checker\" }"));
    EXPECT_TRUE(reported(Severity::error, "sampler 't' is a sampler2DArray in")) << report();
    EXPECT_TRUE(reported(Severity::error, "is a 2D image; Tamarin makes 2D, cube and 3D textures only")) << report();
    EXPECT_TRUE(reported(Severity::error, "workspace.toml:9:14:")) << report();
    EXPECT_TRUE(refused("isampler2D", "texture(t, v_uv)", "{ generate = \"checker\" }"));
    EXPECT_TRUE(reported(Severity::error, "sampler 't' is a isampler2D in")) << report();
    EXPECT_TRUE(reported(Severity::error, "an integer sampler reads integer texels")) << report();
    EXPECT_TRUE(refused("sampler2D", "texture(t, v_uv)", "{ generate = \"noise\", size = 4 }"));
    EXPECT_TRUE(reported(Severity::error, "is a 3D volume; a sampler2D takes a 2D image")) << report();
}

}  // namespace
}  // namespace tamarin
