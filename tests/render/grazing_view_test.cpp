// Hard case: grazing view angles. A textured plane seen ever closer to edge-on: each pixel's
// footprint on the texture stretches along the view by 1/sin(elevation), so isotropic
// (trilinear) filtering, which picks the mip level from the longer axis, blurs across it too;
// anisotropic filtering samples along the long axis at the short axis's level.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "headless_gl.h"
#include "reference_scene.h"
#include "temp_folder.h"
#include "reference/error_metrics.h"
#include "render/workspace_renderer.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

class GrazingView : public testing::HeadlessGl {
protected:
    testing::TempFolder m_folder{"tamarin_grazing_"};
    const fs::path& m_dir = m_folder.path();
};

constexpr int k_size = 256;

struct Frames {
    FrameError trilinear, anisotropic;
    std::uint64_t covered = 0;       // reference pixels on the plane
    std::uint64_t not_clear = 0;     // GL pixels that are not the clear colour
};

Frames render_at(const fs::path& dir, double elevation_degrees) {
    const double e = elevation_degrees * std::numbers::pi / 180.0;
    std::ofstream(dir / "workspace.toml")
        << "[scene]\nclear_color = [1, 0, 1, 1]\n[scene.mesh]\nkind = \"plane\"\nradius = 4\n"
           "[scene.camera]\neye = [0, " << 3 * std::sin(e) << ", " << 3 * std::cos(e) << "]\nfov_y = 40\n"
        << "[[technique]]\nplugin = \"basic_texture\"\nname = \"trilinear\"\n"
           "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 16, filter = \"trilinear\" }\n"
        << "[[technique]]\nplugin = \"basic_texture\"\nname = \"anisotropic\"\n"
           "[technique.textures]\ntex = { generate = \"checker\", size = 256, cells = 16, filter = \"anisotropic\" }\n";
    Frames out;
    auto scene = testing::build_reference_scene(dir, k_size);
    if (!scene.renderer) return out;
    const ReferenceFrame& reference = scene.reference;
    for (auto c : reference.coverage) out.covered += c != 0;
    for (std::size_t t = 0; t < 2; ++t) {
        auto image = scene.renderer->render_image(t, {0, 0.0, 0.0});
        EXPECT_TRUE(image.ok());
        if (!image) return out;
        (t ? out.anisotropic : out.trilinear) =
            compare_with_reference(*image, reference.color, reference.coverage, glm::dvec3(1.0, 0.0, 1.0));
        if (t == 0)
            for (std::size_t i = 0; i < image->pixels.size(); i += image->channels)
                out.not_clear += !(image->pixels[i] == 255 && image->pixels[i + 1] == 0 && image->pixels[i + 2] == 255);
    }
    std::printf("grazing %5.1f°: interior rmse trilinear %.4f, anisotropic %.4f (%llu px); NaN/Inf %llu\n",
                elevation_degrees, out.trilinear.interior.rmse, out.anisotropic.interior.rmse,
                static_cast<unsigned long long>(out.trilinear.interior.pixels),
                static_cast<unsigned long long>(out.trilinear.all.nan_or_inf + out.anisotropic.all.nan_or_inf));
    return out;
}

// Measured on llvmpipe (Mesa 22.3), interior RMSE trilinear / anisotropic 16×:
// 60° 0.0032 / 0.0087 (magnified: llvmpipe's anisotropic path magnifies more sharply than the
// bilinear reference), 30° 0.0093 / 0.0118, 10° 0.0229 / 0.0155, 3° 0.0269 / 0.0176,
// 1° 0.0286 / 0.0244, 0.2° 0.0418 / 0.0363.
TEST_F(GrazingView, ErrorGrowsSmoothlyAndStaysFiniteTowardsEdgeOn) {
    for (double elevation : {60.0, 30.0, 10.0, 3.0, 1.0, 0.2}) {
        SCOPED_TRACE(elevation);
        const Frames f = render_at(m_dir, elevation);
        ASSERT_GT(f.covered, 0u);
        EXPECT_EQ(f.trilinear.all.nan_or_inf + f.anisotropic.all.nan_or_inf, 0u);
        // Bound: 0.06, 1.4× the worst measured and 8% of the checker's linear contrast (~0.75):
        // the error grows with the footprint (filtering, not precision), and no pixel turns
        // NaN on the way to edge-on.
        EXPECT_LE(f.trilinear.interior.rmse, 0.06);
        EXPECT_LE(f.anisotropic.interior.rmse, 0.06);
    }
}

TEST_F(GrazingView, AnisotropicFilteringWinsAtGrazingAngles) {
    // At 10° and 3° the footprint is 6–19× longer than wide: trilinear blurs across the view
    // to the long axis's level, anisotropic keeps the short axis's. Bound: anisotropic at most
    // 0.8× trilinear's RMSE (measured 0.68× and 0.65×); any implementation that samples along
    // the long axis gets well under 1×.
    for (double elevation : {10.0, 3.0}) {
        SCOPED_TRACE(elevation);
        const Frames f = render_at(m_dir, elevation);
        EXPECT_LT(f.anisotropic.interior.rmse, 0.8 * f.trilinear.interior.rmse);
    }
}

TEST_F(GrazingView, ExactlyEdgeOnDrawsNothingAndNoNaN) {
    // The eye in the plane: every triangle has zero area on screen, the reference's rays run
    // parallel to the plane. Nothing is covered on either side, and nothing is NaN.
    const Frames f = render_at(m_dir, 0.0);
    EXPECT_EQ(f.covered, 0u);
    EXPECT_EQ(f.not_clear, 0u);
    EXPECT_EQ(f.trilinear.all.nan_or_inf, 0u);
}

}  // namespace
}  // namespace tamarin
