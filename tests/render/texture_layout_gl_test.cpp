// Textures in the layouts and with the sampler state people's assets come with: a single-file
// DDS cube map (as RenderMonkey's samples ship them) against the same six faces as files, per-axis
// wrap and RenderMonkey's upper-left origin (flip_y), LOD bias and the anisotropy degree; and the
// frame's alpha written out when the workspace asks for it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

#include "headless_gl.h"
#include "render/texture_library.h"
#include "render/workspace_renderer.h"
#include "temp_folder.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr int k_face = 8;

// Face f's texel (x, y), distinct per face and position.
std::array<std::uint8_t, 4> face_texel(int f, int x, int y) {
    return {static_cast<std::uint8_t>(f * 40 + 15), static_cast<std::uint8_t>(x * 30), static_cast<std::uint8_t>(y * 30),
            255};
}

Image face_image(int f) {
    Image image = make_image(k_face, k_face, 4, PixelType::u8, ColorEncoding::srgb);
    for (int y = 0; y < k_face; ++y)
        for (int x = 0; x < k_face; ++x) {
            const auto t = face_texel(f, x, y);
            std::memcpy(&image.pixels[static_cast<std::size_t>((y * k_face + x) * 4)], t.data(), 4);
        }
    return image;
}

// An uncompressed 32-bit DDS cube map, as DirectX writes one: the 128-byte header, then each
// face present (DDSCAPS2 bits, +X first) top row first, texels as B, G, R, A bytes.
void write_dds_cube(const fs::path& file, std::uint32_t face_bits = 0xfc00) {
    std::vector<std::uint32_t> h(32, 0);
    h[0] = 0x20534444;                         // "DDS "
    h[1] = 124;                                // header size
    h[2] = 0x1 | 0x2 | 0x4 | 0x8 | 0x1000;     // caps, height, width, pitch, pixel format
    h[3] = k_face;
    h[4] = k_face;
    h[5] = k_face * 4;                         // pitch
    h[7] = 1;                                  // mip levels
    h[19] = 32;                                // pixel format size
    h[20] = 0x41;                              // RGB + alpha
    h[22] = 32;
    h[23] = 0x00ff0000, h[24] = 0x0000ff00, h[25] = 0x000000ff, h[26] = 0xff000000;
    h[27] = 0x1000 | 0x8;                      // texture, complex
    h[28] = 0x200 | face_bits;                 // cube map and its faces
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(h.data()), 128);
    for (int f = 0; f < 6; ++f) {
        if (!(face_bits & (0x400u << f))) continue;
        for (int y = 0; y < k_face; ++y)
            for (int x = 0; x < k_face; ++x) {
                const auto t = face_texel(f, x, y);
                const char bgra[4] = {static_cast<char>(t[2]), static_cast<char>(t[1]), static_cast<char>(t[0]),
                                      static_cast<char>(t[3])};
                out.write(bgra, 4);
            }
    }
}

const char* k_fullscreen_vert = R"(#version 450 core
in vec3 a_position;
void main() { gl_Position = vec4(a_position.xy, 0.0, 1.0); }
)";

class TextureLayout : public testing::HeadlessGl {
protected:
    std::unique_ptr<WorkspaceRenderer> build(const std::string& body, int side = 64,
                                             FramePrecision precision = FramePrecision::srgb8) {
        m_folder.write("workspace.toml", body + "[replay]\nsize = [" + std::to_string(side) + ", " + std::to_string(side) + "]\n");
        auto workspace = load_workspace(m_folder.path());
        EXPECT_TRUE(workspace.ok()) << (workspace.ok() ? "" : format_diagnostic(workspace.error()));
        if (!workspace) return nullptr;
        auto plan = plan_workspace(std::move(*workspace), m_plugins, ShaderLibrary::default_library(), "");
        EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : format_diagnostic(plan.error()));
        if (!plan) return nullptr;
        auto renderer = WorkspaceRenderer::create(std::move(*plan), side, side, precision, m_report);
        for (const auto& d : m_report) ADD_FAILURE_AT(__FILE__, __LINE__) << format_diagnostic(d);
        return renderer;
    }
    // A technique of one fullscreen pass, without a plugin.
    static std::string fullscreen(const std::string& name, const std::string& fragment, const std::string& textures = "") {
        return "[[technique]]\nname = \"" + name + "\"\n[[technique.pass]]\nname = \"p\"\nvertex = \"fs.vert\"\n"
               "fragment = \"" + fragment + "\"\ngeometry = \"fullscreen\"\n" +
               (textures.empty() ? "" : "[technique.textures]\n" + textures + "\n");
    }
    static std::array<int, 4> pixel(const Image& image, int x, int y) {
        std::array<int, 4> out{0, 0, 0, 255};
        for (int c = 0; c < image.channels; ++c)
            out[static_cast<std::size_t>(c)] = image.pixels[static_cast<std::size_t>((y * image.width + x) * image.channels + c)];
        return out;
    }
    testing::TempFolder m_folder{"tamarin_texture_layout_"};
    PluginRegistry m_plugins{{fs::path(TAMARIN_PLUGIN_DIR)}, nullptr};
    Diagnostics m_report;
};

// ---- DDS cube maps ----

TEST_F(TextureLayout, ADdsCubeMapHoldsTheSameTexelsAsItsSixFaceFiles) {
    write_dds_cube(m_folder.path() / "env.dds");
    static const char* names[6] = {"posx", "negx", "posy", "negy", "posz", "negz"};
    TextureSource faces, dds;
    texture_origin::Faces six;
    for (int f = 0; f < 6; ++f) {
        const fs::path file = m_folder.path() / "faces" / (std::string(names[f]) + ".png");
        ASSERT_TRUE(save_image(face_image(f), file).ok());
        six.faces.push_back(file);
    }
    faces.origin = six;
    dds.origin = texture_origin::CubeFile{m_folder.path() / "env.dds"};
    auto from_faces = load_cube_source(faces);
    auto from_dds = load_cube_source(dds);
    ASSERT_TRUE(from_faces.ok()) << format_diagnostic(from_faces.error());
    ASSERT_TRUE(from_dds.ok()) << format_diagnostic(from_dds.error());
    for (int f = 0; f < 6; ++f) {
        const Image& a = from_dds->faces[static_cast<std::size_t>(f)];
        const Image& b = from_faces->faces[static_cast<std::size_t>(f)];
        ASSERT_EQ(a.width, k_face) << "face " << f;
        EXPECT_EQ(a.channels, b.channels) << "face " << f;
        EXPECT_EQ(a.encoding, b.encoding) << "face " << f;  // 8-bit colour: sRGB, as the PNGs
        EXPECT_EQ(a.pixels, b.pixels) << "face " << cube_face_name(f);
    }
}

TEST_F(TextureLayout, ADdsCubeMapDrawsAsTheFacesFolderDoes) {
    write_dds_cube(m_folder.path() / "env.dds");
    static const char* names[6] = {"rt", "lf", "up", "dn", "ft", "bk"};
    for (int f = 0; f < 6; ++f)
        ASSERT_TRUE(save_image(face_image(f), m_folder.path() / "sky" / (std::string("env_") + names[f] + ".png")).ok());
    m_folder.write("fs.vert", k_fullscreen_vert);
    // Every pixel looks along its own direction, so all six faces reach the frame.
    m_folder.write("env.frag", R"(#version 450 core
uniform samplerCube env;
out vec4 colour;
void main() {
    vec2 p = gl_FragCoord.xy / 32.0 - 1.0;
    vec3 d = vec3(cos(p.x * 3.14159), p.y * 2.0, sin(p.x * 3.14159));
    colour = textureLod(env, d, 0.0);
}
)");
    auto renderer = build(fullscreen("dds", "env.frag", "env = { cube = \"env.dds\", filter = \"nearest\" }") +
                          fullscreen("folder", "env.frag", "env = { cube = \"sky/\", filter = \"nearest\" }"));
    ASSERT_NE(renderer, nullptr);
    auto dds = renderer->render_image(0, {});
    auto folder = renderer->render_image(1, {});
    ASSERT_TRUE(dds.ok() && folder.ok());
    auto same = compare_images(*dds, *folder, 0.0);
    ASSERT_TRUE(same.ok());
    EXPECT_EQ(same->failing_pixels, 0u) << "max error " << same->max_error * 255.0 << "/255";
    // Not two blank frames: the red channel carries each face's index.
    std::set<int> reds;
    for (int y = 0; y < 64; y += 4)
        for (int x = 0; x < 64; x += 4) reds.insert(pixel(*dds, x, y)[0]);
    EXPECT_GE(reds.size(), 5u);
}

TEST_F(TextureLayout, ADdsCubeMapWithoutAFaceNamesTheFace) {
    write_dds_cube(m_folder.path() / "five.dds", 0xfc00 & ~0x8000u);  // no -Z
    TextureSource dds;
    dds.origin = texture_origin::CubeFile{m_folder.path() / "five.dds"};
    auto cube = load_cube_source(dds);
    ASSERT_FALSE(cube.ok());
    EXPECT_NE(cube.error().message.find("no -z"), std::string::npos) << format_diagnostic(cube.error());
    EXPECT_EQ(cube.error().file, (m_folder.path() / "five.dds").string());
    // Bound to a 2D slot, a cube map says how to bind it.
    write_dds_cube(m_folder.path() / "env.dds");
    TextureSource flat;
    flat.origin = texture_origin::File{m_folder.path() / "env.dds"};
    auto image = load_image_source(flat);
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find("is a cube map; bind it as { cube = \"env.dds\" }"), std::string::npos)
        << format_diagnostic(image.error());
}

// ---- Sampler state ----

TEST_F(TextureLayout, WrapPerAxisAndFlipY) {
    // 2×2, stored top row first: red, green / blue, white. Sampled at (1.25, 1.25): repeat
    // lands on (0.25, 0.25), clamp on the edge; t = 0.25 is the bottom row unless flip_y puts
    // the stored first row at t = 0.
    Image quad = make_image(2, 2, 3, PixelType::u8, ColorEncoding::srgb);
    const std::uint8_t texels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    std::memcpy(quad.pixels.data(), texels, sizeof texels);
    ASSERT_TRUE(save_image(quad, m_folder.path() / "quad.png").ok());
    m_folder.write("fs.vert", k_fullscreen_vert);
    m_folder.write("at.frag", "#version 450 core\nuniform sampler2D tex;\nout vec4 colour;\n"
                              "void main() { colour = texture(tex, vec2(1.25, 1.25)); }\n");
    const std::string entry = "tex = { file = \"quad.png\", filter = \"nearest\"";
    auto renderer = build(fullscreen("repeat", "at.frag", entry + " }") +
                          fullscreen("clamp_s", "at.frag", entry + ", wrap = [\"clamp\", \"repeat\"] }") +
                          fullscreen("clamp_t", "at.frag", entry + ", wrap = [\"repeat\", \"clamp\"] }") +
                          fullscreen("flipped", "at.frag", entry + ", wrap = [\"clamp\", \"repeat\"], flip_y = true }"),
                          16);
    ASSERT_NE(renderer, nullptr);
    const std::array<int, 4> expected[4] = {{0, 0, 255, 255}, {255, 255, 255, 255}, {255, 0, 0, 255}, {0, 255, 0, 255}};
    for (std::size_t i = 0; i < 4; ++i) {
        auto frame = renderer->render_image(i, {});
        ASSERT_TRUE(frame.ok());
        EXPECT_EQ(pixel(*frame, 8, 8), expected[i]) << renderer->technique(i).name();
    }
}

TEST_F(TextureLayout, LodBiasSelectsACoarserLevel) {
    // One texel per pixel: level 0 is a one-texel checker, level 1 its 2×2 mean (flat grey).
    m_folder.write("fs.vert", k_fullscreen_vert);
    m_folder.write("lod.frag", "#version 450 core\nuniform sampler2D tex;\nout vec4 colour;\n"
                               "void main() { colour = texture(tex, gl_FragCoord.xy / 64.0); }\n");
    const std::string checker = "tex = { generate = \"checker\", size = 64, cells = 64";
    auto renderer = build(fullscreen("sharp", "lod.frag", checker + " }") +
                          fullscreen("biased", "lod.frag", checker + ", lod_bias = 1.0 }"));
    ASSERT_NE(renderer, nullptr);
    auto sharp = renderer->render_image(0, {});
    auto biased = renderer->render_image(1, {});
    ASSERT_TRUE(sharp.ok() && biased.ok());
    const auto step = [&](const Image& image) { return std::abs(pixel(image, 20, 20)[1] - pixel(image, 21, 20)[1]); };
    EXPECT_GT(step(*sharp), 100);
    EXPECT_LE(step(*biased), 1);  // a grey of one value, up to rounding
}

TEST_F(TextureLayout, TheAnisotropyDegreeIsTheEntrys) {
    m_folder.write("fs.vert", k_fullscreen_vert);
    if (!anisotropic_filtering_available()) GTEST_SKIP() << "the driver has no anisotropic filtering";
    // A checker plane seen at a grazing angle. llvmpipe filters every degree above 1 alike (2×
    // and 16× gave the same frame here), so the picture tells 1 from more: degree 1 with the
    // anisotropic filter is the trilinear picture, the filter alone (16×) is not.
    const std::string scene = "[scene.mesh]\nkind = \"plane\"\n[scene.camera]\neye = [0, 0.12, 1.6]\n";
    const auto entry = [](const std::string& more) {
        return "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 64, " + more + " }\n";
    };
    auto renderer = build(scene + "[[technique]]\nplugin = \"basic_texture\"\nname = \"trilinear\"\n" +
                          entry("filter = \"trilinear\"") +
                          "[[technique]]\nplugin = \"basic_texture\"\nname = \"degree_one\"\n" +
                          entry("filter = \"anisotropic\", anisotropy = 1") +
                          "[[technique]]\nplugin = \"basic_texture\"\nname = \"sixteen\"\n" +
                          entry("filter = \"anisotropic\""),
                          128);
    ASSERT_NE(renderer, nullptr);
    std::vector<Image> frames;
    for (std::size_t i = 0; i < 3; ++i) {
        auto frame = renderer->render_image(i, {});
        ASSERT_TRUE(frame.ok());
        frames.push_back(std::move(*frame));
    }
    const auto differing = [&](std::size_t a, std::size_t b) {
        auto c = compare_images(frames[a], frames[b], 1.0 / 255.0);
        return c.ok() ? c->failing_pixels : 0u;
    };
    EXPECT_EQ(differing(0, 1), 0u);   // degree 1: no anisotropic filtering
    EXPECT_GT(differing(1, 2), 50u);  // the filter alone is 16×
    // What the picture cannot show on llvmpipe, the texture holds: the degree asked for.
    TextureLibrary library;
    TextureSource checker;
    checker.origin = texture_origin::Generated{TextureGenerator::checker};
    SamplerState four;
    four.filter = TAM_FILTER_ANISOTROPIC;
    four.anisotropy = 4;
    auto texture = library.get(checker, four);
    ASSERT_TRUE(texture.ok()) << format_diagnostic(texture.error());
    GLfloat degree = 0.0f;
    glGetTextureParameterfv(texture->name(), GL_TEXTURE_MAX_ANISOTROPY, &degree);
    EXPECT_EQ(degree, 4.0f);
}

// A saved file drops the textures read from it, and only those: not a texture whose file's
// path merely contains it (the cache once matched keys by substring), nor a generated one.
TEST_F(TextureLayout, AChangedFileDropsExactlyTheTexturesReadFromIt) {
    const fs::path wood = m_folder.path() / "wood.png";
    const fs::path wood_old = m_folder.path() / "wood.png.old.png";
    ASSERT_TRUE(save_image(face_image(0), wood).ok());
    ASSERT_TRUE(save_image(face_image(1), wood_old).ok());
    TextureSource a, b, checker;
    a.origin = texture_origin::File{wood};
    b.origin = texture_origin::File{wood_old};
    checker.origin = texture_origin::Generated{TextureGenerator::checker};
    TextureLibrary library;
    for (const TextureSource* source : {&a, &b, &checker}) ASSERT_TRUE(library.get(*source, SamplerState{}).ok());
    EXPECT_EQ(library.uploads(), 3u);
    library.invalidate_file(wood);
    for (const TextureSource* source : {&a, &b, &checker}) ASSERT_TRUE(library.get(*source, SamplerState{}).ok());
    EXPECT_EQ(library.uploads(), 4u);  // wood.png again; wood.png.old.png and the checker kept
}

// ---- The frame's alpha ----

TEST_F(TextureLayout, AlphaTrueWritesTheAlphaTheTechniqueLeft) {
    m_folder.write("fs.vert", k_fullscreen_vert);
    m_folder.write("a.frag", "#version 450 core\nout vec4 colour;\nvoid main() { colour = vec4(1.0, 0.0, 0.0, 0.25); }\n");
    auto rgb = build(fullscreen("a", "a.frag"), 8);
    ASSERT_NE(rgb, nullptr);
    auto plain = rgb->render_image(0, {});
    ASSERT_TRUE(plain.ok());
    EXPECT_EQ(plain->channels, 3);  // the default is unchanged

    m_folder.write("workspace.toml", fullscreen("a", "a.frag") + "[replay]\nsize = [8, 8]\nalpha = true\n");
    for (const FramePrecision precision : {FramePrecision::srgb8, FramePrecision::float32}) {
        auto workspace = load_workspace(m_folder.path());
        ASSERT_TRUE(workspace.ok()) << format_diagnostic(workspace.error());
        auto plan = plan_workspace(std::move(*workspace), m_plugins, ShaderLibrary::default_library(), "");
        ASSERT_TRUE(plan.ok()) << format_diagnostic(plan.error());
        auto renderer = WorkspaceRenderer::create(std::move(*plan), 8, 8, precision, m_report);
        ASSERT_NE(renderer, nullptr);
        auto frame = renderer->render_image(0, {});
        ASSERT_TRUE(frame.ok());
        ASSERT_EQ(frame->channels, 4);
        const fs::path file = m_folder.path() / (precision == FramePrecision::srgb8 ? "frame.png" : "frame.exr");
        ASSERT_TRUE(save_image(*frame, file).ok());
        auto back = load_image(file);
        ASSERT_TRUE(back.ok()) << format_diagnostic(back.error());
        ASSERT_EQ(back->channels, 4) << file;
        if (precision == FramePrecision::srgb8) {
            EXPECT_EQ(pixel(*back, 3, 3), (std::array<int, 4>{255, 0, 0, 64}));  // 0.25 · 255, rounded
        } else {
            float texel[4];
            std::memcpy(texel, back->pixels.data(), sizeof texel);
            EXPECT_EQ(texel[3], 0.25f);  // 32-bit float EXR: exactly as written
            EXPECT_EQ(texel[0], 1.0f);
        }
    }
}

}  // namespace
}  // namespace tamarin
