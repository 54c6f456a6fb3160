#include "reference/error_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "reference/gl_sampling.h"

namespace tamarin {
namespace {

using glm::dvec3;

constexpr double infinity = std::numeric_limits<double>::infinity();

Image f32_frame(int width, int height, const std::vector<dvec3>& rgb) {
    Image image = make_image(width, height, 3, PixelType::f32, ColorEncoding::linear);
    for (std::size_t p = 0; p < rgb.size(); ++p)
        for (int c = 0; c < 3; ++c) {
            const float f = static_cast<float>(rgb[p][c]);
            std::memcpy(image.pixels.data() + 12 * p + 4 * static_cast<std::size_t>(c), &f, sizeof f);
        }
    return image;
}

// 7 × 7 with the 3 × 3 block at (2 … 4, 2 … 4) covered: 1 interior pixel, 8 covered and 16
// uncovered silhouette pixels, 24 background pixels.
std::vector<std::uint8_t> block_mask() {
    std::vector<std::uint8_t> mask(49, 0);
    for (int y = 2; y <= 4; ++y)
        for (int x = 2; x <= 4; ++x) mask[static_cast<std::size_t>(y) * 7 + x] = 1;
    return mask;
}

// Values representable in float, so an f32 frame holds them exactly.
std::vector<dvec3> block_reference(const std::vector<std::uint8_t>& mask, dvec3 clear) {
    std::vector<dvec3> ref(mask.size());
    for (std::size_t i = 0; i < mask.size(); ++i) ref[i] = mask[i] ? dvec3(0.25, 0.5, 0.125 * static_cast<double>(i % 4)) : clear;
    return ref;
}

TEST(ReferenceErrorMetrics, SilhouetteClassificationOnASmallMask) {
    const std::vector<PixelClass> classes = classify_coverage(block_mask(), 7, 7);
    int counts[3] = {0, 0, 0};
    for (PixelClass c : classes) ++counts[static_cast<int>(c)];
    EXPECT_EQ(counts[static_cast<int>(PixelClass::interior)], 1);
    EXPECT_EQ(counts[static_cast<int>(PixelClass::silhouette)], 24);
    EXPECT_EQ(counts[static_cast<int>(PixelClass::background)], 24);
    EXPECT_EQ(classes[3 * 7 + 3], PixelClass::interior);
    EXPECT_EQ(classes[2 * 7 + 2], PixelClass::silhouette);  // covered, uncovered neighbours
    EXPECT_EQ(classes[1 * 7 + 1], PixelClass::silhouette);  // uncovered, a covered diagonal
    EXPECT_EQ(classes[0], PixelClass::background);

    // Neighbours outside the image do not count: a fully covered image is all interior.
    const std::vector<PixelClass> full = classify_coverage(std::vector<std::uint8_t>(12, 1), 4, 3);
    for (PixelClass c : full) EXPECT_EQ(c, PixelClass::interior);
}

TEST(ReferenceErrorMetrics, IdenticalFramesHaveZeroError) {
    const dvec3 clear(0.02, 0.02, 0.03);
    const auto mask = block_mask();
    // The background is compared against the clear colour; in float the clear colour rounds,
    // so give the frame exactly the reference's values and a float-exact clear colour.
    const dvec3 exact_clear = dvec3(glm::vec3(clear));
    const auto reference = block_reference(mask, exact_clear);
    const FrameError e = compare_with_reference(f32_frame(7, 7, reference), reference, mask, exact_clear);
    for (const ErrorStats* s : {&e.interior, &e.silhouette, &e.all}) {
        EXPECT_EQ(s->max_abs, 0.0);
        EXPECT_EQ(s->rmse, 0.0);
        EXPECT_EQ(s->psnr, infinity);
        EXPECT_EQ(s->nan_or_inf, 0u);
    }
    EXPECT_EQ(e.interior.pixels, 1u);
    EXPECT_EQ(e.silhouette.pixels, 24u);
    EXPECT_EQ(e.all.pixels, 49u);
}

TEST(ReferenceErrorMetrics, KnownOffsetGivesExpectedMaxRmseAndPsnr) {
    const dvec3 clear(0.0);
    const auto mask = block_mask();
    const auto reference = block_reference(mask, clear);
    std::vector<dvec3> rendered = reference;
    for (dvec3& v : rendered) v.r += 0.0625;  // exact in float: R off by 1/16 everywhere
    const FrameError e = compare_with_reference(f32_frame(7, 7, rendered), reference, mask, clear);
    const double rmse = 0.0625 / std::sqrt(3.0);  // one channel of three
    for (const ErrorStats* s : {&e.interior, &e.silhouette, &e.all}) {
        EXPECT_NEAR(s->max_abs, 0.0625, 1e-15);
        EXPECT_NEAR(s->rmse, rmse, 1e-15);
        EXPECT_NEAR(s->psnr, -20.0 * std::log10(rmse), 1e-12);
    }

    // Only the uncovered silhouette ring off by 0.5 in all channels: interior untouched.
    rendered = reference;
    const auto classes = classify_coverage(mask, 7, 7);
    int ring = 0;
    for (std::size_t i = 0; i < rendered.size(); ++i)
        if (classes[i] == PixelClass::silhouette && !mask[i]) rendered[i] += dvec3(0.5), ++ring;
    ASSERT_EQ(ring, 16);
    const FrameError s = compare_with_reference(f32_frame(7, 7, rendered), reference, mask, clear);
    EXPECT_EQ(s.interior.max_abs, 0.0);
    EXPECT_NEAR(s.silhouette.max_abs, 0.5, 1e-15);
    EXPECT_NEAR(s.silhouette.rmse, 0.5 * std::sqrt(16.0 / 24.0), 1e-15);
    EXPECT_NEAR(s.all.rmse, 0.5 * std::sqrt(16.0 / 49.0), 1e-15);
}

TEST(ReferenceErrorMetrics, EightBitFramesAreDecodedFromSrgb) {
    Image frame = make_image(2, 1, 3, PixelType::u8, ColorEncoding::srgb);
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = 188;
    const std::vector<dvec3> reference(2, dvec3(0.5028864580325687));
    const std::vector<std::uint8_t> coverage(2, 1);
    const FrameError e = compare_with_reference(frame, reference, coverage, dvec3(0.0));
    EXPECT_LT(e.all.max_abs, 1e-15);
    // Compared in sRGB, 188/255 against 0.5 would be 0.237 off.
    EXPECT_EQ(e.interior.pixels, 2u);
}

TEST(ReferenceErrorMetrics, NanAndInfAreCountedNotPropagated) {
    const dvec3 clear(0.0);
    const auto mask = block_mask();
    auto reference = block_reference(mask, clear);
    std::vector<dvec3> rendered = reference;
    rendered[3 * 7 + 3].g = std::nan("");  // the interior pixel
    rendered[0].b = infinity;              // a background pixel
    reference[2 * 7 + 2].r = std::nan("");  // a covered silhouette pixel of the reference
    reference[0].r = std::nan("");          // not read: uncovered pixels expect the clear colour
    rendered[2 * 7 + 3].r += 0.25;          // one finite error, on the silhouette
    const FrameError e = compare_with_reference(f32_frame(7, 7, rendered), reference, mask, clear);
    EXPECT_EQ(e.interior.nan_or_inf, 1u);
    EXPECT_EQ(e.interior.pixels, 1u);
    EXPECT_EQ(e.interior.rmse, 0.0);
    EXPECT_EQ(e.silhouette.nan_or_inf, 1u);
    EXPECT_EQ(e.all.nan_or_inf, 3u);
    for (const ErrorStats* s : {&e.interior, &e.silhouette, &e.all}) {
        EXPECT_TRUE(std::isfinite(s->max_abs));
        EXPECT_TRUE(std::isfinite(s->rmse));
    }
    EXPECT_NEAR(e.silhouette.max_abs, 0.25, 1e-15);
    EXPECT_NEAR(e.silhouette.rmse, 0.25 / std::sqrt(3.0 * 23.0), 1e-15);  // 23 finite pixels
    EXPECT_NEAR(e.all.rmse, 0.25 / std::sqrt(3.0 * 46.0), 1e-15);
}

TEST(ReferenceErrorMetrics, MismatchedSizesCompareNothing) {
    const auto mask = block_mask();
    const auto reference = block_reference(mask, dvec3(0.0));
    const FrameError e = compare_with_reference(f32_frame(6, 7, std::vector<dvec3>(42)), reference, mask, dvec3(0.0));
    EXPECT_EQ(e.all.max_abs, infinity);
    EXPECT_EQ(e.all.psnr, -infinity);
    EXPECT_EQ(e.interior.pixels, 0u);
    EXPECT_EQ(compare_with_reference(Image{}, {}, {}, dvec3(0.0)).all.rmse, infinity);
}

}  // namespace
}  // namespace tamarin
