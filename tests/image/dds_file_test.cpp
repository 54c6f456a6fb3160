// Tamarin's own DDS reader (image/stored_texture.h): every stored level and a volume's slices
// come back as the file stores them, and a hostile header or a short file is an error naming
// what is wrong, never a read past the end. Every file is written here byte by byte.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dds_bytes.h"
#include "temp_folder.h"
#include "image/stored_texture.h"

namespace tamarin {
namespace {

using testing::DdsHeader;
using testing::dds_file;

// Texel bytes numbered from `seed`, so every texel of every level differs.
std::vector<std::uint8_t> numbered(std::size_t count, int seed) {
    std::vector<std::uint8_t> v(count);
    for (std::size_t i = 0; i < count; ++i) v[i] = static_cast<std::uint8_t>(seed + 7 * i);
    return v;
}

Expected<std::optional<StoredTexture>> decode(const std::string& bytes, ImageLimits limits = {}) {
    return detail::decode_dds(bytes, limits, std::nullopt);
}

std::string error_of(const std::string& bytes, ImageLimits limits = {}) {
    auto decoded = decode(bytes, limits);
    return decoded ? std::string("no error") : decoded.error().message;
}

TEST(DdsFile, AMipChainOfBgraComesBackLevelByLevelAsRgba) {
    DdsHeader h;
    h.width = 4;
    h.height = 2;
    h.mip_count = 3;  // 4x2, 2x1, 1x1
    std::vector<std::uint8_t> texels;
    for (const auto& [count, seed] : {std::pair{8, 1}, {2, 100}, {1, 200}}) {
        const auto level = numbered(static_cast<std::size_t>(count) * 4, seed);
        texels.insert(texels.end(), level.begin(), level.end());
    }
    auto decoded = decode(dds_file(h, texels));
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    ASSERT_TRUE(decoded->has_value());
    const StoredTexture& stored = **decoded;
    ASSERT_EQ(stored.levels.size(), 3u);
    EXPECT_FALSE(stored.volume);
    std::size_t offset = 0;
    for (std::size_t level = 0; level < 3; ++level) {
        const Image& image = stored.levels[level];
        EXPECT_EQ(image.width, std::max(1, 4 >> level));
        EXPECT_EQ(image.height, std::max(1, 2 >> level));
        ASSERT_EQ(image.channels, 4);
        EXPECT_EQ(image.encoding, ColorEncoding::srgb);  // 8-bit colour, as every 8-bit file
        for (std::size_t t = 0; t < static_cast<std::size_t>(image.width * image.height); ++t, offset += 4) {
            // A8R8G8B8 stores B, G, R, A.
            EXPECT_EQ(image.pixels[t * 4 + 0], texels[offset + 2]);
            EXPECT_EQ(image.pixels[t * 4 + 1], texels[offset + 1]);
            EXPECT_EQ(image.pixels[t * 4 + 2], texels[offset + 0]);
            EXPECT_EQ(image.pixels[t * 4 + 3], texels[offset + 3]);
        }
    }
}

TEST(DdsFile, RgbLuminanceAndDx10FormatsKeepTheirChannelsAndEncoding) {
    DdsHeader rgb;
    rgb.width = rgb.height = 1;
    rgb.bits = 24;
    rgb.pixel_flags = 0x40;
    rgb.masks = {0x0000ffu, 0x00ff00u, 0xff0000u, 0};  // R, G, B bytes in order
    auto a = decode(dds_file(rgb, {10, 20, 30}));
    ASSERT_TRUE(a.ok() && a->has_value()) << (a.ok() ? "" : a.error().message);
    EXPECT_EQ((**a).levels[0].channels, 3);
    EXPECT_EQ((**a).levels[0].pixels, (std::vector<std::uint8_t>{10, 20, 30}));

    DdsHeader grey_alpha;
    grey_alpha.width = grey_alpha.height = 1;
    grey_alpha.bits = 16;
    grey_alpha.pixel_flags = 0x20001;  // DDPF_LUMINANCE | DDPF_ALPHAPIXELS
    grey_alpha.masks = {0x00ffu, 0, 0, 0xff00u};
    auto b = decode(dds_file(grey_alpha, {40, 50}));
    ASSERT_TRUE(b.ok() && b->has_value());
    EXPECT_EQ((**b).levels[0].channels, 2);
    EXPECT_EQ((**b).levels[0].pixels, (std::vector<std::uint8_t>{40, 50}));

    for (const auto& [format, encoding, first] : {std::tuple{28u, ColorEncoding::linear, 1}, {29u, ColorEncoding::srgb, 1},
                                                  {87u, ColorEncoding::linear, 3}, {91u, ColorEncoding::srgb, 3}}) {
        DdsHeader dx10;
        dx10.dxgi_format = format;
        auto c = decode(dds_file(dx10, {1, 2, 3, 4}));
        ASSERT_TRUE(c.ok() && c->has_value()) << format;
        EXPECT_EQ((**c).levels[0].encoding, encoding) << format;
        EXPECT_EQ((**c).levels[0].pixels[0], first) << format;  // BGRA: red is the third byte
    }
}

TEST(DdsFile, AVolumeHoldsEachLevelsSlicesStackedSliceZeroFirst) {
    DdsHeader h;
    h.width = 2;
    h.height = 2;
    h.depth = 4;
    h.mip_count = 2;  // 2x2x4, then 1x1x2
    h.masks = {0xffu, 0xff00u, 0xff0000u, 0xff000000u};  // A8B8G8R8: RGBA bytes
    const auto level0 = numbered(2 * 2 * 4 * 4, 3), level1 = numbered(1 * 1 * 2 * 4, 150);
    std::vector<std::uint8_t> texels = level0;
    texels.insert(texels.end(), level1.begin(), level1.end());
    auto decoded = decode(dds_file(h, texels));
    ASSERT_TRUE(decoded.ok() && decoded->has_value()) << (decoded.ok() ? "" : decoded.error().message);
    const StoredTexture& stored = **decoded;
    EXPECT_TRUE(stored.volume);
    EXPECT_EQ(stored.depth, 4);
    ASSERT_EQ(stored.levels.size(), 2u);
    EXPECT_EQ(stored.levels[0].height, 8);  // 4 slices of 2 rows
    EXPECT_EQ(stored.level_depth(1), 2);
    EXPECT_EQ(stored.level_rows(1), 1);
    EXPECT_EQ(stored.levels[0].pixels, level0);
    EXPECT_EQ(stored.levels[1].pixels, level1);
}

TEST(DdsFile, WhatThisReaderLeavesToOpenImageIoIsNotAnError) {
    DdsHeader dxt1;
    dxt1.width = dxt1.height = 4;
    dxt1.pixel_flags = 0x4;
    dxt1.fourcc = testing::fourcc_of("DXT1");
    auto compressed = decode(dds_file(dxt1, std::vector<std::uint8_t>(8)));
    ASSERT_TRUE(compressed.ok());
    EXPECT_FALSE(compressed->has_value());

    DdsHeader cube;
    cube.caps2 = 0xfe00;  // a cube map with all six faces
    auto six = decode(dds_file(cube, std::vector<std::uint8_t>(24)));
    ASSERT_TRUE(six.ok());
    EXPECT_FALSE(six->has_value());

    DdsHeader r5g6b5;
    r5g6b5.bits = 16;
    r5g6b5.pixel_flags = 0x40;
    r5g6b5.masks = {0xf800u, 0x07e0u, 0x001fu, 0};
    auto packed = decode(dds_file(r5g6b5, {0, 0}));
    ASSERT_TRUE(packed.ok());
    EXPECT_FALSE(packed->has_value());
}

TEST(DdsFile, HostileHeadersAreErrorsThatSayWhatIsWrong) {
    DdsHeader h;
    h.width = h.height = 4;
    h.mip_count = 3;
    EXPECT_EQ(error_of("DDS \x7c"), "corrupt DDS file: truncated header (5 bytes; the header is 128)");
    DdsHeader odd_size = h;
    odd_size.header_size = 200;
    EXPECT_EQ(error_of(dds_file(odd_size, {})), "corrupt DDS file: header size 200, expected 124");
    DdsHeader too_many = h;
    too_many.mip_count = 4;
    EXPECT_EQ(error_of(dds_file(too_many, std::vector<std::uint8_t>(256))),
              "corrupt DDS file: the header says 4 mip levels, but a 4x4 texture has at most 3");
    DdsHeader huge = h;
    huge.width = huge.height = 0x40000000u;
    EXPECT_NE(error_of(dds_file(huge, {})).find("larger than the limit of 16384 pixels per side"), std::string::npos);
    DdsHeader deep;
    deep.width = deep.height = 4096;
    deep.depth = 4096;
    EXPECT_NE(error_of(dds_file(deep, {})).find("more than the limit of"), std::string::npos);
    DdsHeader zero = h;
    zero.width = 0;
    EXPECT_NE(error_of(dds_file(zero, {})).find("empty image"), std::string::npos);
    DdsHeader array = h;
    array.dxgi_format = 28;
    array.dx10_array_size = 6;
    EXPECT_EQ(error_of(dds_file(array, {})), "corrupt DDS file: an array of 6 textures; Tamarin reads one");
}

// Every length short of the whole file is an error (the header's or the level's that does not
// fit, with the bytes it needs), and none reads past the end: the bytes are a copy of exactly
// that length, which AddressSanitizer and the fuzz build would catch a read beyond.
TEST(DdsFile, EveryTruncationIsAnErrorNamingTheLevelThatDoesNotFit) {
    DdsHeader h;
    h.width = 4;
    h.height = 4;
    h.mip_count = 3;
    const std::string whole = dds_file(h, numbered((16 + 4 + 1) * 4, 9));
    ASSERT_TRUE(decode(whole).ok());
    for (std::size_t length = 0; length < whole.size(); ++length) {
        const std::string cut = whole.substr(0, length);
        auto decoded = decode(cut);
        ASSERT_FALSE(decoded.ok()) << length;
        if (length >= 128) {
            EXPECT_NE(decoded.error().message.find("truncated: level "), std::string::npos) << length;
        }
    }
    EXPECT_EQ(error_of(whole.substr(0, whole.size() - 1)),
              "corrupt DDS file: truncated: level 2 (1x1) needs 4 bytes at offset 208, but the file has 211 bytes");
}

TEST(DdsFile, AFilesErrorNamesItsPathAndOtherFormatsAreOneLevel) {
    testing::TempFolder folder("tamarin_dds_");
    DdsHeader h;
    h.width = h.height = 2;
    h.mip_count = 2;
    const auto short_file = folder.write("short.dds", dds_file(h, numbered(16, 1)));  // level 1 missing
    auto loaded = load_stored_texture(short_file);
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().file, short_file.string());
    EXPECT_NE(loaded.error().message.find("truncated: level 1 (1x1)"), std::string::npos) << loaded.error().message;

    const auto whole = folder.write("whole.dds", dds_file(h, numbered(20, 1)));
    auto levels = load_stored_texture(whole);
    ASSERT_TRUE(levels.ok()) << levels.error().message;
    EXPECT_EQ(levels->levels.size(), 2u);

    ImageLimits confined;
    confined.roots = {folder.path() / "elsewhere"};
    EXPECT_FALSE(load_stored_texture(whole, confined).ok()) << "outside the roots";
}

}  // namespace
}  // namespace tamarin
