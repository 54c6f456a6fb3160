// Hard case: the rim of a sphere map sampled per fragment. Where the reflection turns away
// from the viewer, R → (0, 0, −1) and the coordinates race around the rim of the map; a 2×2
// quad whose helper lanes lie just past the silhouette (their normals extrapolated beyond
// grazing) sees its coordinates jump across the whole disc, and implicit derivatives select
// the 1×1 mip level there: the map's average colour in a ring around the object. The shipped
// shader passes the map's Jacobian applied to dFdx(R) to textureGrad instead
// (tam_sphere_map_coords_differential in shaders/tamarin/sphere_map.glsl).
//
// The scene makes the ring visible: a near-orthographic view (7° field of view from 20 units,
// so the silhouette's view rays are within 3° of the axis and a normal extrapolated 1.5° past
// grazing already reflects through (0, 0, −1)), a finely tessellated sphere (256 × 128, so
// the silhouette is the analytic one to a fraction of a pixel), looking straight down, so the
// rim of the map is the ground below while the map's average is mostly sky.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "headless_gl.h"
#include "reference_scene.h"
#include "temp_folder.h"
#include "reference/error_metrics.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

// The seed's per-fragment lookup as usually written: texture() with implicit derivatives.
const char* k_implicit_derivatives = R"(#version 450 core
#include "tamarin/sphere_map.glsl"
#include "tamarin/normalize.glsl"
in vec2 v_texcoord;
in vec3 v_eye_position;
in vec3 v_eye_normal;
uniform sampler2D colorMap;
uniform sampler2D envMap;
uniform float u_reflection;
out vec4 frag_color;
void main() {
    vec3 U = normalize(v_eye_position);
    vec3 N = tam_safe_normalize(v_eye_normal, vec3(0.0, 0.0, 1.0));
    vec2 coords = tam_sphere_map_coords(reflect(U, N));
    frag_color = texture(colorMap, v_texcoord) + texture(envMap, coords) * u_reflection;
}
)";

constexpr int k_size = 256;

struct RimError {
    int pixels = 0;     // silhouette pixels covered in the reference and in GL
    int over = 0;       // of those, pixels off by more than k_visible
    double rmse = 0.0;  // over those pixels' R, G, B (linear)
    double interior_rmse = 0.0;
};

// An error a viewer sees at once on a ground-against-sky edge (a quarter of the range).
constexpr double k_visible = 0.1;

class SphereMapRim : public testing::HeadlessGl {
protected:
    testing::TempFolder m_folder{"tamarin_rim_"};
    const fs::path& m_dir = m_folder.path();
};

// A magenta clear colour marks the pixels GL did not cover, so coverage differences between
// the mesh and the analytic sphere are left out: what remains is shading error.
bool is_clear(const Image& image, std::size_t i) {
    const std::uint8_t* p = &image.pixels[i * image.channels];
    return p[0] == 255 && p[1] == 0 && p[2] == 255;
}

RimError rim_error(const Image& image, const ReferenceFrame& reference) {
    RimError e;
    const auto classes = classify_coverage(reference.coverage, k_size, k_size);
    double sum = 0.0, interior_sum = 0.0;
    int interior = 0;
    for (std::size_t i = 0; i < classes.size(); ++i) {
        if (!reference.coverage[i] || is_clear(image, i)) continue;
        double worst = 0.0, squares = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double v = srgb_to_linear(image.pixels[i * image.channels + c] / 255.0f);
            const double d = v - reference.color[i][c];
            worst = std::max(worst, std::abs(d));
            squares += d * d;
        }
        if (classes[i] == PixelClass::silhouette) {
            ++e.pixels;
            e.over += worst > k_visible;
            sum += squares;
        } else if (classes[i] == PixelClass::interior) {
            ++interior;
            interior_sum += squares;
        }
    }
    e.rmse = std::sqrt(sum / (3.0 * std::max(e.pixels, 1)));
    e.interior_rmse = std::sqrt(interior_sum / (3.0 * std::max(interior, 1)));
    return e;
}

struct RimErrors {
    RimError shipped, implicit, per_vertex;
    bool ok = false;
};

// The scene at `segments` × segments/2: the shipped per-fragment shader, the same lookup with
// implicit derivatives, and the thesis's per-vertex version, against one reference.
RimErrors render_rim(const fs::path& dir, int segments) {
    RimErrors out;
    std::ofstream(dir / "implicit.frag") << k_implicit_derivatives;
    if (!save_image(make_image(1, 1, 3, PixelType::u8, ColorEncoding::srgb), dir / "black.png").ok()) return out;
    // Black base colour and full reflection: the frame is the environment lookup alone.
    const std::string textures = "[technique.textures]\ncolorMap = { file = \"black.png\" }\n"
                                 "envMap = { generate = \"environment\", layout = \"sphere\", size = 512 }\n"
                                 "[technique.uniforms]\nu_reflection = 1.0\n";
    std::ofstream(dir / "workspace.toml")
        << "[scene]\nclear_color = [1, 0, 1, 1]\n"
           "[scene.mesh]\nkind = \"uv_sphere\"\nsegments = " << segments << "\nrings = " << segments / 2 << "\n"
           "[scene.camera]\neye = [0, 20, 0]\nup = [0, 0, -1]\nfov_y = 7\n"
           "[[technique]]\nplugin = \"sphere_map_fragment\"\nname = \"explicit\"\n" << textures
        << "[[technique]]\nplugin = \"sphere_map_fragment\"\nname = \"implicit\"\nfragment = \"implicit.frag\"\n"
        << textures << "[[technique]]\nplugin = \"sphere_map\"\nname = \"per_vertex\"\n" << textures;
    auto scene = testing::build_reference_scene(dir, k_size);
    if (!scene.renderer) return out;
    const ReferenceFrame& reference = scene.reference;
    RimError* slots[] = {&out.shipped, &out.implicit, &out.per_vertex};
    const char* names[] = {"explicit gradients (shipped)", "implicit derivatives", "per vertex (the thesis)"};
    for (std::size_t t = 0; t < 3; ++t) {
        auto image = scene.renderer->render_image(t, {0, 0.0, 0.0});
        EXPECT_TRUE(image.ok());
        if (!image) return out;
        const RimError e = *slots[t] = rim_error(*image, reference);
        std::printf("sphere map rim, %dx%d, %s: %d of %d silhouette pixels off by > %.1f, silhouette rmse %.4f, "
                    "interior rmse %.4f\n", segments, segments / 2, names[t], e.over, e.pixels, k_visible, e.rmse,
                    e.interior_rmse);
    }
    out.ok = true;
    return out;
}

TEST_F(SphereMapRim, ExplicitGradientsRemoveTheGreyRing) {
    // A 256 × 128 sphere: its silhouette is the analytic one to a fraction of a pixel.
    const RimErrors e = render_rim(m_dir, 256);
    ASSERT_TRUE(e.ok);
    // Measured on llvmpipe (Mesa 22.3): implicit derivatives 180 of 820 silhouette pixels
    // visibly wrong (the ring), silhouette RMSE 0.069; explicit gradients 0 of 820, RMSE 0.017
    // (what is left is the map's own resolution at its rim, where it squeezes the directions
    // around (0, 0, −1) into a thin annulus).
    ASSERT_GT(e.shipped.pixels, 500);  // the scene really has a silhouette of this length
    EXPECT_GT(e.implicit.over, e.shipped.pixels / 10) << "the implicit-derivative ring is no longer visible: is "
                                                         "the scene still the hard case?";
    // Bound: at most 1% of the silhouette visibly wrong (measured 0%: the margin is for other
    // rasterisers' helper-lane extrapolation), and under half the implicit version's RMSE
    // (measured a quarter).
    EXPECT_LE(e.shipped.over, e.shipped.pixels / 100);
    EXPECT_LT(e.shipped.rmse, 0.5 * e.implicit.rmse);
    // Away from the silhouette the two select the same levels: the gradients agree there.
    EXPECT_NEAR(e.shipped.interior_rmse, e.implicit.interior_rmse, 1e-3);
}

TEST_F(SphereMapRim, PerVertexInterpolationCrossesTheRimOnACoarseMesh) {
    // The thesis computes the coordinates per vertex. The last triangle before the silhouette
    // has a vertex whose reflection has passed (0, 0, −1), its coordinates on the far side of
    // the map, and the rasteriser interpolates straight across the disc; the per-fragment
    // shader computes each pixel's own reflection. Interpolation is worst where the triangles
    // are large: 32 × 16.
    const RimErrors e = render_rim(m_dir, 32);
    ASSERT_TRUE(e.ok);
    ASSERT_GT(e.shipped.pixels, 300);  // fewer than at 256 × 128: the polygon's coverage differs more
    // Measured: per vertex 484 of 484 silhouette pixels visibly wrong, RMSE 0.159; per fragment
    // 0 of 484, RMSE 0.036. Bound: per-vertex at least twice the per-fragment silhouette RMSE
    // and visibly wrong on at least 5% of the silhouette; per-fragment within the fine-mesh
    // bound (1%).
    EXPECT_GT(e.per_vertex.rmse, 2.0 * e.shipped.rmse);
    EXPECT_GT(e.per_vertex.over, e.shipped.pixels / 20);
    EXPECT_LE(e.shipped.over, e.shipped.pixels / 100);
}

}  // namespace
}  // namespace tamarin
