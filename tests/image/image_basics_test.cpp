#include <gtest/gtest.h>

#include <cstring>

#include "image/image.h"

namespace tamarin {
namespace {

TEST(ImageBasics, MakeImageIsZeroFilledAndSized) {
    const Image u8 = make_image(5, 3, 4, PixelType::u8, ColorEncoding::srgb);
    EXPECT_EQ(u8.width, 5);
    EXPECT_EQ(u8.height, 3);
    EXPECT_EQ(u8.channels, 4);
    EXPECT_EQ(u8.byte_size(), 60u);
    ASSERT_EQ(u8.pixels.size(), 60u);
    for (std::uint8_t b : u8.pixels) EXPECT_EQ(b, 0);

    const Image f32 = make_image(2, 2, 3, PixelType::f32, ColorEncoding::linear);
    EXPECT_EQ(f32.pixels.size(), 2u * 2u * 3u * 4u);
    EXPECT_EQ(f32.encoding, ColorEncoding::linear);
}

TEST(ImageBasics, MakeImageWithNegativeSizeIsEmpty) {
    const Image image = make_image(-4, 10, 3, PixelType::u8, ColorEncoding::srgb);
    EXPECT_TRUE(image.empty());
    EXPECT_TRUE(image.pixels.empty());
}

TEST(ImageBasics, FlipRowsReversesRowOrder) {
    Image image = make_image(2, 3, 1, PixelType::u8, ColorEncoding::srgb);
    image.pixels = {1, 2, 3, 4, 5, 6};
    flip_rows(image);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{5, 6, 3, 4, 1, 2}));
    flip_rows(image);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6}));
}

TEST(ImageBasics, FlipRowsOnFloatImage) {
    Image image = make_image(1, 2, 1, PixelType::f32, ColorEncoding::linear);
    const float values[] = {0.25f, 0.75f};
    std::memcpy(image.pixels.data(), values, sizeof values);
    flip_rows(image);
    float flipped[2];
    std::memcpy(flipped, image.pixels.data(), sizeof flipped);
    EXPECT_EQ(flipped[0], 0.75f);
    EXPECT_EQ(flipped[1], 0.25f);
}

TEST(ImageBasics, SrgbTransferFunctions) {
    EXPECT_FLOAT_EQ(srgb_to_linear(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(srgb_to_linear(1.0f), 1.0f);
    EXPECT_NEAR(srgb_to_linear(0.5f), 0.21404f, 1e-5);
    EXPECT_NEAR(srgb_to_linear(0.04f), 0.04f / 12.92f, 1e-7);  // linear segment
    EXPECT_NEAR(linear_to_srgb(0.5f), 0.73536f, 1e-5);
    EXPECT_FLOAT_EQ(linear_to_srgb(2.0f), 1.0f);
    EXPECT_FLOAT_EQ(linear_to_srgb(-1.0f), 0.0f);
    for (int i = 0; i <= 255; ++i) {
        const float v = static_cast<float>(i) / 255.0f;
        EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-5) << i;
    }
}

}  // namespace
}  // namespace tamarin
