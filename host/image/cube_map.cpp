// Environment-map conventions and cube-map construction. Pure arithmetic on Image; files are
// read only through load_image, so this file needs no OpenImageIO.
#include "image/cube_map.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <vector>

#include "core/safe_normalize.h"

namespace tamarin {
namespace {

using glm::dvec2;
using glm::dvec3;

constexpr double pi = std::numbers::pi;
constexpr int max_face_size = 8192;

std::string size_text(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

bool is_alpha(int channel, int channels) {
    return (channels == 2 || channels == 4) && channel == channels - 1;
}

std::optional<Diagnostic> check_valid(const Image& image, const std::string& name) {
    if (image.empty() || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != image.byte_size())
        return Diagnostic::error(name, 0, 0,
                                 "'" + name + "' is not a valid image (" + size_text(image) +
                                     ", " + std::to_string(image.channels) + " channels, " +
                                     std::to_string(image.pixels.size()) + " bytes)");
    return std::nullopt;
}

// ---- Pixel access in linear float ----

// The image's values as linear floats (u8 sRGB colour decoded; alpha never is).
std::vector<float> linear_values(const Image& image) {
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height * image.channels;
    std::vector<float> out(n);
    if (image.type == PixelType::f32) {
        std::memcpy(out.data(), image.pixels.data(), n * sizeof(float));
        return out;
    }
    float decode[256];
    for (int i = 0; i < 256; ++i) decode[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
    const bool srgb = image.encoding == ColorEncoding::srgb;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t v = image.pixels[i];
        const bool colour = !is_alpha(static_cast<int>(i % image.channels), image.channels);
        out[i] = srgb && colour ? decode[v] : static_cast<float>(v) / 255.0f;
    }
    return out;
}

// Writes linear values into texel (x, y) in the image's own type and encoding.
void store_linear(Image& image, int x, int y, const float* values) {
    const std::size_t index = (static_cast<std::size_t>(y) * image.width + x) * image.channels;
    if (image.type == PixelType::f32) {
        std::memcpy(image.pixels.data() + index * sizeof(float), values,
                    image.channels * sizeof(float));
        return;
    }
    for (int c = 0; c < image.channels; ++c) {
        float v = values[c];
        if (image.encoding == ColorEncoding::srgb && !is_alpha(c, image.channels))
            v = linear_to_srgb(v);  // also clamps to [0, 1] and maps NaN to 0
        else
            v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
        image.pixels[index + c] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
}

void store_rgba(Image& image, int x, int y, const dvec3& rgb) {
    const float values[4] = {static_cast<float>(rgb.r), static_cast<float>(rgb.g),
                             static_cast<float>(rgb.b), 1.0f};
    store_linear(image, x, y, values);
}

// ---- Cross layouts ----

struct Block {
    int column, row;
    bool rotated;  // stored turned by 180°
};

// Block positions in CubeFace order.
constexpr Block horizontal_blocks[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false},
                                        {1, 2, false}, {1, 1, false}, {3, 1, false}};
constexpr Block vertical_blocks[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false},
                                      {1, 2, false}, {1, 1, false}, {1, 3, true}};

// Copies a face to its block of the cross, or the block back into a face.
void copy_block(const Block& block, int n, const Image& from, Image& to, bool to_cross) {
    const std::size_t bpp = from.bytes_per_pixel();
    const int cross_width = to_cross ? to.width : from.width;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int x = block.column * n + (block.rotated ? n - 1 - i : i);
            const int y = block.row * n + (block.rotated ? n - 1 - j : j);
            const std::size_t face_at = (static_cast<std::size_t>(j) * n + i) * bpp;
            const std::size_t cross_at = (static_cast<std::size_t>(y) * cross_width + x) * bpp;
            std::memcpy(to.pixels.data() + (to_cross ? cross_at : face_at),
                        from.pixels.data() + (to_cross ? face_at : cross_at), bpp);
        }
}

// ---- Face files ----

std::string type_text(const Image& image) {
    if (image.type == PixelType::f32) return "float";
    return image.encoding == ColorEncoding::srgb ? "8-bit sRGB" : "8-bit linear";
}

// Widens an image to `channels` (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA): grey is replicated
// into RGB and missing alpha is opaque.
Image widen_channels(const Image& src, int channels) {
    if (src.channels == channels) return src;
    Image out = make_image(src.width, src.height, channels, src.type, src.encoding);
    const std::size_t bpc = src.bytes_per_channel();
    const std::uint8_t one_u8 = 255;
    const float one_f32 = 1.0f;
    const void* one = src.type == PixelType::u8 ? static_cast<const void*>(&one_u8)
                                                : static_cast<const void*>(&one_f32);
    const bool src_alpha = src.channels == 2 || src.channels == 4;
    const std::size_t pixels = static_cast<std::size_t>(src.width) * src.height;
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* s = src.pixels.data() + p * src.bytes_per_pixel();
        std::uint8_t* d = out.pixels.data() + p * out.bytes_per_pixel();
        const int colour_channels = channels >= 3 ? 3 : 1;
        for (int c = 0; c < colour_channels; ++c) {
            const int from = src.channels >= 3 ? c : 0;
            std::memcpy(d + c * bpc, s + from * bpc, bpc);
        }
        if (channels == 2 || channels == 4) {
            const void* alpha = src_alpha ? s + (src.channels - 1) * bpc : one;
            std::memcpy(d + (channels - 1) * bpc, alpha, bpc);
        }
    }
    return out;
}

// ---- Sampling an equirectangular image ----

// Bilinear lookup at (u, v) with texel centres at (i + 0.5) / size: wraps in u, clamps in v.
void sample_bilinear(const std::vector<float>& data, int width, int height, int channels,
                     double u, double v, float* out) {
    const double x = u * width - 0.5, y = v * height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    auto wrap = [width](double i) {
        const long long w = width;
        return static_cast<int>(((static_cast<long long>(i) % w) + w) % w);
    };
    auto clamp_row = [height](double j) {
        return static_cast<int>(std::clamp(j, 0.0, static_cast<double>(height - 1)));
    };
    const int i0 = wrap(x0), i1 = wrap(x0 + 1.0);
    const int j0 = clamp_row(y0), j1 = clamp_row(y0 + 1.0);
    auto at = [&](int i, int j, int c) {
        return static_cast<double>(
            data[(static_cast<std::size_t>(j) * width + i) * channels + c]);
    };
    for (int c = 0; c < channels; ++c) {
        const double top = at(i0, j0, c) + fx * (at(i1, j0, c) - at(i0, j0, c));
        const double bottom = at(i0, j1, c) + fx * (at(i1, j1, c) - at(i0, j1, c));
        out[c] = static_cast<float>(top + fy * (bottom - top));
    }
}

int clamp_samples(int samples_per_axis) { return std::clamp(samples_per_axis, 1, 16); }

// Mean radiance over an n × n grid of sub-texel positions; `direction` maps the position
// (in the image's [0, 1]² coordinates) to a world direction.
template <class DirectionFn>
dvec3 texel_mean(const RadianceFn& radiance, int i, int j, int width, int height, int n,
                 DirectionFn&& direction) {
    dvec3 sum(0.0);
    for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) {
            const double x = (i + (a + 0.5) / n) / width;
            const double y = (j + (b + 0.5) / n) / height;
            sum += radiance(direction(x, y));
        }
    return sum / static_cast<double>(n * n);
}

}  // namespace

const char* cube_face_name(int face) {
    static constexpr const char* names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    return face >= 0 && face < 6 ? names[face] : "?";
}

dvec3 cube_face_direction(int face, double s, double t) {
    // Inverting the spec's table with |ma| = 1: sc = 2s − 1, tc = 2t − 1.
    const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
    dvec3 d;
    switch (std::clamp(face, 0, 5)) {
        case 0: d = {1.0, -tc, -sc}; break;    // +X: sc = −rz, tc = −ry
        case 1: d = {-1.0, -tc, sc}; break;    // −X: sc = +rz, tc = −ry
        case 2: d = {sc, 1.0, tc}; break;      // +Y: sc = +rx, tc = +rz
        case 3: d = {sc, -1.0, -tc}; break;    // −Y: sc = +rx, tc = −rz
        case 4: d = {sc, -tc, 1.0}; break;     // +Z: sc = +rx, tc = −ry
        default: d = {-sc, -tc, -1.0}; break;  // −Z: sc = −rx, tc = −ry
    }
    return safe_normalize(d);
}

CubeCoord direction_to_cube(dvec3 dir) {
    const dvec3 r = safe_normalize(dir);
    const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    CubeCoord coord;
    double sc, tc, ma;
    if (ax >= ay && ax >= az) {
        ma = ax;
        if (r.x >= 0.0) {
            coord.face = CubeFace::pos_x, sc = -r.z, tc = -r.y;
        } else {
            coord.face = CubeFace::neg_x, sc = r.z, tc = -r.y;
        }
    } else if (ay >= az) {
        ma = ay;
        if (r.y >= 0.0) {
            coord.face = CubeFace::pos_y, sc = r.x, tc = r.z;
        } else {
            coord.face = CubeFace::neg_y, sc = r.x, tc = -r.z;
        }
    } else {
        ma = az;
        if (r.z >= 0.0) {
            coord.face = CubeFace::pos_z, sc = r.x, tc = -r.y;
        } else {
            coord.face = CubeFace::neg_z, sc = -r.x, tc = -r.y;
        }
    }
    // ma ≥ 1/√3 for a unit vector; the clamp only absorbs rounding.
    coord.s = std::clamp(0.5 * (sc / ma + 1.0), 0.0, 1.0);
    coord.t = std::clamp(0.5 * (tc / ma + 1.0), 0.0, 1.0);
    return coord;
}

dvec2 direction_to_equirect(dvec3 dir) {
    const dvec3 d = safe_normalize(dir);
    // atan2(±0, −0) would be ±π; a pole has no azimuth, so give it the middle.
    const double u = d.x == 0.0 && d.z == 0.0 ? 0.5 : 0.5 + std::atan2(d.x, -d.z) / (2.0 * pi);
    const double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / pi;
    return {u, v};
}

dvec3 equirect_direction(double u, double v) {
    const double phi = (u - 0.5) * 2.0 * pi, theta = v * pi;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

dvec2 direction_to_sphere_map(dvec3 eye_dir) {
    const dvec3 r = safe_normalize(eye_dir);
    const double m = 2.0 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    if (!(m > 0.0)) return {1.0, 0.5};  // exactly (0, 0, −1): anywhere on the rim
    return {r.x / m + 0.5, r.y / m + 0.5};
}

dvec3 sphere_map_direction(double s, double t) {
    const double x = 2.0 * s - 1.0, y = 2.0 * t - 1.0;
    const double rr = x * x + y * y;
    if (!(rr <= 1.0)) return {0.0, 0.0, -1.0};  // outside the disc (or NaN): the rim
    const dvec3 n(x, y, std::sqrt(std::max(0.0, 1.0 - rr)));
    return 2.0 * n.z * n - dvec3(0.0, 0.0, 1.0);
}

Expected<CubeImage> load_cube_faces(const std::array<std::filesystem::path, 6>& files,
                                    const ImageLimits& limits) {
    CubeImage cube;
    auto quoted = [&](int face) {
        return std::string("face ") + cube_face_name(face) + " '" +
               files[face].filename().string() + "'";
    };
    for (int f = 0; f < 6; ++f) {
        Expected<Image> loaded = load_image(files[f], limits);
        if (!loaded) return loaded.error();
        Image& face = cube.faces[f] = std::move(loaded).value();
        auto fail = [&](std::string message) {
            return Diagnostic::error(files[f].string(), 0, 0, std::move(message));
        };
        if (face.width != face.height)
            return fail(quoted(f) + " is " + size_text(face) + "; cube faces must be square");
        const Image& first = cube.faces[0];
        if (face.width != first.width)
            return fail(quoted(f) + " is " + size_text(face) + " but " + quoted(0) + " is " +
                        size_text(first));
        if (face.type != first.type || face.encoding != first.encoding)
            return fail(quoted(f) + " is " + type_text(face) + " but " + quoted(0) + " is " +
                        type_text(first));
    }
    bool colour = false, alpha = false;
    for (const Image& face : cube.faces) {
        colour = colour || face.channels >= 3;
        alpha = alpha || face.channels == 2 || face.channels == 4;
    }
    const int channels = (colour ? 3 : 1) + (alpha ? 1 : 0);
    for (Image& face : cube.faces) face = widen_channels(face, channels);
    return cube;
}

Expected<CubeImage> cube_from_strip(const Image& strip, const std::string& display_name) {
    if (auto error = check_valid(strip, display_name)) return *error;
    if (!strip.cube_strip || strip.height != 6 * strip.width)
        return Diagnostic::error(display_name, 0, 0,
                                 "'" + display_name + "' is a " + size_text(strip) +
                                     " image, not a cube map; 'cube' takes a DDS cube map, six files, a folder "
                                     "of faces or a pattern (a 4:3 or 3:4 cross is 'cross')");
    CubeImage cube;
    const int n = strip.width;
    const std::size_t face_bytes = static_cast<std::size_t>(n) * n * strip.bytes_per_pixel();
    for (int f = 0; f < 6; ++f) {
        cube.faces[f] = make_image(n, n, strip.channels, strip.type, strip.encoding);
        std::memcpy(cube.faces[f].pixels.data(), strip.pixels.data() + f * face_bytes, face_bytes);
    }
    return cube;
}

Expected<CubeImage> cube_from_cross(const Image& cross, const std::string& display_name) {
    if (auto error = check_valid(cross, display_name)) return *error;
    const Block* blocks = nullptr;
    int n = 0;
    if (cross.width * 3 == cross.height * 4) {
        blocks = horizontal_blocks;
        n = cross.width / 4;
    } else if (cross.width * 4 == cross.height * 3) {
        blocks = vertical_blocks;
        n = cross.width / 3;
    } else {
        return Diagnostic::error(display_name, 0, 0,
                                 "'" + display_name + "' is " + size_text(cross) +
                                     "; a cube cross must be 4:3 (horizontal) or 3:4 (vertical)");
    }
    CubeImage cube;
    for (int f = 0; f < 6; ++f) {
        cube.faces[f] = make_image(n, n, cross.channels, cross.type, cross.encoding);
        copy_block(blocks[f], n, cross, cube.faces[f], false);
    }
    return cube;
}

Image make_cross(const CubeImage& cube, CrossLayout layout) {
    const Image& first = cube.faces[0];
    const int n = first.width;
    for (const Image& face : cube.faces)
        if (face.width != n || face.height != n || face.channels != first.channels ||
            face.type != first.type || face.encoding != first.encoding ||
            face.pixels.size() != face.byte_size())
            return {};
    const bool horizontal = layout == CrossLayout::horizontal;
    Image cross = make_image(n * (horizontal ? 4 : 3), n * (horizontal ? 3 : 4), first.channels,
                             first.type, first.encoding);
    if (cross.empty()) return cross;
    const Block* blocks = horizontal ? horizontal_blocks : vertical_blocks;
    for (int f = 0; f < 6; ++f)
        copy_block(blocks[f], n, cube.faces[f], cross, true);
    return cross;
}

Expected<CubeImage> cube_from_equirect(const Image& equirect, int face_size,
                                       const std::string& display_name) {
    if (auto error = check_valid(equirect, display_name)) return *error;
    if (equirect.width != 2 * equirect.height)
        return Diagnostic::error(display_name, 0, 0,
                                 "'" + display_name + "' is " + size_text(equirect) +
                                     "; an equirectangular image must be 2:1");
    if (face_size < 1 || face_size > max_face_size)
        return Diagnostic::error(display_name, 0, 0,
                                 "cube face size " + std::to_string(face_size) +
                                     " is out of range; expected 1 to " +
                                     std::to_string(max_face_size));

    const int w = equirect.width, h = equirect.height, channels = equirect.channels;
    const std::vector<float> data = linear_values(equirect);
    // The equator of a face spans 90° over face_size texels and the equirect 360° over w, so
    // the source has w / 4·face_size texels per face texel there: average that many taps per
    // axis so a fine source is filtered rather than point-sampled.
    const int taps = std::clamp((w + 4 * face_size - 1) / (4 * face_size), 1, 8);
    CubeImage cube;
    std::vector<float> sum(channels), tap(channels);
    for (int f = 0; f < 6; ++f) {
        Image& face = cube.faces[f] = make_image(face_size, face_size, channels, equirect.type,
                                                 equirect.encoding);
        for (int j = 0; j < face_size; ++j)
            for (int i = 0; i < face_size; ++i) {
                std::fill(sum.begin(), sum.end(), 0.0f);
                for (int b = 0; b < taps; ++b)
                    for (int a = 0; a < taps; ++a) {
                        const double s = (i + (a + 0.5) / taps) / face_size;
                        const double t = (j + (b + 0.5) / taps) / face_size;
                        const dvec2 uv = direction_to_equirect(cube_face_direction(f, s, t));
                        sample_bilinear(data, w, h, channels, uv.x, uv.y, tap.data());
                        for (int c = 0; c < channels; ++c) sum[c] += tap[c];
                    }
                for (float& v : sum) v /= static_cast<float>(taps * taps);
                store_linear(face, i, j, sum.data());
            }
    }
    return cube;
}

CubeImage generate_cube(const RadianceFn& radiance, int size, int samples_per_axis) {
    const int n = clamp_samples(samples_per_axis);
    CubeImage cube;
    for (int f = 0; f < 6; ++f) {
        Image& face = cube.faces[f] =
            make_image(size, size, 4, PixelType::f32, ColorEncoding::linear);
        for (int j = 0; j < face.height; ++j)
            for (int i = 0; i < face.width; ++i)
                store_rgba(face, i, j,
                           texel_mean(radiance, i, j, size, size, n, [f](double s, double t) {
                               return cube_face_direction(f, s, t);
                           }));
    }
    return cube;
}

Image generate_equirect(const RadianceFn& radiance, int width, int samples_per_axis) {
    const int n = clamp_samples(samples_per_axis);
    Image image = make_image(width, width / 2, 4, PixelType::f32, ColorEncoding::linear);
    if (image.empty()) return make_image(0, 0, 4, PixelType::f32, ColorEncoding::linear);
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i)
            store_rgba(image, i, j,
                       texel_mean(radiance, i, j, image.width, image.height, n,
                                  [](double u, double v) { return equirect_direction(u, v); }));
    return image;
}

Image generate_sphere_map(const RadianceFn& radiance, const glm::dmat3& eye_to_world, int size,
                          int samples_per_axis) {
    const int n = clamp_samples(samples_per_axis);
    Image image = make_image(size, size, 4, PixelType::f32, ColorEncoding::linear);
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i)
            // Row coordinate y runs downwards; GL's t runs upwards: t = 1 − y.
            store_rgba(image, i, j,
                       texel_mean(radiance, i, j, size, size, n, [&](double s, double y) {
                           return eye_to_world * sphere_map_direction(s, 1.0 - y);
                       }));
    return image;
}

}  // namespace tamarin
