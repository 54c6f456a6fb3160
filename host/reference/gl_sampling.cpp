// GL texture sampling in double precision. Every step names the rule of the OpenGL 4.5 core
// specification it follows, so a difference from a GL frame can be traced to a rule.
#include "reference/gl_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace tamarin {
namespace {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

constexpr double quiet_nan = std::numeric_limits<double>::quiet_NaN();
const dvec4 nan4{quiet_nan};
const dvec4 incomplete{0.0, 0.0, 0.0, 1.0};  // what GL samples from an incomplete texture

const std::array<double, 256>& srgb_table() {
    static const std::array<double, 256> table = [] {
        std::array<double, 256> t{};
        for (int k = 0; k < 256; ++k) t[static_cast<std::size_t>(k)] = srgb_decode(k / 255.0);
        return t;
    }();
    return table;
}

// The whole image as linear RGBA, rows in the order given (top first unless `flip`).
std::vector<dvec4> decode(const Image& image, bool flip) {
    std::vector<dvec4> out(static_cast<std::size_t>(image.width) * image.height);
    for (int y = 0; y < image.height; ++y) {
        const int row = flip ? image.height - 1 - y : y;
        for (int x = 0; x < image.width; ++x)
            out[static_cast<std::size_t>(row) * image.width + x] = linear_texel(image, x, y);
    }
    return out;
}

// One mip level from the one above: a bilinear sample (clamped) of the source at each
// destination texel's centre. With an even source size the centre falls between two source
// texels with weights ½, ½: exactly the 2 × 2 box filter.
std::vector<dvec4> reduce(const std::vector<dvec4>& src, int sw, int sh, int dw, int dh) {
    std::vector<dvec4> out(static_cast<std::size_t>(dw) * dh);
    auto at = [&](int i, int j) {
        return src[static_cast<std::size_t>(std::clamp(j, 0, sh - 1)) * sw + std::clamp(i, 0, sw - 1)];
    };
    const double kx = static_cast<double>(sw) / dw, ky = static_cast<double>(sh) / dh;
    for (int j = 0; j < dh; ++j) {
        const double v = (j + 0.5) * ky - 0.5;
        const double j0 = std::floor(v), b = v - j0;
        for (int i = 0; i < dw; ++i) {
            const double u = (i + 0.5) * kx - 0.5;
            const double i0 = std::floor(u), a = u - i0;
            const int ii = static_cast<int>(i0), jj = static_cast<int>(j0);
            out[static_cast<std::size_t>(j) * dw + i] =
                (1 - a) * (1 - b) * at(ii, jj) + a * (1 - b) * at(ii + 1, jj) +
                (1 - a) * b * at(ii, jj + 1) + a * b * at(ii + 1, jj + 1);
        }
    }
    return out;
}

// GL's next level size (§8.14.3): max(1, ⌊size / 2⌋).
int next_size(int size) { return std::max(1, size / 2); }

bool finite(dvec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// §8.14.2: λ ≤ 0 is magnification (LINEAR on the base level); otherwise levels ⌊λ⌋ and
// ⌊λ⌋ + 1 blended by frac(λ), or the last level alone once λ ≥ q.
template <class SampleLevel>
dvec4 trilinear(int levels, double lod, const SampleLevel& sample_level) {
    if (!(lod > 0.0)) return sample_level(0);
    const int q = levels - 1;
    if (lod >= q) return sample_level(q);
    const double d1 = std::floor(lod), f = lod - d1;
    const int level = static_cast<int>(d1);
    return (1.0 - f) * sample_level(level) + f * sample_level(level + 1);
}

}  // namespace

double srgb_decode(double encoded) { return srgb_decode_as(encoded); }

double srgb_encode(double linear) { return srgb_encode_as(linear); }

dvec4 linear_texel(const Image& image, int x, int y) {
    if (image.empty() || image.channels < 1) return incomplete;
    x = std::clamp(x, 0, image.width - 1);
    y = std::clamp(y, 0, image.height - 1);
    const std::size_t base =
        (static_cast<std::size_t>(y) * image.width + x) * image.bytes_per_pixel();
    const bool srgb = image.type == PixelType::u8 && image.encoding == ColorEncoding::srgb;
    auto channel = [&](int c, bool colour) -> double {
        if (image.type == PixelType::u8) {
            const std::uint8_t value = image.pixels[base + static_cast<std::size_t>(c)];
            return srgb && colour ? srgb_table()[value] : value / 255.0;
        }
        float value;
        std::memcpy(&value, image.pixels.data() + base + 4 * static_cast<std::size_t>(c),
                    sizeof value);
        return value;
    };
    switch (image.channels) {
        case 1: {
            const double g = channel(0, true);
            return {g, g, g, 1.0};
        }
        case 2: {
            const double g = channel(0, true);
            return {g, g, g, channel(1, false)};
        }
        case 3: return {channel(0, true), channel(1, true), channel(2, true), 1.0};
        default:
            return {channel(0, true), channel(1, true), channel(2, true), channel(3, false)};
    }
}

int wrap_texel(double coord, int size, SampleWrap wrap) {
    if (size <= 1 || !std::isfinite(coord)) return 0;
    const double n = size;
    double index = 0.0;
    switch (wrap) {
        case SampleWrap::clamp: index = std::clamp(coord, 0.0, n - 1.0); break;
        case SampleWrap::repeat: index = coord - n * std::floor(coord / n); break;  // fmod(coord, size)
        case SampleWrap::mirror: {
            // (size − 1) − mirror(fmod(coord, 2·size) − size), mirror(a) = a ≥ 0 ? a : −(1 + a)
            const double a = coord - 2.0 * n * std::floor(coord / (2.0 * n)) - n;
            index = (n - 1.0) - (a >= 0.0 ? a : -(1.0 + a));
            break;
        }
    }
    return std::clamp(static_cast<int>(index), 0, size - 1);  // the clamp only absorbs rounding
}

// ---- 2D -----------------------------------------------------------------------------------

ReferenceTexture2D::ReferenceTexture2D(const Image& image, bool mipmaps) {
    if (image.empty() || image.channels < 1) return;
    Level base;
    base.width = image.width;
    base.height = image.height;
    base.texels = decode(image, /*flip=*/true);  // the host uploads 2D images flipped
    m_levels.push_back(std::move(base));
    while (mipmaps && (m_levels.back().width > 1 || m_levels.back().height > 1)) {
        const Level& above = m_levels.back();
        Level next;
        next.width = next_size(above.width);
        next.height = next_size(above.height);
        next.texels = reduce(above.texels, above.width, above.height, next.width, next.height);
        m_levels.push_back(std::move(next));
    }
}

int ReferenceTexture2D::width(int level) const {
    return m_levels.empty() ? 0 : m_levels[static_cast<std::size_t>(std::clamp(level, 0, levels() - 1))].width;
}

int ReferenceTexture2D::height(int level) const {
    return m_levels.empty() ? 0 : m_levels[static_cast<std::size_t>(std::clamp(level, 0, levels() - 1))].height;
}

dvec4 ReferenceTexture2D::texel(int level, int i, int j) const {
    if (m_levels.empty()) return incomplete;
    const Level& l = m_levels[static_cast<std::size_t>(std::clamp(level, 0, levels() - 1))];
    return l.texels[static_cast<std::size_t>(std::clamp(j, 0, l.height - 1)) * l.width +
                    std::clamp(i, 0, l.width - 1)];
}

dvec4 ReferenceTexture2D::sample_level(const Level& level, dvec2 st, bool linear,
                                       SampleWrap wrap) const {
    auto at = [&](int i, int j) { return level.texels[static_cast<std::size_t>(j) * level.width + i]; };
    const double u = st.x * level.width, v = st.y * level.height;  // §8.14: u = s · w_t
    if (!linear) {
        return at(wrap_texel(std::floor(u), level.width, wrap),
                  wrap_texel(std::floor(v), level.height, wrap));
    }
    // LINEAR: i0 = wrap(⌊u − ½⌋), i1 = wrap(⌊u − ½⌋ + 1), α = frac(u − ½); likewise j, β.
    const double uf = std::floor(u - 0.5), vf = std::floor(v - 0.5);
    const double a = (u - 0.5) - uf, b = (v - 0.5) - vf;
    const int i0 = wrap_texel(uf, level.width, wrap), i1 = wrap_texel(uf + 1.0, level.width, wrap);
    const int j0 = wrap_texel(vf, level.height, wrap), j1 = wrap_texel(vf + 1.0, level.height, wrap);
    return (1 - a) * (1 - b) * at(i0, j0) + a * (1 - b) * at(i1, j0) + (1 - a) * b * at(i0, j1) +
           a * b * at(i1, j1);
}

dvec4 ReferenceTexture2D::sample(dvec2 st, SampleFilter filter, SampleWrap wrap, double lod) const {
    if (m_levels.empty()) return incomplete;
    if (!finite(st)) return nan4;
    switch (filter) {
        case SampleFilter::nearest: return sample_level(m_levels[0], st, false, wrap);
        case SampleFilter::bilinear: return sample_level(m_levels[0], st, true, wrap);
        case SampleFilter::trilinear: break;
    }
    return trilinear(levels(), lod, [&](int level) {
        return sample_level(m_levels[static_cast<std::size_t>(level)], st, true, wrap);
    });
}

double ReferenceTexture2D::lod(dvec2 dst_dx, dvec2 dst_dy) const {
    const dvec2 size{static_cast<double>(width()), static_cast<double>(height())};
    const double rho = std::max(glm::length(dst_dx * size), glm::length(dst_dy * size));
    return std::log2(rho);
}

// ---- Cube ---------------------------------------------------------------------------------

ReferenceCubeTexture::ReferenceCubeTexture(const CubeImage& cube, bool mipmaps) {
    const int n = cube.faces[0].width;
    for (const Image& face : cube.faces)
        if (face.empty() || face.channels < 1 || face.width != n || face.height != n) return;
    Level base;
    base.size = n;
    for (std::size_t f = 0; f < 6; ++f) base.faces[f] = decode(cube.faces[f], /*flip=*/false);
    m_levels.push_back(std::move(base));
    while (mipmaps && m_levels.back().size > 1) {
        const Level& above = m_levels.back();
        Level next;
        next.size = next_size(above.size);
        for (std::size_t f = 0; f < 6; ++f)
            next.faces[f] = reduce(above.faces[f], above.size, above.size, next.size, next.size);
        m_levels.push_back(std::move(next));
    }
}

int ReferenceCubeTexture::size(int level) const {
    return m_levels.empty() ? 0 : m_levels[static_cast<std::size_t>(std::clamp(level, 0, levels() - 1))].size;
}

dvec4 ReferenceCubeTexture::texel(int level, CubeFace face, int i, int j) const {
    if (m_levels.empty()) return incomplete;
    const Level& l = m_levels[static_cast<std::size_t>(std::clamp(level, 0, levels() - 1))];
    return l.faces[static_cast<std::size_t>(face)]
                  [static_cast<std::size_t>(std::clamp(j, 0, l.size - 1)) * l.size +
                   std::clamp(i, 0, l.size - 1)];
}

dvec4 ReferenceCubeTexture::fetch(const Level& level, int face, int i, int j, bool seamless) const {
    const int n = level.size;
    auto at = [&](int f, int x, int y) {
        return level.faces[static_cast<std::size_t>(f)]
                          [static_cast<std::size_t>(std::clamp(y, 0, n - 1)) * n + std::clamp(x, 0, n - 1)];
    };
    const bool out_i = i < 0 || i >= n, out_j = j < 0 || j >= n;
    if (!seamless || (!out_i && !out_j)) return at(face, i, j);  // CLAMP_TO_EDGE within the face
    if (out_i && out_j) {
        // A cube corner: no single neighbour holds this tap; the spec's suggestion is the
        // mean of the three texels that do meet there.
        const int ci = std::clamp(i, 0, n - 1), cj = std::clamp(j, 0, n - 1);
        return (fetch(level, face, ci, j, true) + fetch(level, face, i, cj, true) + at(face, ci, cj)) /
               3.0;
    }
    // The tap's centre, on this face's plane extended past the edge, projects onto the
    // neighbouring face inside its edge texel (a distance of at least a quarter texel from the
    // texel's borders in both directions, so rounding cannot pick another one).
    const CubeCoord c = direction_to_cube(cube_face_direction(face, (i + 0.5) / n, (j + 0.5) / n));
    return at(static_cast<int>(c.face), static_cast<int>(std::floor(c.s * n)),
              static_cast<int>(std::floor(c.t * n)));
}

dvec4 ReferenceCubeTexture::sample_level(const Level& level, const CubeCoord& coord, bool linear,
                                         bool seamless) const {
    const int face = static_cast<int>(coord.face);
    const double u = coord.s * level.size, v = coord.t * level.size;
    if (!linear)
        return fetch(level, face, static_cast<int>(std::floor(u)), static_cast<int>(std::floor(v)), false);
    const double uf = std::floor(u - 0.5), vf = std::floor(v - 0.5);
    const double a = (u - 0.5) - uf, b = (v - 0.5) - vf;
    const int i0 = static_cast<int>(uf), j0 = static_cast<int>(vf);
    return (1 - a) * (1 - b) * fetch(level, face, i0, j0, seamless) +
           a * (1 - b) * fetch(level, face, i0 + 1, j0, seamless) +
           (1 - a) * b * fetch(level, face, i0, j0 + 1, seamless) +
           a * b * fetch(level, face, i0 + 1, j0 + 1, seamless);
}

dvec4 ReferenceCubeTexture::sample(dvec3 dir, SampleFilter filter, bool seamless, double lod) const {
    if (m_levels.empty()) return incomplete;
    if (!finite(dir)) return nan4;
    const CubeCoord coord = direction_to_cube(dir);
    switch (filter) {
        case SampleFilter::nearest: return sample_level(m_levels[0], coord, false, false);
        case SampleFilter::bilinear: return sample_level(m_levels[0], coord, true, seamless);
        case SampleFilter::trilinear: break;
    }
    return trilinear(levels(), lod, [&](int level) {
        return sample_level(m_levels[static_cast<std::size_t>(level)], coord, true, seamless);
    });
}

}  // namespace tamarin
