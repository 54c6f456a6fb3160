// ꟻLIP (image/flip.h) on the properties its paper states: identical images give 0, the error
// grows with the difference, the largest colour difference (green against blue) is 1, the
// default viewer is 67 pixels per degree, and the heat map is magma. And the guard beside the
// mean: an emptied image fails even where the mean FLIP error is small.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "image/flip.h"

namespace tamarin {
namespace {

Image uniform(int size, unsigned char r, unsigned char g, unsigned char b) {
    Image image = make_image(size, size, 3, PixelType::u8, ColorEncoding::srgb);
    for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
        image.pixels[i] = r;
        image.pixels[i + 1] = g;
        image.pixels[i + 2] = b;
    }
    return image;
}

// A checker of 8-pixel cells in two greys, `shift` added to every channel.
Image checker(int size, int shift) {
    Image image = make_image(size, size, 3, PixelType::u8, ColorEncoding::srgb);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < 3; ++c)
                image.pixels[(static_cast<std::size_t>(y) * size + x) * 3 + c] =
                    static_cast<unsigned char>(std::min(255, (((x / 8) + (y / 8)) % 2 ? 160 : 64) + shift));
    return image;
}

const double k_ppd = flip_pixels_per_degree(0.7, 0.7, 3840);

TEST(Flip, TheDefaultViewerIs67PixelsPerDegree) { EXPECT_NEAR(k_ppd, 67.02, 0.01); }

TEST(Flip, IdenticalImagesGiveZeroEverywhere) {
    const Image image = checker(64, 0);
    auto map = flip_error(image, image, k_ppd);
    ASSERT_TRUE(map) << map.error().message;
    for (const float e : map->error) ASSERT_EQ(e, 0.0f);
    EXPECT_EQ(map->mean(), 0.0);
    EXPECT_EQ(map->percentile(99), 0.0);
}

TEST(Flip, TheErrorGrowsWithTheDifference) {
    const Image reference = checker(64, 0);
    double previous = 0;
    for (const int shift : {2, 8, 24, 64, 95}) {
        auto map = flip_error(reference, checker(64, shift), k_ppd);
        ASSERT_TRUE(map);
        EXPECT_GT(map->mean(), previous) << "shift " << shift;
        previous = map->mean();
        for (const float e : map->error) ASSERT_TRUE(e >= 0.0f && e <= 1.0f);
    }
}

// The paper normalises colour differences by the one between pure green and pure blue: that
// pair is the largest error, 1. Uniform images have no edges or points, so colour alone speaks.
TEST(Flip, GreenAgainstBlueIsTheLargestError) {
    auto map = flip_error(uniform(32, 0, 255, 0), uniform(32, 0, 0, 255), k_ppd);
    ASSERT_TRUE(map);
    for (const float e : map->error) ASSERT_NEAR(e, 1.0f, 1e-4f);
    auto smaller = flip_error(uniform(32, 0, 255, 0), uniform(32, 0, 200, 60), k_ppd);
    ASSERT_TRUE(smaller);
    EXPECT_LT(smaller->mean(), 0.99);
    EXPECT_GT(smaller->mean(), 0.0);
}

// Black against white, computed by hand from the paper's colour pipeline and the published CIELAB
// values of the sRGB primaries (green L 87.735 a −86.183 b 83.179, blue L 32.303 a 79.197
// b −107.864, D65): HyAB 100 between black and white, to the power 0.7, mapped against the
// Hunt-adjusted green–blue distance with p_c = 0.4, p_t = 0.95.
TEST(Flip, BlackAgainstWhiteIsWhatThePapersMappingGives) {
    auto hunt = [](double l, double a, double b) { return std::array<double, 3>{l, 0.01 * l * a, 0.01 * l * b}; };
    const auto green = hunt(87.735, -86.183, 83.179), blue = hunt(32.303, 79.197, -107.864);
    const double cmax = std::pow(std::abs(green[0] - blue[0]) + std::hypot(green[1] - blue[1], green[2] - blue[2]), 0.7);
    const double distance = std::pow(100.0, 0.7);
    ASSERT_GT(distance, 0.4 * cmax);
    const double expected = 0.95 + (distance - 0.4 * cmax) / (cmax - 0.4 * cmax) * 0.05;
    auto map = flip_error(uniform(32, 0, 0, 0), uniform(32, 255, 255, 255), k_ppd);
    ASSERT_TRUE(map);
    EXPECT_NEAR(map->mean(), expected, 1e-3);
    EXPECT_NEAR(map->mean(), 0.9674, 1e-3);
}

TEST(Flip, ImagesOfDifferentSizesAreAnError) {
    EXPECT_FALSE(flip_error(uniform(8, 0, 0, 0), uniform(9, 0, 0, 0), k_ppd));
}

TEST(Flip, TheHeatMapIsMagmaFromBlackToPaleYellow) {
    unsigned char rgb[3];
    magma(0.0, rgb);
    EXPECT_EQ(rgb[0], 0);
    EXPECT_EQ(rgb[1], 0);
    EXPECT_EQ(rgb[2], 4);
    magma(1.0, rgb);
    EXPECT_EQ(rgb[0], 252);
    EXPECT_EQ(rgb[1], 253);
    EXPECT_EQ(rgb[2], 191);
    // Perceptually ordered: luminance rises with the error.
    double previous = -1;
    for (int i = 0; i <= 64; ++i) {
        magma(i / 64.0, rgb);
        const double luminance = 0.2126 * srgb_to_linear(rgb[0] / 255.0f) + 0.7152 * srgb_to_linear(rgb[1] / 255.0f) +
                                 0.0722 * srgb_to_linear(rgb[2] / 255.0f);
        EXPECT_GT(luminance, previous) << "t = " << i / 64.0;
        previous = luminance;
    }
    FlipMap map{2, 1, {0.0f, 1.0f}};
    const Image heat = flip_heatmap(map);
    EXPECT_EQ(heat.pixels, (std::vector<std::uint8_t>{0, 0, 4, 252, 253, 191}));
}

// A small object gone from a large frame: the mean is tiny, the guard is not.
TEST(Flip, AnEmptiedImageFailsTheGuardWhereTheMeanPasses) {
    Image with_object = uniform(128, 0, 0, 0);
    for (int y = 60; y < 66; ++y)
        for (int x = 60; x < 66; ++x)
            for (int c = 0; c < 3; ++c) with_object.pixels[(static_cast<std::size_t>(y) * 128 + x) * 3 + c] = 255;
    const Image emptied = uniform(128, 0, 0, 0);
    auto map = flip_error(with_object, emptied, k_ppd);
    ASSERT_TRUE(map);
    const FlipThresholds thresholds;
    EXPECT_LT(map->mean(), thresholds.mean);
    EXPECT_GT(map->percentile(100), 0.5);
    const FlipVerdict without_guard = judge_flip(map->mean(), 0.0, thresholds);
    EXPECT_TRUE(without_guard.pass);
    const FlipVerdict verdict = judge_flip(map->mean(), 1.0, thresholds);
    EXPECT_FALSE(verdict.pass);
    EXPECT_NE(verdict.reason.find("guard"), std::string::npos) << verdict.reason;
}

}  // namespace
}  // namespace tamarin
