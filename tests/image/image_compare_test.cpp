#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "image/image.h"

namespace tamarin {
namespace {

std::uint8_t& at(Image& image, int x, int y, int c) {
    return image.pixels[(static_cast<std::size_t>(y) * image.width + x) * image.channels + c];
}

TEST(ImageCompare, IdenticalImages) {
    const Image a = generate_checker(64, 8);
    const auto r = compare_images(a, generate_checker(64, 8), 0.0);
    ASSERT_TRUE(r.ok()) << format_diagnostic(r.error());
    EXPECT_EQ(r->max_error, 0.0);
    EXPECT_EQ(r->rmse, 0.0);
    EXPECT_TRUE(std::isinf(r->psnr) && r->psnr > 0);
    EXPECT_EQ(r->failing_pixels, 0u);
    EXPECT_EQ(r->pixel_count, 64u * 64u);
}

TEST(ImageCompare, OneChangedTexel) {
    const Image expected = generate_gradient(32);
    Image actual = expected;
    at(actual, 5, 3, 1) = static_cast<std::uint8_t>(at(actual, 5, 3, 1) + 20);

    const auto r = compare_images(actual, expected, 0.01);
    ASSERT_TRUE(r.ok()) << format_diagnostic(r.error());
    EXPECT_EQ(r->failing_pixels, 1u);
    EXPECT_EQ(r->max_error_x, 5);
    EXPECT_EQ(r->max_error_y, 3);
    EXPECT_NEAR(r->max_error, 20.0 / 255.0, 1e-6);
    const double rmse = std::sqrt((20.0 / 255.0) * (20.0 / 255.0) / (32.0 * 32.0 * 4.0));
    EXPECT_NEAR(r->rmse, rmse, 1e-6);
    EXPECT_NEAR(r->psnr, 20.0 * std::log10(1.0 / rmse), 1e-3);

    const auto lenient = compare_images(actual, expected, 0.1);
    ASSERT_TRUE(lenient.ok());
    EXPECT_EQ(lenient->failing_pixels, 0u);
    EXPECT_NEAR(lenient->max_error, 20.0 / 255.0, 1e-6);
}

TEST(ImageCompare, OneStepDifferenceWithinOneStepTolerance) {
    // Every texel off by exactly one 8-bit step: a tolerance of one step must pass all of them.
    Image expected = make_image(16, 16, 1, PixelType::u8, ColorEncoding::srgb);
    Image actual = expected;
    for (std::size_t i = 0; i < expected.pixels.size(); ++i) {
        expected.pixels[i] = static_cast<std::uint8_t>(i % 255);
        actual.pixels[i] = static_cast<std::uint8_t>(i % 255 + 1);
    }
    const auto r = compare_images(actual, expected, 1.0 / 255.0);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->failing_pixels, 0u);
    const auto strict = compare_images(actual, expected, 0.0);
    ASSERT_TRUE(strict.ok());
    EXPECT_EQ(strict->failing_pixels, 16u * 16u);
}

TEST(ImageCompare, SizeMismatchIsAnError) {
    const auto r = compare_images(generate_checker(64, 8), generate_checker(32, 8), 0.0);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "image sizes differ: 64x64 vs 32x32");
}

TEST(ImageCompare, ChannelMismatchIsAnError) {
    const Image rgb = make_image(8, 8, 3, PixelType::u8, ColorEncoding::srgb);
    const auto r = compare_images(generate_checker(8, 2), rgb, 0.0);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "image channel counts differ: 4 vs 3");
}

TEST(ImageCompare, FloatLinearComparedInSrgbAgainstU8) {
    const Image golden = generate_gradient(16);
    Image rendered = make_image(16, 16, 4, PixelType::f32, ColorEncoding::linear);
    float* p = reinterpret_cast<float*>(rendered.pixels.data());
    for (std::size_t i = 0; i < golden.pixels.size(); ++i) {
        const float v = golden.pixels[i] / 255.0f;
        p[i] = i % 4 == 3 ? v : srgb_to_linear(v);
    }
    const auto r = compare_images(rendered, golden, 1e-4);
    ASSERT_TRUE(r.ok());
    EXPECT_LT(r->max_error, 1e-4);
    EXPECT_EQ(r->failing_pixels, 0u);
}

TEST(ImageCompare, FloatImages) {
    Image a = make_image(4, 4, 3, PixelType::f32, ColorEncoding::linear);
    Image b = a;
    const float v = 0.25f;
    std::memcpy(b.pixels.data() + (2 * 4 + 1) * 3 * sizeof(float), &v, sizeof v);
    const auto r = compare_images(a, b, 0.1);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->failing_pixels, 1u);
    EXPECT_NEAR(r->max_error, 0.25, 1e-7);
    EXPECT_EQ(r->max_error_x, 1);
    EXPECT_EQ(r->max_error_y, 2);
}

TEST(ImageCompare, DifferenceImageMarksOnlyTheChangedTexel) {
    const Image expected = generate_checker(16, 4);
    Image actual = expected;
    at(actual, 9, 12, 0) = static_cast<std::uint8_t>(at(actual, 9, 12, 0) - 1);  // one step

    const auto diff = difference_image(actual, expected);
    ASSERT_TRUE(diff.ok()) << format_diagnostic(diff.error());
    EXPECT_EQ(diff->width, 16);
    EXPECT_EQ(diff->height, 16);
    EXPECT_EQ(diff->channels, 3);
    EXPECT_EQ(diff->type, PixelType::u8);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const std::uint8_t* px = diff->pixels.data() + (y * 16 + x) * 3;
            const bool changed = x == 9 && y == 12;
            if (changed) {
                EXPECT_EQ(px[0], 10);  // one step amplified ten times
                EXPECT_EQ(px[1], 0);
                EXPECT_EQ(px[2], 0);
            } else {
                EXPECT_EQ(px[0] | px[1] | px[2], 0) << x << "," << y;
            }
        }
}

TEST(ImageCompare, DifferenceImageShowsAlphaAndClamps) {
    const Image expected = generate_checker(4, 2);
    Image actual = expected;
    at(actual, 1, 1, 3) = 0;    // alpha only
    at(actual, 2, 2, 2) = 0;    // large colour change saturates
    const auto diff = difference_image(actual, expected);
    ASSERT_TRUE(diff.ok());
    const std::uint8_t* alpha_px = diff->pixels.data() + (1 * 4 + 1) * 3;
    EXPECT_EQ(alpha_px[0], 255);
    EXPECT_EQ(alpha_px[1], 255);
    EXPECT_EQ(alpha_px[2], 255);
    const std::uint8_t* blue_px = diff->pixels.data() + (2 * 4 + 2) * 3;
    EXPECT_EQ(blue_px[0], 0);
    EXPECT_EQ(blue_px[2], 255);
}

TEST(ImageCompare, DifferenceImageOfGreyAndMismatch) {
    Image a = make_image(2, 2, 1, PixelType::u8, ColorEncoding::srgb);
    Image b = a;
    b.pixels[3] = 5;
    const auto diff = difference_image(a, b);
    ASSERT_TRUE(diff.ok());
    EXPECT_EQ(diff->pixels, (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 0, 50, 50, 50}));
    EXPECT_FALSE(difference_image(a, generate_checker(2, 1)).ok());
}

}  // namespace
}  // namespace tamarin
