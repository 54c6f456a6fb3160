// Cube-map sampling at face edges and corners (GL itself, not a library function): face
// selection by the specification's major-axis rule, no NaN exactly on edges and corners, and
// the seam a smooth function shows across an edge with GL_TEXTURE_CUBE_MAP_SEAMLESS off and on.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "gl/gl_handle.h"
#include "glsl_harness.h"
#include "image/cube_map.h"

namespace tamarin::testing {
namespace {

using Dir = std::array<float, 3>;
using Rgba = std::array<float, 4>;

constexpr int k_size = 8;  // texels per face edge: coarse, so each seam is easy to see

class ShaderFunctionCubeMap : public ShaderFunctionTest {
protected:
    // Every texel holds f(its centre's direction): rgb = ½ + ½·d (smooth over the sphere, so
    // an ideal cube map has no seam) when `smooth`, else (face, column, row, 1) to see which
    // texel GL picked.
    static gl::Texture make_cube(bool smooth) {
        gl::Texture texture = gl::Texture::create(GL_TEXTURE_CUBE_MAP);
        glTextureStorage2D(texture.name(), 1, GL_RGBA32F, k_size, k_size);
        std::vector<float> texels(k_size * k_size * 4);
        for (int face = 0; face < 6; ++face) {
            for (int j = 0; j < k_size; ++j)
                for (int i = 0; i < k_size; ++i) {
                    const glm::dvec3 d = cube_face_direction(face, (i + 0.5) / k_size, (j + 0.5) / k_size);
                    float* t = &texels[static_cast<std::size_t>((j * k_size + i) * 4)];
                    if (smooth) {
                        t[0] = static_cast<float>(0.5 + 0.5 * d.x), t[1] = static_cast<float>(0.5 + 0.5 * d.y);
                        t[2] = static_cast<float>(0.5 + 0.5 * d.z), t[3] = 1.0f;
                    } else {
                        t[0] = static_cast<float>(face), t[1] = static_cast<float>(i), t[2] = static_cast<float>(j), t[3] = 1.0f;
                    }
                }
            // Row j is t = (j + ½)/N: uploaded as stored, the convention of image/cube_map.h.
            glTextureSubImage3D(texture.name(), 0, 0, 0, face, k_size, k_size, 1, GL_RGBA, GL_FLOAT, texels.data());
        }
        const GLint filter = smooth ? GL_LINEAR : GL_NEAREST;
        glTextureParameteri(texture.name(), GL_TEXTURE_MIN_FILTER, filter);
        glTextureParameteri(texture.name(), GL_TEXTURE_MAG_FILTER, filter);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            glTextureParameteri(texture.name(), wrap, GL_CLAMP_TO_EDGE);
        return texture;
    }

    static std::vector<Rgba> sample(const gl::Texture& texture, bool seamless, const std::vector<Dir>& dirs) {
        if (seamless) glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        else glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        glBindTextureUnit(0, texture.name());
        const GlslKernel k("cube_sample", {}, "store(0, textureLod(u_cube, load3(0), 0.0));\n",
                           "layout(binding = 0) uniform samplerCube u_cube;\n");
        auto run = run_glsl<Rgba>(k, dirs);
        glBindTextureUnit(0, 0);
        glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        EXPECT_TRUE(run.ok()) << run.failure;
        return run.ok() ? run.values : std::vector<Rgba>(dirs.size(), Rgba{NAN, NAN, NAN, NAN});
    }
};

bool finite(const Rgba& c) { return is_finite(c[0]) && is_finite(c[1]) && is_finite(c[2]) && is_finite(c[3]); }
double jump(const Rgba& a, const Rgba& b) {
    return std::max({std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])});
}

// The faces a direction may select: the major axis, or any of the tied ones (the spec leaves
// ties to the implementation).
std::vector<int> allowed_faces(const Dir& d) {
    const float m = std::max({std::fabs(d[0]), std::fabs(d[1]), std::fabs(d[2])});
    std::vector<int> faces;
    for (int axis = 0; axis < 3; ++axis)
        if (std::fabs(d[static_cast<std::size_t>(axis)]) == m) faces.push_back(2 * axis + (d[static_cast<std::size_t>(axis)] < 0.0f ? 1 : 0));
    return faces;
}

// The 12 edges as (point on the edge at parameter u in (−1, 1), the two faces' outward axes).
struct Edge {
    int axis_a, axis_b;  // the two major axes meeting (0 x, 1 y, 2 z)
    float sign_a, sign_b;
};
std::vector<Edge> edges() {
    std::vector<Edge> out;
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b)
            for (float sa : {1.0f, -1.0f})
                for (float sb : {1.0f, -1.0f}) out.push_back({a, b, sa, sb});
    return out;
}
Dir edge_point(const Edge& e, float u, float shrink_a, float shrink_b) {
    Dir d{u, u, u};  // the free axis gets u
    d[static_cast<std::size_t>(e.axis_a)] = e.sign_a * (1.0f - shrink_a);
    d[static_cast<std::size_t>(e.axis_b)] = e.sign_b * (1.0f - shrink_b);
    return d;
}

// Directions exactly on every edge (including a texel-centre and a texel-boundary parameter)
// and the same moved off it by `delta` towards each of its two faces: {on, side a, side b}.
std::vector<Dir> edge_triples(float delta) {
    std::vector<Dir> out;
    for (const Edge& e : edges())
        for (int k = 1; k < 32; ++k) {
            const float u = -1.0f + 2.0f * static_cast<float>(k) / 32.0f;
            out.push_back(edge_point(e, u, 0.0f, 0.0f));
            out.push_back(edge_point(e, u, 0.0f, delta));  // major axis a
            out.push_back(edge_point(e, u, delta, 0.0f));  // major axis b
        }
    return out;
}

// Every corner exactly, then moved towards each of its three faces.
std::vector<Dir> corner_quads(float delta) {
    std::vector<Dir> out;
    for (float sx : {1.0f, -1.0f})
        for (float sy : {1.0f, -1.0f})
            for (float sz : {1.0f, -1.0f}) {
                const Dir c{sx, sy, sz};
                out.push_back(c);
                for (int axis = 0; axis < 3; ++axis) {
                    Dir d = c;
                    for (int other = 0; other < 3; ++other)
                        if (other != axis) d[static_cast<std::size_t>(other)] *= 1.0f - delta;
                    out.push_back(d);
                }
            }
    return out;
}

TEST_F(ShaderFunctionCubeMap, FaceAndTexelFollowTheMajorAxisRule) {
    // Away from ties, GL must pick the face of the largest |component| and the texel the
    // specification's table gives (image/cube_map.h, computed in double); texels are checked
    // only where s·N and t·N are not within 1e-4 of a texel boundary, which float rounding of
    // sc/|ma| could cross.
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    std::vector<Dir> dirs;
    while (dirs.size() < 20000) {
        const Dir d{static_cast<float>(g(rng)), static_cast<float>(g(rng)), static_cast<float>(g(rng))};
        if (allowed_faces(d).size() == 1) dirs.push_back(d);
    }
    for (float delta : {1e-7f, 1e-4f})  // just beside edges and corners, still untied
        for (const auto& list : {edge_triples(delta), corner_quads(delta)})
            for (const Dir& d : list)
                if (allowed_faces(d).size() == 1) dirs.push_back(d);
    const gl::Texture cube = make_cube(false);
    for (bool seamless : {false, true}) {
        const auto got = sample(cube, seamless, dirs);
        int wrong_face = 0, wrong_texel = 0, checked_texels = 0;
        for (std::size_t i = 0; i < dirs.size(); ++i) {
            const CubeCoord want = direction_to_cube({dirs[i][0], dirs[i][1], dirs[i][2]});
            const int face = static_cast<int>(want.face);
            if (!finite(got[i]) || static_cast<int>(got[i][0]) != face) {
                ++wrong_face;
                continue;
            }
            const double s = want.s * k_size, t = want.t * k_size;
            if (std::fabs(s - std::round(s)) < 1e-4 || std::fabs(t - std::round(t)) < 1e-4) continue;
            ++checked_texels;
            const int i_want = std::clamp(static_cast<int>(s), 0, k_size - 1);
            const int j_want = std::clamp(static_cast<int>(t), 0, k_size - 1);
            if (static_cast<int>(got[i][1]) != i_want || static_cast<int>(got[i][2]) != j_want) ++wrong_texel;
        }
        char text[200];
        std::snprintf(text, sizeof text, "cube map face rule (seamless %s): wrong face %d of %zu, wrong texel %d of %d",
                      seamless ? "on" : "off", wrong_face, dirs.size(), wrong_texel, checked_texels);
        print_figure(text);
        // NEAREST never reaches across a seam, so seamless filtering changes nothing here.
        EXPECT_EQ(wrong_face, 0);
        EXPECT_EQ(wrong_texel, 0);
    }
}

TEST_F(ShaderFunctionCubeMap, ExactlyOnEdgesAndCornersPicksATiedFace) {
    std::vector<Dir> dirs;
    for (const Dir& d : edge_triples(0.0f)) dirs.push_back(d);
    for (const Dir& d : corner_quads(0.0f)) dirs.push_back(d);
    const gl::Texture faces = make_cube(false);
    const gl::Texture smooth = make_cube(true);
    for (bool seamless : {false, true}) {
        const auto got = sample(faces, seamless, dirs);
        const auto values = sample(smooth, seamless, dirs);
        int not_tied = 0, nan = 0;
        for (std::size_t i = 0; i < dirs.size(); ++i) {
            nan += finite(got[i]) && finite(values[i]) ? 0 : 1;
            const auto allowed = allowed_faces(dirs[i]);
            if (std::find(allowed.begin(), allowed.end(), static_cast<int>(got[i][0])) == allowed.end()) ++not_tied;
        }
        char text[160];
        std::snprintf(text, sizeof text, "cube map exactly on edges/corners (seamless %s): NaN %d, face not among the tied %d (of %zu)",
                      seamless ? "on" : "off", nan, not_tied, dirs.size());
        print_figure(text);
        EXPECT_EQ(nan, 0);
        EXPECT_EQ(not_tied, 0);
    }
}

TEST_F(ShaderFunctionCubeMap, SeamlessFilteringClosesTheSeam) {
    // A direction just either side of an edge (1e-6 of the cube's half-width) is sampled from
    // two faces. Without seamless filtering each face clamps to its own edge texels, centred
    // half a texel inside, so the smooth function jumps by about its change over one texel
    // (for N = 8: ½·(1/8 of the face's width 2)·|∂d/∂s| ≈ ½·0.25·0.4 ≈ 0.05). With it, both sides blend the same texels from
    // both faces: the jump is the function's change over 2e-6 plus the filter's rounding.
    // Bounds: off ≥ 0.02 (the seam exists), on ≤ 1e-3 (a quarter of an 8-bit step) and
    // ≤ 1/20 of off.
    const gl::Texture smooth = make_cube(true);
    double edge_jump[2] = {0.0, 0.0}, corner_jump[2] = {0.0, 0.0};
    const auto edge_dirs = edge_triples(1e-6f);
    const auto corner_dirs = corner_quads(1e-6f);
    for (int seamless = 0; seamless < 2; ++seamless) {
        const auto e = sample(smooth, seamless == 1, edge_dirs);
        for (std::size_t i = 0; i + 2 < e.size(); i += 3) {
            ASSERT_TRUE(finite(e[i]) && finite(e[i + 1]) && finite(e[i + 2]));
            edge_jump[seamless] = std::max(edge_jump[seamless], jump(e[i + 1], e[i + 2]));
        }
        const auto c = sample(smooth, seamless == 1, corner_dirs);
        for (std::size_t i = 0; i + 3 < c.size(); i += 4) {
            for (std::size_t a = 1; a < 4; ++a)
                for (std::size_t b = a + 1; b < 4; ++b) corner_jump[seamless] = std::max(corner_jump[seamless], jump(c[i + a], c[i + b]));
        }
    }
    char text[200];
    std::snprintf(text, sizeof text,
                  "cube map seam, %dx%d faces, smooth function: edge jump off %.3g / on %.3g, corner jump off %.3g / on %.3g",
                  k_size, k_size, edge_jump[0], edge_jump[1], corner_jump[0], corner_jump[1]);
    print_figure(text);
    EXPECT_GE(edge_jump[0], 0.02);
    EXPECT_GE(corner_jump[0], 0.02);
    EXPECT_LE(edge_jump[1], 1e-3);
    EXPECT_LE(corner_jump[1], 1e-3);
    EXPECT_LE(edge_jump[1], edge_jump[0] / 20.0);
    EXPECT_LE(corner_jump[1], corner_jump[0] / 20.0);
}

}  // namespace
}  // namespace tamarin::testing
