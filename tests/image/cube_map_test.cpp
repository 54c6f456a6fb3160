#include "image/cube_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "random_directions.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;
using glm::dvec2;
using glm::dvec3;

constexpr double pi = std::numbers::pi;

// Every sweep uses one fixed seed, so a failure reproduces.
std::vector<dvec3> random_directions(int count) { return testing::random_directions(count, 1234u); }

void expect_near(const dvec3& actual, const dvec3& expected, double tolerance,
                 const std::string& what = "") {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
    EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
    EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

// A smooth test environment: each component is linear in the direction, so it is
// 0.5-Lipschitz per channel and its second derivatives in (φ, θ) are bounded by 0.5.
dvec3 smooth_fn(const dvec3& d) { return 0.5 * (d + 1.0); }

// Texel channel c as float (f32 images) or in [0, 1] units (u8).
float texel(const Image& image, int x, int y, int c) {
    const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * image.channels + c;
    if (image.type == PixelType::u8) return static_cast<float>(image.pixels[i]) / 255.0f;
    float v;
    std::memcpy(&v, image.pixels.data() + i * sizeof(float), sizeof v);
    return v;
}

dvec3 texel_rgb(const Image& image, int x, int y) {
    return {texel(image, x, y, 0), texel(image, x, y, 1), texel(image, x, y, 2)};
}

double max_channel_difference(const dvec3& a, const dvec3& b) {
    const dvec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

// f32 → u8 in the given encoding, with the module's own rounding rules.
Image to_u8(const Image& f32, ColorEncoding encoding) {
    Image out = make_image(f32.width, f32.height, f32.channels, PixelType::u8, encoding);
    for (int y = 0; y < f32.height; ++y)
        for (int x = 0; x < f32.width; ++x)
            for (int c = 0; c < f32.channels; ++c) {
                float v = texel(f32, x, y, c);
                if (encoding == ColorEncoding::srgb && c < 3) v = linear_to_srgb(v);
                out.pixels[(static_cast<std::size_t>(y) * f32.width + x) * f32.channels + c] =
                    static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
            }
    return out;
}

// ---- Cube face directions ----

TEST(CubeMap, FaceCentresAreTheAxes) {
    const dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        expect_near(cube_face_direction(f, 0.5, 0.5), axes[f], 1e-15, cube_face_name(f));
        const CubeCoord c = direction_to_cube(axes[f]);
        EXPECT_EQ(static_cast<int>(c.face), f);
        EXPECT_DOUBLE_EQ(c.s, 0.5);
        EXPECT_DOUBLE_EQ(c.t, 0.5);
    }
}

TEST(CubeMap, GlSpecTableSpotChecks) {
    // Corners (s, t) = (0, 0), i.e. the top-left texel of each stored face, worked out from the
    // spec's table with sc = 2s − 1 = −1 and tc = 2t − 1 = −1:
    //   +X: sc = −rz, tc = −ry → rz = +1, ry = +1 → (1, 1, 1)
    //   −X: sc = +rz, tc = −ry → rz = −1, ry = +1 → (−1, 1, −1)
    //   +Y: sc = +rx, tc = +rz → rx = −1, rz = −1 → (−1, 1, −1)
    //   −Y: sc = +rx, tc = −rz → rx = −1, rz = +1 → (−1, −1, 1)
    //   +Z: sc = +rx, tc = −ry → rx = −1, ry = +1 → (−1, 1, 1)
    //   −Z: sc = −rx, tc = −ry → rx = +1, ry = +1 → (1, 1, −1)
    const dvec3 top_left[6] = {{1, 1, 1},   {-1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1}, {-1, 1, 1},  {1, 1, -1}};
    for (int f = 0; f < 6; ++f)
        expect_near(cube_face_direction(f, 0.0, 0.0), glm::normalize(top_left[f]), 1e-15,
                    cube_face_name(f));
    // The top rows of the four side faces look up (+Y), so they stand upright when stored.
    for (int f : {0, 1, 4, 5}) EXPECT_GT(cube_face_direction(f, 0.5, 0.01).y, 0.0);
    // +Y's bottom row (t → 1) borders +Z, −Y's top row (t → 0) borders +Z too.
    expect_near(cube_face_direction(CubeFace::pos_y, 0.5, 1.0), glm::normalize(dvec3(0, 1, 1)),
                1e-15);
    expect_near(cube_face_direction(CubeFace::neg_y, 0.5, 0.0), glm::normalize(dvec3(0, -1, 1)),
                1e-15);
    // +X, s = 1: sc = 1 → rz = −1.
    expect_near(cube_face_direction(CubeFace::pos_x, 1.0, 0.5), glm::normalize(dvec3(1, 0, -1)),
                1e-15);
}

TEST(CubeMap, FaceCoordinatesRoundTrip) {
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j <= 20; ++j)
            for (int i = 0; i <= 20; ++i) {
                // Strictly inside the face, where the major axis is unique.
                const double s = 0.005 + 0.99 * i / 20.0, t = 0.005 + 0.99 * j / 20.0;
                const dvec3 d = cube_face_direction(f, s, t);
                EXPECT_NEAR(glm::length(d), 1.0, 1e-15);
                const CubeCoord c = direction_to_cube(d);
                ASSERT_EQ(static_cast<int>(c.face), f) << s << ", " << t;
                EXPECT_NEAR(c.s, s, 1e-14);
                EXPECT_NEAR(c.t, t, 1e-14);
            }
}

TEST(CubeMap, DirectionsRoundTrip) {
    for (const dvec3& d : random_directions(5000)) {
        const CubeCoord c = direction_to_cube(d);
        EXPECT_GE(c.s, 0.0);
        EXPECT_LE(c.s, 1.0);
        EXPECT_GE(c.t, 0.0);
        EXPECT_LE(c.t, 1.0);
        expect_near(cube_face_direction(c.face, c.s, c.t), d, 1e-14);
        // Any length gives the same answer.
        const CubeCoord scaled = direction_to_cube(d * 37.5);
        EXPECT_EQ(scaled.face, c.face);
        EXPECT_NEAR(scaled.s, c.s, 1e-15);
        EXPECT_NEAR(scaled.t, c.t, 1e-15);
    }
}

TEST(CubeMap, TiesPreferXThenYThenZ) {
    EXPECT_EQ(direction_to_cube({1, 1, 0}).face, CubeFace::pos_x);
    EXPECT_EQ(direction_to_cube({-1, 1, 1}).face, CubeFace::neg_x);
    EXPECT_EQ(direction_to_cube({0, -1, 1}).face, CubeFace::neg_y);
    EXPECT_EQ(direction_to_cube({0, 1, -1}).face, CubeFace::pos_y);
    // A tie lies on the shared edge, so the other face would give the same direction.
    const CubeCoord c = direction_to_cube({1, 1, 0});
    EXPECT_DOUBLE_EQ(c.s, 0.5);
    EXPECT_DOUBLE_EQ(c.t, 0.0);
    expect_near(cube_face_direction(CubeFace::pos_y, 1.0, 0.5), glm::normalize(dvec3(1, 1, 0)),
                1e-15);
    // Zero and non-finite directions count as +Y.
    for (const dvec3& d : {dvec3(0.0), dvec3(std::nan(""), 0, 0), dvec3(INFINITY, 1, 0)}) {
        const CubeCoord z = direction_to_cube(d);
        EXPECT_EQ(z.face, CubeFace::pos_y);
        EXPECT_EQ(z.s, 0.5);
        EXPECT_EQ(z.t, 0.5);
    }
}

// ---- Equirectangular and sphere-map conventions ----

TEST(CubeMap, EquirectConvention) {
    auto expect_uv = [](dvec3 d, double u, double v) {
        const dvec2 uv = direction_to_equirect(d);
        EXPECT_NEAR(uv.x, u, 1e-15) << d.x << " " << d.y << " " << d.z;
        EXPECT_NEAR(uv.y, v, 1e-15) << d.x << " " << d.y << " " << d.z;
    };
    expect_uv({0, 0, -1}, 0.5, 0.5);  // −Z in the middle
    expect_uv({1, 0, 0}, 0.75, 0.5);
    expect_uv({-1, 0, 0}, 0.25, 0.5);
    expect_uv({0, 1, 0}, 0.5, 0.0);  // top row is +Y
    expect_uv({0, -1, 0}, 0.5, 1.0);
    expect_uv({0, 0, 0}, 0.5, 0.0);  // zero counts as +Y
    EXPECT_NEAR(direction_to_equirect({0, 0, 1}).x, 1.0, 1e-15);   // the seam at +Z
    EXPECT_NEAR(direction_to_equirect({-1e-12, 0, 1}).x, 0.0, 1e-12);

    for (const dvec3& d : random_directions(2000)) {
        const dvec2 uv = direction_to_equirect(d);
        expect_near(equirect_direction(uv.x, uv.y), d, 1e-14);
    }
    for (int j = 1; j < 20; ++j)
        for (int i = 0; i <= 20; ++i) {
            const double u = 0.01 + 0.98 * i / 20.0, v = j / 20.0;
            const dvec3 d = equirect_direction(u, v);
            EXPECT_NEAR(glm::length(d), 1.0, 1e-15);
            const dvec2 uv = direction_to_equirect(d);
            EXPECT_NEAR(uv.x, u, 1e-14);
            EXPECT_NEAR(uv.y, v, 1e-14);
        }
}

TEST(CubeMap, SphereMapConvention) {
    // The centre reflects straight back at the viewer; the rim reflects away from it.
    expect_near(sphere_map_direction(0.5, 0.5), {0, 0, 1}, 1e-15);
    const dvec2 centre = direction_to_sphere_map({0, 0, 1});
    EXPECT_DOUBLE_EQ(centre.x, 0.5);
    EXPECT_DOUBLE_EQ(centre.y, 0.5);
    expect_near(sphere_map_direction(1.0, 0.5), {0, 0, -1}, 1e-15);
    expect_near(sphere_map_direction(0.5, 0.0), {0, 0, -1}, 1e-15);
    expect_near(sphere_map_direction(0.5 + 0.5 * std::cos(1.0), 0.5 + 0.5 * std::sin(1.0)),
                {0, 0, -1}, 1e-7);
    // Outside the disc: clamped to the rim.
    expect_near(sphere_map_direction(0.0, 0.0), {0, 0, -1}, 0.0);
    expect_near(sphere_map_direction(1.0, 1.0), {0, 0, -1}, 0.0);
    const dvec2 rim = direction_to_sphere_map({0, 0, -1});
    EXPECT_EQ(rim.x, 1.0);
    EXPECT_EQ(rim.y, 0.5);
    // GL's formula: R = (1, 0, 0) → m = 2√2, s = 1/(2√2) + 0.5; t grows upwards (+Y).
    EXPECT_NEAR(direction_to_sphere_map({1, 0, 0}).x, 0.5 + 1.0 / (2.0 * std::sqrt(2.0)), 1e-15);
    EXPECT_NEAR(direction_to_sphere_map({0, 1, 0}).y, 0.5 + 1.0 / (2.0 * std::sqrt(2.0)), 1e-15);

    for (const dvec3& d : random_directions(2000)) {
        if (d.z < -0.999) continue;  // the rim squeezes these together
        const dvec2 st = direction_to_sphere_map(d);
        EXPECT_LE(glm::length(st - 0.5), 0.5 + 1e-15);
        expect_near(sphere_map_direction(st.x, st.y), d, 1e-12);
    }
    for (int j = 0; j <= 20; ++j)
        for (int i = 0; i <= 20; ++i) {
            const double s = i / 20.0, t = j / 20.0;
            if (glm::length(dvec2(s, t) - 0.5) > 0.475) continue;
            const dvec3 d = sphere_map_direction(s, t);
            EXPECT_NEAR(glm::length(d), 1.0, 1e-14);
            const dvec2 st = direction_to_sphere_map(d);
            EXPECT_NEAR(st.x, s, 1e-13);
            EXPECT_NEAR(st.y, t, 1e-13);
        }
}

// ---- Generators ----

TEST(CubeMap, GenerateCubeSamplesTexelCentres) {
    const CubeImage cube = generate_cube(smooth_fn, 8, 1);
    ASSERT_EQ(cube.size(), 8);
    for (int f = 0; f < 6; ++f) {
        const Image& face = cube.faces[f];
        ASSERT_EQ(face.width, 8);
        ASSERT_EQ(face.height, 8);
        EXPECT_EQ(face.channels, 4);
        EXPECT_EQ(face.type, PixelType::f32);
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) {
                const dvec3 expected =
                    smooth_fn(cube_face_direction(f, (i + 0.5) / 8, (j + 0.5) / 8));
                expect_near(texel_rgb(face, i, j), expected, 1e-7);
                EXPECT_EQ(texel(face, i, j, 3), 1.0f);
            }
    }
    // Supersampling: the mean over a 2 × 2 grid inside the texel.
    const CubeImage fine = generate_cube(smooth_fn, 4, 2);
    dvec3 mean(0.0);
    for (double b : {0.25, 0.75})
        for (double a : {0.25, 0.75})
            mean += smooth_fn(cube_face_direction(3, (1 + a) / 4, (2 + b) / 4));
    expect_near(texel_rgb(fine.faces[3], 1, 2), mean / 4.0, 1e-7);
    EXPECT_TRUE(generate_cube(smooth_fn, 0).faces[0].empty());
}

TEST(CubeMap, GenerateEquirectSamplesTexelCentres) {
    const Image image = generate_equirect(smooth_fn, 64);
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 32);
    EXPECT_EQ(image.channels, 4);
    EXPECT_EQ(image.type, PixelType::f32);
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 64; ++i)
            expect_near(texel_rgb(image, i, j),
                        smooth_fn(equirect_direction((i + 0.5) / 64, (j + 0.5) / 32)), 1e-7);
    // −Z in the middle, +Y at the top.
    expect_near(texel_rgb(image, 32, 16), smooth_fn({0, 0, -1}), 0.05);
    EXPECT_GT(texel(image, 10, 0, 1), 0.99f);
}

TEST(CubeMap, GenerateSphereMapFollowsTheCamera) {
    // A camera turned 90° to the left: eye −Z looks along world −X, eye +X is world −Z.
    const glm::dmat3 eye_to_world(dvec3(0, 0, -1), dvec3(0, 1, 0), dvec3(1, 0, 0));
    const int n = 65;  // odd, so one texel sits exactly at the centre
    const Image image = generate_sphere_map(smooth_fn, eye_to_world, n, 1);
    ASSERT_EQ(image.width, n);
    ASSERT_EQ(image.height, n);
    EXPECT_EQ(image.type, PixelType::f32);
    // The centre reflects back towards the viewer: eye +Z = world +X.
    expect_near(texel_rgb(image, 32, 32), smooth_fn({1, 0, 0}), 1e-7);
    // Corners are outside the disc and take the rim direction, eye −Z = world −X.
    for (int y : {0, n - 1})
        for (int x : {0, n - 1}) expect_near(texel_rgb(image, x, y), smooth_fn({-1, 0, 0}), 1e-7);
    // Row 0 is the top (t near 1): it reflects upwards.
    const dvec3 top = eye_to_world * sphere_map_direction(0.5, 1.0 - 0.5 / n);
    EXPECT_GT(top.y, 0.0);
    expect_near(texel_rgb(image, 32, 0), smooth_fn(top), 1e-7);
    // Right of centre reflects towards eye +X, i.e. world −Z.
    EXPECT_LT(texel(image, 48, 32, 2), 0.5f);
}

// ---- Crosses ----

bool same_pixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels &&
           a.type == b.type && a.encoding == b.encoding && a.pixels == b.pixels;
}

TEST(CubeMap, CrossesRoundTripExactly) {
    const CubeImage cube = generate_cube(smooth_fn, 16, 1);
    for (CrossLayout layout : {CrossLayout::horizontal, CrossLayout::vertical}) {
        const Image cross = make_cross(cube, layout);
        const bool horizontal = layout == CrossLayout::horizontal;
        EXPECT_EQ(cross.width, horizontal ? 64 : 48);
        EXPECT_EQ(cross.height, horizontal ? 48 : 64);
        const auto back = cube_from_cross(cross, "cross.exr");
        ASSERT_TRUE(back.ok()) << format_diagnostic(back.error());
        for (int f = 0; f < 6; ++f)
            EXPECT_TRUE(same_pixels(back->faces[f], cube.faces[f])) << cube_face_name(f);
        // Blocks outside the cross are empty: the top-left block.
        EXPECT_EQ(texel(cross, 3, 3, 3), 0.0f);
    }
    // 8-bit crosses keep their type and encoding.
    CubeImage u8;
    for (int f = 0; f < 6; ++f) u8.faces[f] = to_u8(cube.faces[f], ColorEncoding::srgb);
    const auto back = cube_from_cross(make_cross(u8, CrossLayout::vertical), "cross.png");
    ASSERT_TRUE(back.ok());
    for (int f = 0; f < 6; ++f) EXPECT_TRUE(same_pixels(back->faces[f], u8.faces[f]));
}

// Block (column, row) of a cross meets block (column2, row2) along one of its edges; the texels
// on both sides of the edge should show nearly the same direction.
struct Seam {
    int column, row, column2, row2;
    const char* name;
};

// Largest per-channel difference across every texel pair straddling the seams.
double worst_seam(const Image& cross, int n, const std::vector<Seam>& seams) {
    double worst = 0.0;
    for (const Seam& s : seams)
        for (int k = 0; k < n; ++k) {
            int x1, y1, x2, y2;
            if (s.row == s.row2) {  // side by side: last column of the left, first of the right
                x1 = s.column * n + n - 1, y1 = s.row * n + k;
                x2 = s.column2 * n, y2 = s.row2 * n + k;
            } else {  // stacked: last row of the upper, first row of the lower
                x1 = s.column * n + k, y1 = s.row * n + n - 1;
                x2 = s.column2 * n + k, y2 = s.row2 * n;
            }
            worst = std::max(worst, max_channel_difference(texel_rgb(cross, x1, y1),
                                                           texel_rgb(cross, x2, y2)));
        }
    return worst;
}

TEST(CubeMap, CrossesAreSeamless) {
    const int n = 32;
    const CubeImage cube = generate_cube(smooth_fn, n, 1);
    // Two texel centres straddling a correct seam lie half a texel (1/n in face-plane units)
    // from the same edge point; the sphere is closer than the tangent planes, so the two unit
    // directions are at most 2/n apart and, with smooth_fn 0.5-Lipschitz, the texels at most
    // 1/n. A wrong orientation puts the texels a large fraction of the cube apart.
    const double bound = 1.0 / n + 1e-6;
    const std::vector<Seam> horizontal = {
        {0, 1, 1, 1, "-X|+Z"}, {1, 1, 2, 1, "+Z|+X"}, {2, 1, 3, 1, "+X|-Z"},
        {1, 0, 1, 1, "+Y/+Z"}, {1, 1, 1, 2, "+Z/-Y"}};
    const Image h = make_cross(cube, CrossLayout::horizontal);
    EXPECT_LE(worst_seam(h, n, horizontal), bound);
    // −Z's right edge wraps around to −X's left edge.
    double wrap = 0.0;
    for (int y = n; y < 2 * n; ++y)
        wrap = std::max(wrap,
                        max_channel_difference(texel_rgb(h, 4 * n - 1, y), texel_rgb(h, 0, y)));
    EXPECT_LE(wrap, bound);

    const std::vector<Seam> vertical = {
        {0, 1, 1, 1, "-X|+Z"}, {1, 1, 2, 1, "+Z|+X"}, {1, 0, 1, 1, "+Y/+Z"},
        {1, 1, 1, 2, "+Z/-Y"}, {1, 2, 1, 3, "-Y/-Z"}};
    const Image v = make_cross(cube, CrossLayout::vertical);
    EXPECT_LE(worst_seam(v, n, vertical), bound);

    // The check has teeth: a +Y face turned by 180° breaks its seam with +Z.
    CubeImage turned = cube;
    Image& top = turned.faces[2];
    const std::size_t bpp = top.bytes_per_pixel();
    for (std::size_t a = 0, b = top.pixels.size() - bpp; a < b; a += bpp, b -= bpp)
        std::swap_ranges(top.pixels.begin() + static_cast<std::ptrdiff_t>(a),
                         top.pixels.begin() + static_cast<std::ptrdiff_t>(a + bpp),
                         top.pixels.begin() + static_cast<std::ptrdiff_t>(b));
    EXPECT_GT(worst_seam(make_cross(turned, CrossLayout::horizontal), n, {{1, 0, 1, 1, "+Y/+Z"}}),
              10 * bound);
}

// ---- Equirectangular to cube ----

double worst_difference(const CubeImage& a, const CubeImage& b) {
    double worst = 0.0;
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < a.size(); ++y)
            for (int x = 0; x < a.size(); ++x)
                worst = std::max(worst, max_channel_difference(texel_rgb(a.faces[f], x, y),
                                                               texel_rgb(b.faces[f], x, y)));
    return worst;
}

TEST(CubeMap, CubeFromEquirectMatchesDirectGeneration) {
    // Bilinear interpolation of a C² function errs by at most (h_φ²·max|f_φφ| +
    // h_θ²·max|f_θθ|) / 8 (h = one texel in radians). For smooth_fn both second derivatives
    // are bounded by 0.5, and a 128 × 64 image has h_φ = h_θ = π/64, so the error is at most
    // 0.5·2·(π/64)²/8 ≈ 3.0e-4. (No face texel centre of a 32² face is within the half-texel
    // polar rows where v is clamped.)
    const int n = 32;
    const auto cube = cube_from_equirect(generate_equirect(smooth_fn, 128), n, "sky.exr");
    ASSERT_TRUE(cube.ok()) << format_diagnostic(cube.error());
    ASSERT_EQ(cube->size(), n);
    EXPECT_EQ(cube->faces[0].type, PixelType::f32);
    EXPECT_EQ(cube->faces[0].channels, 4);
    const double bound = 0.5 * 2.0 * (pi / 64) * (pi / 64) / 8.0 + 1e-6;
    const double error = worst_difference(*cube, generate_cube(smooth_fn, n, 1));
    EXPECT_LE(error, bound);
    EXPECT_GT(error, 1e-6);  // it really resampled
    EXPECT_EQ(texel(cube->faces[0], 3, 4, 3), 1.0f);

    // A source twice as fine gets 2 × 2 taps per face texel, at the same sub-texel positions
    // generate_cube uses for samples_per_axis = 2; each tap errs by a quarter of the above.
    const auto fine = cube_from_equirect(generate_equirect(smooth_fn, 256), n, "sky.exr");
    ASSERT_TRUE(fine.ok());
    EXPECT_LE(worst_difference(*fine, generate_cube(smooth_fn, n, 2)), bound / 4.0 + 1e-6);
}

TEST(CubeMap, CubeFromEquirectKeepsSrgbBytes) {
    // Colour in [0.25, 0.75] keeps the sRGB curve's slope near 1, so: the source's rounding
    // (half a step), the bilinear error (< 1e-4) and the result's rounding (half a step) stay
    // within the golden tolerance of 1.5 steps.
    const RadianceFn fn = [](const dvec3& d) { return 0.25 + 0.5 * smooth_fn(d); };
    const Image source = to_u8(generate_equirect(fn, 128), ColorEncoding::srgb);
    const auto cube = cube_from_equirect(source, 32, "sky.png");
    ASSERT_TRUE(cube.ok()) << format_diagnostic(cube.error());
    const CubeImage exact = generate_cube(fn, 32, 1);
    for (int f = 0; f < 6; ++f) {
        const Image& face = cube->faces[f];
        EXPECT_EQ(face.type, PixelType::u8);
        EXPECT_EQ(face.encoding, ColorEncoding::srgb);
        const auto r = compare_images(face, to_u8(exact.faces[f], ColorEncoding::srgb), 1.5 / 255);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r->failing_pixels, 0u) << cube_face_name(f) << " max " << r->max_error * 255;
        EXPECT_EQ(texel(face, 0, 0, 3), 1.0f);  // alpha stays as stored
    }
}

// ---- Errors ----

void expect_error(const Diagnostic& d, const std::string& file, const std::string& message) {
    EXPECT_EQ(d.severity, Severity::error);
    EXPECT_EQ(d.file, file);
    EXPECT_EQ(d.message, message);
}

TEST(CubeMap, CrossErrors) {
    const Image u8_500x300 = make_image(500, 300, 4, PixelType::u8, ColorEncoding::srgb);
    const auto wrong = cube_from_cross(u8_500x300, "x.png");
    ASSERT_FALSE(wrong.ok());
    expect_error(wrong.error(), "x.png",
                 "'x.png' is 500x300; a cube cross must be 4:3 (horizontal) or 3:4 (vertical)");
    const auto square = cube_from_cross(generate_checker(64, 4), "s.png");
    ASSERT_FALSE(square.ok());
    EXPECT_EQ(square.error().message,
              "'s.png' is 64x64; a cube cross must be 4:3 (horizontal) or 3:4 (vertical)");
    const auto empty = cube_from_cross(Image{}, "e.png");
    ASSERT_FALSE(empty.ok());
    expect_error(empty.error(), "e.png", "'e.png' is not a valid image (0x0, 0 channels, 0 bytes)");
}

TEST(CubeMap, EquirectErrors) {
    const auto wrong =
        cube_from_equirect(make_image(300, 200, 3, PixelType::f32, ColorEncoding::linear), 64,
                           "x.exr");
    ASSERT_FALSE(wrong.ok());
    expect_error(wrong.error(), "x.exr",
                 "'x.exr' is 300x200; an equirectangular image must be 2:1");
    const Image ok = make_image(64, 32, 3, PixelType::f32, ColorEncoding::linear);
    for (int size : {0, -3, 8193}) {
        const auto bad = cube_from_equirect(ok, size, "x.exr");
        ASSERT_FALSE(bad.ok());
        expect_error(bad.error(), "x.exr",
                     "cube face size " + std::to_string(size) +
                         " is out of range; expected 1 to 8192");
    }
    Image truncated = ok;
    truncated.pixels.resize(10);
    const auto bad = cube_from_equirect(truncated, 8, "t.exr");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, "'t.exr' is not a valid image (64x32, 3 channels, 10 bytes)");
}

// Six face files named px.png … nz.png in `dir`.
std::array<fs::path, 6> face_paths(const testing::TempFolder& dir, const char* extension = ".png") {
    const char* names[6] = {"px", "nx", "py", "ny", "pz", "nz"};
    std::array<fs::path, 6> out;
    for (int f = 0; f < 6; ++f) out[f] = dir.path() / (std::string(names[f]) + extension);
    return out;
}

void save_faces(const CubeImage& cube, const std::array<fs::path, 6>& files) {
    for (int f = 0; f < 6; ++f) {
        const Status s = save_image(cube.faces[f], files[f]);
        ASSERT_TRUE(s.ok()) << format_diagnostic(s.error());
    }
}

TEST(CubeMap, LoadCubeFaces) {
    testing::TempFolder dir;
    const auto files = face_paths(dir);
    CubeImage cube;
    const CubeImage generated = generate_cube(smooth_fn, 16, 1);
    for (int f = 0; f < 6; ++f) cube.faces[f] = to_u8(generated.faces[f], ColorEncoding::srgb);
    save_faces(cube, files);
    const auto loaded = load_cube_faces(files);
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    for (int f = 0; f < 6; ++f) EXPECT_TRUE(same_pixels(loaded->faces[f], cube.faces[f]));
}

TEST(CubeMap, LoadCubeFacesWidensChannels) {
    testing::TempFolder dir;
    const auto files = face_paths(dir);
    CubeImage cube;
    for (int f = 0; f < 6; ++f)
        cube.faces[f] = make_image(4, 4, 4, PixelType::u8, ColorEncoding::srgb);
    for (std::uint8_t& b : cube.faces[0].pixels) b = 200;
    cube.faces[1] = make_image(4, 4, 3, PixelType::u8, ColorEncoding::srgb);  // RGB, no alpha
    for (std::size_t i = 0; i < cube.faces[1].pixels.size(); ++i)
        cube.faces[1].pixels[i] = static_cast<std::uint8_t>(10 * (i % 3) + 1);
    cube.faces[2] = make_image(4, 4, 1, PixelType::u8, ColorEncoding::srgb);  // grey
    for (std::uint8_t& b : cube.faces[2].pixels) b = 77;
    save_faces(cube, files);
    const auto loaded = load_cube_faces(files);
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    for (const Image& face : loaded->faces) EXPECT_EQ(face.channels, 4);
    const Image& rgb = loaded->faces[1];
    EXPECT_EQ(rgb.pixels[0], 1);
    EXPECT_EQ(rgb.pixels[1], 11);
    EXPECT_EQ(rgb.pixels[2], 21);
    EXPECT_EQ(rgb.pixels[3], 255);
    const Image& grey = loaded->faces[2];
    EXPECT_EQ(grey.pixels[4], 77);
    EXPECT_EQ(grey.pixels[5], 77);
    EXPECT_EQ(grey.pixels[6], 77);
    EXPECT_EQ(grey.pixels[7], 255);
    EXPECT_EQ(loaded->faces[0].pixels[3], 200);
}

TEST(CubeMap, LoadCubeFacesErrors) {
    testing::TempFolder dir;
    const auto files = face_paths(dir);
    CubeImage cube;
    for (int f = 0; f < 6; ++f) cube.faces[f] = generate_checker(64, 4);

    {  // A missing face: load_image's error, naming the file.
        save_faces(cube, files);
        fs::remove(files[3]);
        const auto r = load_cube_faces(files);
        ASSERT_FALSE(r.ok());
        expect_error(r.error(), files[3].string(), "cannot open image: no such file");
    }
    {
        CubeImage wide = cube;
        wide.faces[0] = make_image(64, 32, 4, PixelType::u8, ColorEncoding::srgb);
        save_faces(wide, files);
        const auto r = load_cube_faces(files);
        ASSERT_FALSE(r.ok());
        expect_error(r.error(), files[0].string(),
                     "face +X 'px.png' is 64x32; cube faces must be square");
    }
    {
        CubeImage mixed = cube;
        mixed.faces[3] = generate_checker(32, 4);
        save_faces(mixed, files);
        const auto r = load_cube_faces(files);
        ASSERT_FALSE(r.ok());
        expect_error(r.error(), files[3].string(),
                     "face -Y 'ny.png' is 32x32 but face +X 'px.png' is 64x64");
    }
    {
        CubeImage squashed = cube;
        squashed.faces[5] = make_image(64, 48, 4, PixelType::u8, ColorEncoding::srgb);
        save_faces(squashed, files);
        const auto r = load_cube_faces(files);
        ASSERT_FALSE(r.ok());
        expect_error(r.error(), files[5].string(),
                     "face -Z 'nz.png' is 64x48; cube faces must be square");
    }
    {  // One float face among 8-bit ones.
        save_faces(cube, files);
        auto with_exr = files;
        with_exr[4] = dir.path() / "pz.exr";
        const Image float_face = make_image(64, 64, 4, PixelType::f32, ColorEncoding::linear);
        ASSERT_TRUE(save_image(float_face, with_exr[4]).ok());
        const auto r = load_cube_faces(with_exr);
        ASSERT_FALSE(r.ok());
        expect_error(r.error(), with_exr[4].string(),
                     "face +Z 'pz.exr' is float but face +X 'px.png' is 8-bit sRGB");
    }
}

}  // namespace
}  // namespace tamarin
