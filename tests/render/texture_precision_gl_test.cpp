// Texture files that hold more than 8-bit colour: a 16-bit PNG keeps its 16 bits up to the
// shader, and block-compressed DDS files (BC1 = DXT1, BC3 = DXT5) are decoded to the colours
// their blocks encode. The files are written here byte by byte, so what they hold is known
// exactly; a float frame returns what the shader read.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "headless_gl.h"
#include "plan_folder.h"
#include "render/workspace_renderer.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

void put_u32_be(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void put_chunk(std::vector<std::uint8_t>& png, const char* type, const std::vector<std::uint8_t>& data) {
    put_u32_be(png, static_cast<std::uint32_t>(data.size()));
    std::vector<std::uint8_t> body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    png.insert(png.end(), body.begin(), body.end());
    put_u32_be(png, crc32(body.data(), body.size()));
}

// A 16-bit greyscale PNG of one row, its zlib stream one stored (uncompressed) deflate block.
void write_grey16_png(const fs::path& file, const std::vector<std::uint16_t>& row) {
    std::vector<std::uint8_t> raw{0};  // filter type 0 (none)
    for (const std::uint16_t v : row) raw.insert(raw.end(), {static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)});
    std::vector<std::uint8_t> z{0x78, 0x01, 0x01};  // zlib header; BFINAL = 1, BTYPE = stored
    const auto len = static_cast<std::uint16_t>(raw.size());
    z.insert(z.end(), {static_cast<std::uint8_t>(len), static_cast<std::uint8_t>(len >> 8),
                       static_cast<std::uint8_t>(~len), static_cast<std::uint8_t>(~len >> 8)});
    z.insert(z.end(), raw.begin(), raw.end());
    std::uint32_t a = 1, b = 0;  // Adler-32
    for (const std::uint8_t byte : raw) a = (a + byte) % 65521, b = (b + a) % 65521;
    put_u32_be(z, (b << 16) | a);

    std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> ihdr;
    put_u32_be(ihdr, static_cast<std::uint32_t>(row.size()));
    put_u32_be(ihdr, 1);
    ihdr.insert(ihdr.end(), {16, 0, 0, 0, 0});  // bit depth 16, greyscale, deflate, no filter, no interlace
    put_chunk(png, "IHDR", ihdr);
    put_chunk(png, "IDAT", z);
    put_chunk(png, "IEND", {});
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
}

// A 4 × 4 DDS of one block: the 128-byte header with FourCC "DXT1" or "DXT5", then the block.
void write_dds_block(const fs::path& file, const char* fourcc, const std::vector<std::uint8_t>& block) {
    std::vector<std::uint32_t> h(32, 0);
    h[0] = 0x20534444;                          // "DDS "
    h[1] = 124;
    h[2] = 0x1 | 0x2 | 0x4 | 0x1000 | 0x80000;  // caps, height, width, pixel format, linear size
    h[3] = 4;
    h[4] = 4;
    h[5] = static_cast<std::uint32_t>(block.size());
    h[7] = 1;
    h[19] = 32;
    h[20] = 0x4;                                // FourCC
    h[21] = static_cast<std::uint32_t>(fourcc[0]) | static_cast<std::uint32_t>(fourcc[1]) << 8 |
            static_cast<std::uint32_t>(fourcc[2]) << 16 | static_cast<std::uint32_t>(fourcc[3]) << 24;
    h[27] = 0x1000;                             // texture
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(h.data()), 128);
    out.write(reinterpret_cast<const char*>(block.data()), static_cast<std::streamsize>(block.size()));
}

// BC1's colour block: endpoints red (0xF800) and blue (0x001F) in 565, red > blue so four
// colours: index 0 red, 1 blue, 2 = (2 red + blue) / 3, 3 = (red + 2 blue) / 3. Row 0 holds
// the indices 0 1 2 3, row 1 all 0, row 2 all 1, row 3 3 2 1 0.
const std::vector<std::uint8_t> k_colour_block = {0x00, 0xF8, 0x1F, 0x00, 0xE4, 0x00, 0x55, 0x1B};
const std::array<std::array<int, 4>, 4> k_indices = {{{0, 1, 2, 3}, {0, 0, 0, 0}, {1, 1, 1, 1}, {3, 2, 1, 0}}};
const std::array<std::array<double, 3>, 4> k_palette = {{{255, 0, 0}, {0, 0, 255}, {170, 0, 85}, {85, 0, 170}}};

const char* k_fullscreen_vert = R"(#version 450 core
in vec3 a_position;
void main() { gl_Position = vec4(a_position.xy, 0.0, 1.0); }
)";
// Pixel (x, y) of the frame shows texel (x, y) of level 0, exactly (no filtering).
const char* k_texel_frag = R"(#version 450 core
uniform sampler2D tex;
out vec4 colour;
void main() { colour = texelFetch(tex, ivec2(gl_FragCoord.xy), 0); }
)";

class TexturePrecision : public testing::HeadlessGl {
protected:
    // The texture `entry` shown texel for texel in a float frame of width × height, with alpha.
    Image show(const std::string& entry, int width, int height) {
        m_folder.write("fs.vert", k_fullscreen_vert);
        m_folder.write("texel.frag", k_texel_frag);
        m_folder.write("workspace.toml", "[[technique]]\nname = \"t\"\n[[technique.pass]]\nvertex = \"fs.vert\"\n"
                                         "fragment = \"texel.frag\"\ngeometry = \"fullscreen\"\n[technique.textures]\n"
                                         "tex = " + entry + "\n[replay]\nsize = [" + std::to_string(width) + ", " +
                                         std::to_string(height) + "]\nalpha = true\n");
        auto plan = testing::plan_folder_without_plugins(m_folder.path());
        if (!plan) return {};
        Diagnostics report;
        auto renderer = WorkspaceRenderer::create(std::move(*plan), width, height, FramePrecision::float32, report);
        for (const auto& d : report) ADD_FAILURE() << format_diagnostic(d);
        if (!renderer) return {};
        auto image = renderer->render_image(0, {});
        EXPECT_TRUE(image.ok());
        return image.ok() ? *image : Image{};
    }
    // Channel c of the pixel in image row `row` (top first) and column x.
    static float at(const Image& image, int x, int row, int c) {
        const auto* p = reinterpret_cast<const float*>(image.pixels.data());
        return p[(static_cast<std::size_t>(row) * image.width + x) * image.channels + c];
    }
    testing::TempFolder m_folder{"tamarin_texture_precision_"};
};

TEST_F(TexturePrecision, A16BitPngKeepsValuesThat8BitsCannotTellApart) {
    // 32768 … 32775 are all 128 in 8 bits (and 0.5 in half floats, whose step there is 1/2048).
    std::vector<std::uint16_t> row;
    for (std::uint16_t v = 32768; v < 32776; ++v) row.push_back(v);
    row.push_back(1);
    row.push_back(65534);
    write_grey16_png(m_folder.path() / "deep.png", row);
    const Image image = show("{ file = \"deep.png\", color = \"linear\", filter = \"nearest\" }",
                             static_cast<int>(row.size()), 1);
    ASSERT_FALSE(image.empty());
    ASSERT_EQ(image.type, PixelType::f32);
    for (std::size_t i = 0; i < row.size(); ++i) {
        // A 32-bit float holds v / 65535 to 3e-8; one 16-bit step is 1.5e-5.
        EXPECT_NEAR(at(image, static_cast<int>(i), 0, 0), row[i] / 65535.0, 1e-6) << "texel " << i << " = " << row[i];
        EXPECT_EQ(at(image, static_cast<int>(i), 0, 0), at(image, static_cast<int>(i), 0, 2));  // grey: r = b
    }
}

// Decoders differ by one step in how they round the thirds (170 or 171); the endpoints are exact.
constexpr double k_third_tolerance = 1.0;

TEST_F(TexturePrecision, ABc1DdsIsDecodedToTheColoursItsBlockEncodes) {
    write_dds_block(m_folder.path() / "bc1.dds", "DXT1", k_colour_block);
    const Image image = show("{ file = \"bc1.dds\", color = \"linear\", filter = \"nearest\" }", 4, 4);
    ASSERT_FALSE(image.empty());
    for (int row = 0; row < 4; ++row)
        for (int x = 0; x < 4; ++x) {
            const int index = k_indices[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)];
            const double tolerance = index < 2 ? 0.0 : k_third_tolerance;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(at(image, x, row, c) * 255.0, k_palette[static_cast<std::size_t>(index)][static_cast<std::size_t>(c)],
                            tolerance + 1e-3)
                    << "texel (" << x << ", row " << row << ") channel " << c;
            EXPECT_EQ(at(image, x, row, 3), 1.0f);  // BC1 in four-colour mode is opaque
        }
}

TEST_F(TexturePrecision, ABc3DdsIsDecodedWithItsOwnAlpha) {
    // BC3: an alpha block (endpoints 255 and 0, 3-bit indices: texel i gets index i % 2, so
    // alpha alternates 255, 0 along each row), then the same colour block as BC1.
    std::vector<std::uint8_t> block = {255, 0};
    std::uint64_t bits = 0;
    for (int i = 0; i < 16; ++i) bits |= static_cast<std::uint64_t>(i % 2) << (3 * i);
    for (int k = 0; k < 6; ++k) block.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
    block.insert(block.end(), k_colour_block.begin(), k_colour_block.end());
    write_dds_block(m_folder.path() / "bc3.dds", "DXT5", block);
    const Image image = show("{ file = \"bc3.dds\", color = \"linear\", filter = \"nearest\" }", 4, 4);
    ASSERT_FALSE(image.empty());
    for (int row = 0; row < 4; ++row)
        for (int x = 0; x < 4; ++x) {
            const int index = k_indices[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)];
            const double tolerance = index < 2 ? 0.0 : k_third_tolerance;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(at(image, x, row, c) * 255.0, k_palette[static_cast<std::size_t>(index)][static_cast<std::size_t>(c)],
                            tolerance + 1e-3)
                    << "texel (" << x << ", row " << row << ") channel " << c;
            EXPECT_EQ(at(image, x, row, 3), (row * 4 + x) % 2 ? 0.0f : 1.0f) << "alpha of texel (" << x << ", row " << row << ")";
        }
}

}  // namespace
}  // namespace tamarin
