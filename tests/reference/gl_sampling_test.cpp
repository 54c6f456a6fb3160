#include "reference/gl_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <string>

namespace tamarin {
namespace {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

void set_f32(Image& image, int x, int y, dvec4 value) {
    for (int c = 0; c < image.channels; ++c) {
        const float f = static_cast<float>(value[c]);
        std::memcpy(image.pixels.data() + (static_cast<std::size_t>(y) * image.width + x) * image.bytes_per_pixel() +
                        4 * static_cast<std::size_t>(c),
                    &f, sizeof f);
    }
}

void set_u8(Image& image, int x, int y, std::initializer_list<int> values) {
    int c = 0;
    for (int v : values)
        image.pixels[(static_cast<std::size_t>(y) * image.width + x) * image.bytes_per_pixel() +
                     static_cast<std::size_t>(c++)] = static_cast<std::uint8_t>(v);
}

// 4 × 4, f32: R = i and G = j in GL texel coordinates (j = 0 is the BOTTOM row, i.e. image
// row 3), B = i + 4j, so every fetch says which texel it came from.
Image indexed_image() {
    Image image = make_image(4, 4, 4, PixelType::f32, ColorEncoding::linear);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const int j = 3 - y;
            set_f32(image, x, y, {x, j, x + 4 * j, 1.0});
        }
    return image;
}

// ---- Wrap and texel selection -------------------------------------------------------------

TEST(ReferenceSampling, WrapFunctionsFollowTable820) {
    // Integer texel coordinate → index for a 4-wide level.
    const struct {
        double coord;
        int repeat, clamp, mirror;
    } cases[] = {{0, 0, 0, 0},  {3, 3, 3, 3},  {-1, 3, 0, 0}, {-2, 2, 0, 1}, {4, 0, 3, 3},
                 {5, 1, 3, 2},  {7, 3, 3, 0},  {8, 0, 3, 0},  {-5, 3, 0, 3}, {-9, 3, 0, 0},
                 {1e12 + 1, 1, 3, 1}};
    for (const auto& c : cases) {
        EXPECT_EQ(wrap_texel(c.coord, 4, SampleWrap::repeat), c.repeat) << c.coord;
        EXPECT_EQ(wrap_texel(c.coord, 4, SampleWrap::clamp), c.clamp) << c.coord;
        EXPECT_EQ(wrap_texel(c.coord, 4, SampleWrap::mirror), c.mirror) << c.coord;
    }
}

TEST(ReferenceSampling, NearestAtKnownPointsForEachWrapMode) {
    const ReferenceTexture2D texture(indexed_image());
    ASSERT_EQ(texture.levels(), 3);
    // s → expected column for repeat, clamp, mirror (u = 4s, i = wrap(⌊u⌋)).
    const struct {
        double s;
        int repeat, clamp, mirror;
    } cases[] = {{0.1, 0, 0, 0},   {0.99, 3, 3, 3},  {-0.1, 3, 0, 0}, {-0.3, 2, 0, 1},
                 {1.1, 0, 3, 3},   {1.3, 1, 3, 2},   {2.1, 0, 3, 0},  {0.5, 2, 2, 2}};
    for (const auto& c : cases) {
        const double t = 0.375;  // row j = 1
        EXPECT_EQ(texture.sample({c.s, t}, SampleFilter::nearest, SampleWrap::repeat).r, c.repeat) << c.s;
        EXPECT_EQ(texture.sample({c.s, t}, SampleFilter::nearest, SampleWrap::clamp).r, c.clamp) << c.s;
        EXPECT_EQ(texture.sample({c.s, t}, SampleFilter::nearest, SampleWrap::mirror).r, c.mirror) << c.s;
        EXPECT_EQ(texture.sample({c.s, t}, SampleFilter::nearest, SampleWrap::repeat).g, 1.0);
        // The same along t.
        EXPECT_EQ(texture.sample({0.125, c.s}, SampleFilter::nearest, SampleWrap::repeat).g, c.repeat) << c.s;
        EXPECT_EQ(texture.sample({0.125, c.s}, SampleFilter::nearest, SampleWrap::mirror).g, c.mirror) << c.s;
    }
}

TEST(ReferenceSampling, BilinearAtKnownPointsForEachWrapMode) {
    const ReferenceTexture2D texture(indexed_image());
    // s → expected R (= interpolated column) for repeat, clamp, mirror (u = 4s − ½).
    const struct {
        double s, repeat, clamp, mirror;
    } cases[] = {
        {0.375, 1.0, 1.0, 1.0},   // a texel centre: exactly that texel
        {0.3, 0.7, 0.7, 0.7},     // between columns 0 and 1, α = 0.7
        {0.0, 1.5, 0.0, 0.0},     // the edge: repeat blends column 3 with 0
        {1.0, 1.5, 3.0, 3.0},
        {-0.125, 3.0, 0.0, 0.0},  // the centre of the texel beyond the edge
        {1.2, 0.3, 3.0, 2.7},     // columns 4, 5 → repeat 0, 1; mirror 3, 2
    };
    for (const auto& c : cases) {
        EXPECT_NEAR(texture.sample({c.s, 0.375}, SampleFilter::bilinear, SampleWrap::repeat).r, c.repeat, 1e-12) << c.s;
        EXPECT_NEAR(texture.sample({c.s, 0.375}, SampleFilter::bilinear, SampleWrap::clamp).r, c.clamp, 1e-12) << c.s;
        EXPECT_NEAR(texture.sample({c.s, 0.375}, SampleFilter::bilinear, SampleWrap::mirror).r, c.mirror, 1e-12) << c.s;
    }
    // Both axes at once: B = i + 4j is bilinear in (i, j), so its sample is exact.
    const dvec4 v = texture.sample({0.3, 0.3}, SampleFilter::bilinear, SampleWrap::clamp);
    EXPECT_NEAR(v.r, 0.7, 1e-12);
    EXPECT_NEAR(v.g, 0.7, 1e-12);
    EXPECT_NEAR(v.b, 0.7 + 4.0 * 0.7, 1e-12);
}

TEST(ReferenceSampling, TZeroIsTheBottomOfTheImage) {
    // Image row 0 (top) white, row 1 (bottom) black, u8 sRGB.
    Image image = make_image(1, 2, 3, PixelType::u8, ColorEncoding::srgb);
    set_u8(image, 0, 0, {255, 255, 255});
    set_u8(image, 0, 1, {0, 0, 0});
    const ReferenceTexture2D texture(image);
    EXPECT_EQ(texture.sample({0.5, 0.25}, SampleFilter::nearest, SampleWrap::clamp).r, 0.0);
    EXPECT_EQ(texture.sample({0.5, 0.75}, SampleFilter::nearest, SampleWrap::clamp).r, 1.0);
    EXPECT_EQ(texture.texel(0, 0, 0).r, 0.0);  // GL row 0 = image row 1
    // The indexed image: image row y is GL row 3 − y, everywhere.
    const Image indexed = indexed_image();
    const ReferenceTexture2D t4(indexed);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            EXPECT_EQ(t4.texel(0, x, 3 - y), linear_texel(indexed, x, y));
            const dvec2 st((x + 0.5) / 4.0, 1.0 - (y + 0.5) / 4.0);
            EXPECT_EQ(t4.sample(st, SampleFilter::nearest, SampleWrap::repeat), linear_texel(indexed, x, y));
        }
}

TEST(ReferenceSampling, SrgbIsDecodedBeforeFiltering) {
    // Black and white side by side, sampled halfway: linear 0.5, not sRGB 0.5 (linear 0.214).
    Image image = make_image(2, 1, 1, PixelType::u8, ColorEncoding::srgb);
    set_u8(image, 0, 0, {0});
    set_u8(image, 1, 0, {255});
    const ReferenceTexture2D texture(image);
    const dvec4 mid = texture.sample({0.5, 0.5}, SampleFilter::bilinear, SampleWrap::clamp);
    EXPECT_NEAR(mid.r, 0.5, 1e-15);
    EXPECT_EQ(mid.g, mid.r);  // grey → RGB
    EXPECT_EQ(mid.a, 1.0);
    EXPECT_GT(std::abs(mid.r - srgb_decode(0.5)), 0.28);

    EXPECT_NEAR(srgb_decode(0.5), 0.21404114048223255, 1e-15);
    EXPECT_NEAR(srgb_decode(188.0 / 255.0), 0.5028864580325687, 1e-15);
    EXPECT_NEAR(srgb_encode(srgb_decode(0.3)), 0.3, 1e-15);

    // Alpha is never decoded; u8 linear images are only scaled.
    Image rgba = make_image(1, 1, 4, PixelType::u8, ColorEncoding::srgb);
    set_u8(rgba, 0, 0, {128, 128, 128, 128});
    const dvec4 texel = linear_texel(rgba, 0, 0);
    EXPECT_NEAR(texel.r, 0.21586050011389926, 1e-15);
    EXPECT_NEAR(texel.a, 128.0 / 255.0, 1e-15);
    rgba.encoding = ColorEncoding::linear;
    EXPECT_NEAR(linear_texel(rgba, 0, 0).r, 128.0 / 255.0, 1e-15);
}

TEST(ReferenceSampling, MipLevelsAverageInLinearSpace) {
    // The generator's checker with one texel per cell: light and dark alternate, so every
    // level below the base is their LINEAR mean (a gamma-space mip would be far darker).
    const Image checker = generate_checker(4, 4);
    const ReferenceTexture2D texture(checker);
    ASSERT_EQ(texture.levels(), 3);
    EXPECT_EQ(texture.width(1), 2);
    EXPECT_EQ(texture.width(2), 1);
    const dvec3 light(0.8069522576692516, 0.6866853124353135, 0.43415363617474895);  // E8 D8 B0
    const dvec3 dark(0.021219010376003555, 0.04518620438567554, 0.12743768043564743);  // 28 3C 64
    const dvec3 mean = 0.5 * (light + dark);
    for (int level = 1; level < 3; ++level)
        for (int j = 0; j < texture.height(level); ++j)
            for (int i = 0; i < texture.width(level); ++i)
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(texture.texel(level, i, j)[c], mean[c], 1e-15);
    const double gamma_space_mean = srgb_decode(0.5 * ((0xE8 + 0x28) / 255.0));
    EXPECT_GT(mean.r - gamma_space_mean, 0.05);

    // λ picks and blends levels: at a light texel's centre (image (0, 0), GL (0, 3)).
    const dvec2 light_centre(0.125, 0.875);
    auto r_at = [&](double lod) { return texture.sample(light_centre, SampleFilter::trilinear, SampleWrap::repeat, lod).r; };
    EXPECT_NEAR(r_at(-1.0), light.r, 1e-15);  // magnification: the base level
    EXPECT_NEAR(r_at(0.0), light.r, 1e-15);
    EXPECT_NEAR(r_at(0.25), 0.75 * light.r + 0.25 * mean.r, 1e-15);
    EXPECT_NEAR(r_at(1.0), mean.r, 1e-15);
    EXPECT_NEAR(r_at(40.0), mean.r, 1e-15);  // past the last level
    EXPECT_NEAR(r_at(std::nan("")), light.r, 1e-15);
    // The other filters ignore λ, and so does a texture built without mipmaps.
    EXPECT_NEAR(texture.sample(light_centre, SampleFilter::bilinear, SampleWrap::repeat, 2.0).r, light.r, 1e-15);
    const ReferenceTexture2D single(checker, /*mipmaps=*/false);
    EXPECT_EQ(single.levels(), 1);
    EXPECT_NEAR(single.sample(light_centre, SampleFilter::trilinear, SampleWrap::repeat, 2.0).r, light.r, 1e-15);
}

TEST(ReferenceSampling, MipChainSizesAndOddReduction) {
    EXPECT_EQ(ReferenceTexture2D(make_image(256, 256, 3, PixelType::u8, ColorEncoding::srgb)).levels(), 9);
    const ReferenceTexture2D odd(make_image(5, 3, 3, PixelType::u8, ColorEncoding::srgb));
    ASSERT_EQ(odd.levels(), 3);  // 5×3, 2×1, 1×1: max(1, ⌊size / 2⌋)
    EXPECT_EQ(odd.width(1), 2);
    EXPECT_EQ(odd.height(1), 1);
    // An odd size is reduced by a bilinear sample at the destination texel's centre (the rule
    // of a linear-blit mipmap generator): 3 → 1 takes the middle texel, not the mean.
    Image row = make_image(3, 1, 1, PixelType::f32, ColorEncoding::linear);
    set_f32(row, 0, 0, dvec4(0.0));
    set_f32(row, 1, 0, dvec4(3.0));
    set_f32(row, 2, 0, dvec4(9.0));
    EXPECT_EQ(ReferenceTexture2D(row).texel(1, 0, 0).r, 3.0);
}

TEST(ReferenceSampling, LodFromDerivatives) {
    const ReferenceTexture2D texture(make_image(256, 128, 3, PixelType::u8, ColorEncoding::srgb));
    EXPECT_NEAR(texture.lod({1.0 / 256, 0.0}, {0.0, 1.0 / 128}), 0.0, 1e-15);
    EXPECT_NEAR(texture.lod({4.0 / 256, 0.0}, {0.0, 1.0 / 128}), 2.0, 1e-15);
    EXPECT_NEAR(texture.lod({0.0, 0.0}, {0.0, 0.5 / 128}), -1.0, 1e-15);
    EXPECT_NEAR(texture.lod({3.0 / 256, 4.0 / 128}, {0.0, 0.0}), std::log2(5.0), 1e-15);
}

TEST(ReferenceSampling, LargeRepeatCoordinatesAndBadInput) {
    const ReferenceTexture2D texture(indexed_image());
    const dvec4 near_origin = texture.sample({0.3, 0.6}, SampleFilter::bilinear, SampleWrap::repeat);
    const dvec4 far_away = texture.sample({1e5 + 0.3, -1e5 + 0.6}, SampleFilter::bilinear, SampleWrap::repeat);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(far_away[c], near_origin[c], 1e-9);
    EXPECT_TRUE(std::isnan(texture.sample({std::nan(""), 0.5}, SampleFilter::nearest, SampleWrap::repeat).r));
    EXPECT_TRUE(std::isnan(texture.sample({0.5, INFINITY}, SampleFilter::bilinear, SampleWrap::clamp).r));
    // An incomplete texture samples as GL's (0, 0, 0, 1).
    const ReferenceTexture2D empty{Image{}};
    EXPECT_EQ(empty.levels(), 0);
    EXPECT_EQ(empty.sample({0.5, 0.5}, SampleFilter::trilinear, SampleWrap::repeat, 1.0), dvec4(0, 0, 0, 1));
}

// ---- Cube maps ----------------------------------------------------------------------------

CubeImage cube_of(int size, const std::function<dvec4(int face, int i, int j)>& texel) {
    CubeImage cube;
    for (int f = 0; f < 6; ++f) {
        Image& face = cube.faces[static_cast<std::size_t>(f)];
        face = make_image(size, size, 4, PixelType::f32, ColorEncoding::linear);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) set_f32(face, i, j, texel(f, i, j));
    }
    return cube;
}

TEST(ReferenceCubeSampling, FaceSelectionAtFaceCentres) {
    const ReferenceCubeTexture cube(cube_of(4, [](int f, int, int) { return dvec4(f, 0, 0, 1); }));
    const dvec3 centres[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f)
        for (SampleFilter filter : {SampleFilter::nearest, SampleFilter::bilinear, SampleFilter::trilinear})
            for (bool seamless : {false, true})
                EXPECT_EQ(cube.sample(3.0 * centres[f], filter, seamless, 1.5).r, f) << f;
}

TEST(ReferenceCubeSampling, FaceTexelsFollowTheSpecTable) {
    // R = column, G = row of each face image (stored top row first, uploaded unflipped).
    const ReferenceCubeTexture cube(cube_of(4, [](int f, int i, int j) { return dvec4(i, j, f, 1); }));
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const dvec3 dir = cube_face_direction(f, (i + 0.5) / 4, (j + 0.5) / 4);
                EXPECT_EQ(cube.sample(dir, false, false), dvec4(i, j, f, 1));
                const dvec4 bilinear = cube.sample(dir, true, true);
                for (int c = 0; c < 4; ++c) EXPECT_NEAR(bilinear[c], dvec4(i, j, f, 1)[c], 1e-12);
            }
    // Straight from the table: +X, sc = −rz, tc = −ry. (1, 0.5, −0.5): s = 0.75, t = 0.25, so
    // column 3, row 1 — the upper half of the +X image looks towards +Y.
    EXPECT_EQ(cube.sample(dvec3(1.0, 0.5, -0.5), false, false), dvec4(3, 1, 0, 1));
    // −Y: sc = rx, tc = −rz. (0.5, −1, 0.5): s = 0.75, t = 0.25.
    EXPECT_EQ(cube.sample(dvec3(0.5, -1.0, 0.5), false, false), dvec4(3, 1, 3, 1));
}

CubeImage random_cube(int size) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    return cube_of(size, [&](int, int, int) { return dvec4(unit(rng), unit(rng), unit(rng), 1.0); });
}

TEST(ReferenceCubeSampling, SeamlessFilteringIsContinuousAcrossEdgesAndCorners) {
    const int n = 8;
    const CubeImage image = random_cube(n);
    const ReferenceCubeTexture cube(image);
    // Along the +X / +Z edge (x = z): samples just either side agree with seamless filtering.
    double worst_seamless = 0.0, worst_clamped = 0.0;
    for (int k = 0; k <= 40; ++k) {
        const double y = -0.95 + k * 0.0475;
        const dvec3 on_x(1.0 + 1e-10, y, 1.0), on_z(1.0, y, 1.0 + 1e-10);
        ASSERT_EQ(direction_to_cube(on_x).face, CubeFace::pos_x);
        ASSERT_EQ(direction_to_cube(on_z).face, CubeFace::pos_z);
        worst_seamless = std::max(worst_seamless, glm::length(cube.sample(on_x, true, true) - cube.sample(on_z, true, true)));
        worst_clamped = std::max(worst_clamped, glm::length(cube.sample(on_x, true, false) - cube.sample(on_z, true, false)));
    }
    EXPECT_LT(worst_seamless, 1e-6);
    EXPECT_GT(worst_clamped, 0.05);  // the test can tell: clamped edges do jump

    // On the edge at a texel centre along it: half the +X edge texel, half the +Z one.
    const int j = 5;
    const double y = 1.0 - 2.0 * (j + 0.5) / n;  // t = (1 − y) / 2 on both faces
    const dvec4 expected = 0.5 * (linear_texel(image.faces[0], 0, j) + linear_texel(image.faces[4], n - 1, j));
    const dvec4 got = cube.sample(dvec3(1.0 + 1e-13, y, 1.0), true, true);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], expected[c], 1e-9);

    // The (+1, +1, +1) corner: all three faces give the mean of their three corner texels.
    const dvec4 corner = (linear_texel(image.faces[0], 0, 0) + linear_texel(image.faces[2], n - 1, n - 1) +
                          linear_texel(image.faces[4], n - 1, 0)) / 3.0;
    for (const dvec3 dir : {dvec3(1.0 + 1e-12, 1.0, 1.0), dvec3(1.0, 1.0 + 1e-12, 1.0), dvec3(1.0, 1.0, 1.0 + 1e-12)}) {
        const dvec4 v = cube.sample(dir, true, true);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(v[c], corner[c], 1e-9) << dir.x << dir.y << dir.z;
    }
    // Continuity holds at every level of the chain.
    for (double lod : {1.0, 2.0, 2.5}) {
        const dvec3 on_x(1.0 + 1e-10, 0.3, 1.0), on_z(1.0, 0.3, 1.0 + 1e-10);
        EXPECT_LT(glm::length(cube.sample(on_x, SampleFilter::trilinear, true, lod) -
                              cube.sample(on_z, SampleFilter::trilinear, true, lod)), 1e-6) << lod;
    }
}

TEST(ReferenceCubeSampling, MipLevelsAndIncompleteCubes) {
    // 2 × 2 faces of 0/1 texels: level 1 is 0.5 everywhere.
    const ReferenceCubeTexture cube(cube_of(2, [](int, int i, int j) { return dvec4((i + j) % 2, 0, 0, 1); }));
    ASSERT_EQ(cube.levels(), 2);
    EXPECT_EQ(cube.size(1), 1);
    EXPECT_NEAR(cube.sample(dvec3(0, 0, 1), SampleFilter::trilinear, true, 1.0).r, 0.5, 1e-15);
    EXPECT_NEAR(cube.sample(dvec3(0, 0, 1), SampleFilter::trilinear, true, 0.5).r, 0.5, 1e-15);

    EXPECT_EQ(ReferenceCubeTexture(random_cube(8), /*mipmaps=*/false).levels(), 1);
    CubeImage mismatched = random_cube(4);
    mismatched.faces[3] = make_image(2, 2, 4, PixelType::f32, ColorEncoding::linear);
    EXPECT_EQ(ReferenceCubeTexture(mismatched).sample(dvec3(1, 0, 0), true, true), dvec4(0, 0, 0, 1));
    EXPECT_EQ(ReferenceCubeTexture(CubeImage{}).levels(), 0);
    EXPECT_TRUE(std::isnan(cube.sample(dvec3(NAN, 0, 1), true, true).r));
}

}  // namespace
}  // namespace tamarin
