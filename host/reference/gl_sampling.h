// Texture lookups by GL's rules (OpenGL 4.5 core §8.13 cube-map selection, §8.14 minification
// and magnification), in double precision, for the reference renderer.
//
// What is modelled exactly: texel centres at (i + ½) / size; the wrap functions of Table 8.20
// (REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT) applied to integer texel coordinates; NEAREST
// (⌊u⌋) and LINEAR (the 2 × 2 texels around u − ½, weights frac(u − ½)); LINEAR_MIPMAP_LINEAR
// between levels ⌊λ⌋ and ⌊λ⌋ + 1 (magnification, λ ≤ 0, is LINEAR on the base level); sRGB
// decoding of each texel BEFORE filtering; cube face selection and (s, t) via
// direction_to_cube (cube_map.h).
//
// What is the ideal rather than any one driver's result: texels are decoded to double and
// filtered with exact weights (GPUs use 8 or so bits of sub-texel precision); mip levels are
// computed in linear double and never re-quantised to 8-bit sRGB (GL stores them in the
// texture's format); anisotropic filtering is not modelled.
//
// Orientation: Image row 0 is the TOP of the picture and the host uploads 2D images flipped,
// so GL's t = 0 is the bottom: 2D texel (i, j) is image column i, image row height − 1 − j.
// Cube faces are uploaded unflipped: face texel (i, j) is image column i, row j, with
// s = (i + ½) / N and t = (j + ½) / N.
//
// Channels are expanded as the host's upload does (grey → RGB, alpha 1 when absent); the
// alpha of u8 images is never sRGB-decoded. An empty (incomplete) texture samples as
// (0, 0, 0, 1), as GL's incomplete textures do; a non-finite coordinate gives NaN.
//
// Texels are held as dvec4 (32 bytes each, 4/3 of that with mipmaps: a 2048² cube map with
// its chain takes about 1 GiB). Sampling is const and touches no shared state, so one texture
// may be sampled from many threads at once.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "image/cube_map.h"
#include "image/image.h"

namespace tamarin {

enum class SampleFilter { nearest, bilinear, trilinear };
enum class SampleWrap { repeat, clamp, mirror };

// The exact IEC 61966-2-1 transfer functions in double, on values clamped to [0, 1].
double srgb_decode(double encoded);
double srgb_encode(double linear);

// Image pixel (x, y), row y counted from the TOP, as linear RGBA: u8 sRGB colour decoded,
// u8 linear divided by 255, f32 as stored; channels expanded like the host's upload.
// Coordinates outside the image are clamped into it.
glm::dvec4 linear_texel(const Image& image, int x, int y);

// Table 8.20's wrap(): the texel index GL fetches for integer texel coordinate `coord`
// (given as a double so that coordinates far outside int range stay exact) of a level
// `size` texels wide.
int wrap_texel(double coord, int size, SampleWrap wrap);

class ReferenceTexture2D {
public:
    // Decodes the image to linear double and, with `mipmaps`, builds the full chain down to
    // 1 × 1: level sizes max(1, ⌊size / 2⌋) as GL's, each level a bilinear (clamped) reduction
    // of the one above sampled at its texel centres, which is exactly the 2 × 2 box for even
    // sizes (and what Mesa's gallium mipmap generation, a linear blit per level, does for odd
    // ones). Without mipmaps there is one level and trilinear sampling is bilinear, as in GL
    // for a one-level texture (the host allocates mipmaps only for the trilinear filter).
    explicit ReferenceTexture2D(const Image& image, bool mipmaps = true);

    // GL's texture(sampler, st) for the host's three filter settings: nearest (NEAREST min
    // and mag), bilinear (LINEAR min and mag), trilinear (LINEAR_MIPMAP_LINEAR min, LINEAR
    // mag) at level of detail `lod` (λ; ignored by the other two; NaN counts as 0).
    glm::dvec4 sample(glm::dvec2 st, SampleFilter filter, SampleWrap wrap, double lod = 0.0) const;

    // GL's isotropic λ = log2 ρ from the screen-space derivatives of (s, t) (§8.14.1, the
    // max of the two gradient lengths in texels); −inf for zero derivatives.
    double lod(glm::dvec2 dst_dx, glm::dvec2 dst_dy) const;

    int levels() const { return static_cast<int>(m_levels.size()); }
    int width(int level = 0) const;
    int height(int level = 0) const;
    // Texel (i, j) of a level in GL orientation (j = 0 is the bottom row), clamped into it.
    glm::dvec4 texel(int level, int i, int j) const;

private:
    struct Level {
        int width = 0, height = 0;
        std::vector<glm::dvec4> texels;  // rows bottom to top (GL order)
    };
    glm::dvec4 sample_level(const Level& level, glm::dvec2 st, bool linear, SampleWrap wrap) const;
    std::vector<Level> m_levels;
};

class ReferenceCubeTexture {
public:
    // Decodes the six faces and builds per-face mip chains the same way as ReferenceTexture2D
    // (each face reduced on its own, as glGenerateMipmap does). Faces that are empty or not
    // all of one square size make the texture incomplete.
    explicit ReferenceCubeTexture(const CubeImage& cube, bool mipmaps = true);

    // texture(samplerCube, dir). Without `seamless`, the 2 × 2 footprint is clamped to the
    // face's edge (CLAMP_TO_EDGE, GL's default). With it (TEXTURE_CUBE_MAP_SEAMLESS, which the
    // host enables), a tap beyond an edge is the texel of the adjacent face whose centre the
    // tap's centre projects onto: exactly the neighbouring edge texel at the same position
    // along the edge. A tap beyond both edges (a cube corner, where three faces meet) is the
    // mean of the other three taps, the rule the spec recommends (§8.13.1); implementations
    // may differ there, and only there. Nearest sampling always stays within the face.
    glm::dvec4 sample(glm::dvec3 dir, SampleFilter filter, bool seamless, double lod = 0.0) const;
    glm::dvec4 sample(glm::dvec3 dir, bool bilinear, bool seamless) const {
        return sample(dir, bilinear ? SampleFilter::bilinear : SampleFilter::nearest, seamless);
    }

    int levels() const { return static_cast<int>(m_levels.size()); }
    int size(int level = 0) const;
    // Texel (i, j) of a face (image column i, row j), clamped into it.
    glm::dvec4 texel(int level, CubeFace face, int i, int j) const;

private:
    struct Level {
        int size = 0;
        std::array<std::vector<glm::dvec4>, 6> faces;  // rows top to bottom, as stored
    };
    glm::dvec4 fetch(const Level& level, int face, int i, int j, bool seamless) const;
    glm::dvec4 sample_level(const Level& level, const CubeCoord& coord, bool linear,
                            bool seamless) const;
    std::vector<Level> m_levels;
};

}  // namespace tamarin
