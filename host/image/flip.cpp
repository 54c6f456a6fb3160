#include "image/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace tamarin {

namespace {

constexpr double k_pi = 3.14159265358979323846;

// The paper's constants.
constexpr double k_qc = 0.7, k_pc = 0.4, k_pt = 0.95;  // colour: exponent, cut-off, target
constexpr double k_qf = 0.5;                           // feature exponent
constexpr double k_feature_width = 0.082;              // degrees: the edge/point detector's w

// Contrast sensitivity as a sum of two Gaussians in the spatial domain (a1, b1, a2, b2), for
// the achromatic, red-green and blue-yellow channels.
struct Csf {
    double a1, b1, a2, b2;
};
constexpr std::array<Csf, 3> k_csf = {{{1.0, 0.0047, 0.0, 1e-5}, {1.0, 0.0053, 0.0, 1e-5}, {34.1, 0.04, 13.5, 0.025}}};

// CIE XYZ of linear sRGB (D65) and back.
constexpr double k_rgb_to_xyz[3][3] = {{0.4124564, 0.3575761, 0.1804375},
                                       {0.2126729, 0.7151522, 0.0721750},
                                       {0.0193339, 0.1191920, 0.9503041}};
constexpr double k_xyz_to_rgb[3][3] = {{3.2404542, -1.5371385, -0.4985314},
                                       {-0.9692660, 1.8760108, 0.0415560},
                                       {0.0556434, -0.2040259, 1.0572252}};
// The reference white: XYZ of RGB (1, 1, 1).
constexpr double k_white[3] = {0.950470, 1.0, 1.088830};

using Vec3 = std::array<double, 3>;

Vec3 multiply(const double m[3][3], const Vec3& v) {
    return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// YyCxCz: CIELAB without its cube root, linear in XYZ, so it may be filtered.
Vec3 xyz_to_ycxcz(const Vec3& xyz) {
    const double x = xyz[0] / k_white[0], y = xyz[1] / k_white[1], z = xyz[2] / k_white[2];
    return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Vec3 ycxcz_to_xyz(const Vec3& c) {
    const double y = (c[0] + 16.0) / 116.0;
    return {(c[1] / 500.0 + y) * k_white[0], y * k_white[1], (y - c[2] / 200.0) * k_white[2]};
}

double lab_f(double t) {
    constexpr double delta = 6.0 / 29.0;
    return t > delta * delta * delta ? std::cbrt(t) : t / (3 * delta * delta) + 4.0 / 29.0;
}

// CIELAB with a and b scaled by 0.01·L (Hunt: colourfulness falls with lightness).
Vec3 hunt_lab_of_linear_rgb(const Vec3& rgb) {
    const Vec3 xyz = multiply(k_rgb_to_xyz, rgb);
    const double fx = lab_f(xyz[0] / k_white[0]), fy = lab_f(xyz[1] / k_white[1]), fz = lab_f(xyz[2] / k_white[2]);
    const double l = 116.0 * fy - 16.0;
    return {l, 0.01 * l * 500.0 * (fx - fy), 0.01 * l * 200.0 * (fy - fz)};
}

// HyAB: city-block in lightness, Euclidean in chroma.
double hyab(const Vec3& a, const Vec3& b) {
    return std::abs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]);
}

// Linear RGB in [0, 1] per pixel, from 8-bit sRGB or float linear of 1 to 4 channels.
std::vector<Vec3> linear_rgb(const Image& image) {
    std::vector<Vec3> out(static_cast<std::size_t>(image.width) * image.height);
    const std::size_t channels = static_cast<std::size_t>(image.channels);
    for (std::size_t i = 0; i < out.size(); ++i) {
        Vec3 rgb{};
        for (std::size_t c = 0; c < 3; ++c) {
            const std::size_t source = image.channels >= 3 ? c : 0;  // grey: one channel for all
            double value = 0;
            if (image.type == PixelType::u8) {
                const double encoded = image.pixels[i * channels + source] / 255.0;
                value = image.encoding == ColorEncoding::srgb ? srgb_to_linear(static_cast<float>(encoded)) : encoded;
            } else {
                float f = 0;
                std::memcpy(&f, image.pixels.data() + (i * channels + source) * 4, 4);
                value = f;
            }
            rgb[c] = std::clamp(std::isfinite(value) ? value : 0.0, 0.0, 1.0);
        }
        out[i] = rgb;
    }
    return out;
}

// Separable convolution of one channel with clamp-to-edge borders.
std::vector<double> convolve(const std::vector<double>& in, int width, int height, const std::vector<double>& kx,
                             const std::vector<double>& ky) {
    const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2);
    std::vector<double> rows(in.size()), out(in.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum = 0;
            for (int k = -rx; k <= rx; ++k)
                sum += kx[static_cast<std::size_t>(k + rx)] * in[static_cast<std::size_t>(y) * width + std::clamp(x + k, 0, width - 1)];
            rows[static_cast<std::size_t>(y) * width + x] = sum;
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum = 0;
            for (int k = -ry; k <= ry; ++k)
                sum += ky[static_cast<std::size_t>(k + ry)] * rows[static_cast<std::size_t>(std::clamp(y + k, 0, height - 1)) * width + x];
            out[static_cast<std::size_t>(y) * width + x] = sum;
        }
    return out;
}

// The three YyCxCz channels of `rgb`, each filtered by its CSF: S(x) = Σ a·√(π/b)·exp(−π²x²/b)
// with x in degrees, as a sum of separable Gaussians normalised so the kernel sums to 1.
std::array<std::vector<double>, 3> csf_filtered(const std::vector<Vec3>& rgb, int width, int height, double ppd) {
    std::array<std::vector<double>, 3> channels;
    for (auto& c : channels) c.resize(rgb.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) {
        const Vec3 c = xyz_to_ycxcz(multiply(k_rgb_to_xyz, rgb[i]));
        for (std::size_t k = 0; k < 3; ++k) channels[k][i] = c[k];
    }
    // The widest Gaussian sets the radius: 3 standard deviations, σ = √(b / 2π²) degrees.
    const double widest_b = 0.04;
    const int radius = static_cast<int>(std::ceil(3.0 * std::sqrt(widest_b / (2 * k_pi * k_pi)) * ppd));
    std::array<std::vector<double>, 3> filtered;
    for (std::size_t k = 0; k < 3; ++k) {
        const Csf& csf = k_csf[k];
        std::vector<double> result(rgb.size(), 0.0);
        double total = 0;
        std::array<std::vector<double>, 2> kernels;
        std::array<double, 2> weights{};
        for (int g = 0; g < 2; ++g) {
            const double a = g == 0 ? csf.a1 : csf.a2, b = g == 0 ? csf.b1 : csf.b2;
            weights[g] = a * std::sqrt(k_pi / b);
            double sum = 0;
            for (int x = -radius; x <= radius; ++x) {
                const double degrees = x / ppd;
                kernels[g].push_back(std::exp(-k_pi * k_pi * degrees * degrees / b));
                sum += kernels[g].back();
            }
            total += weights[g] * sum * sum;
        }
        for (int g = 0; g < 2; ++g) {
            if (weights[g] == 0) continue;
            const auto part = convolve(channels[k], width, height, kernels[g], kernels[g]);
            for (std::size_t i = 0; i < result.size(); ++i) result[i] += weights[g] * part[i] / total;
        }
        filtered[k] = std::move(result);
    }
    return filtered;
}

// A derivative-of-Gaussian kernel (order 1: edges, 2: points) along one axis, with its positive
// weights summing to 1 and its negative ones to −1, and the Gaussian across, summing to 1.
void feature_kernels(double ppd, int order, std::vector<double>& along, std::vector<double>& across) {
    const double sigma = 0.5 * k_feature_width * ppd;
    const int radius = static_cast<int>(std::ceil(3 * sigma));
    along.clear();
    across.clear();
    double positive = 0, negative = 0, gauss = 0;
    for (int x = -radius; x <= radius; ++x) {
        const double g = std::exp(-(x * x) / (2 * sigma * sigma));
        const double d = order == 1 ? -x * g : (x * x / (sigma * sigma) - 1) * g;
        along.push_back(d);
        across.push_back(g);
        (d > 0 ? positive : negative) += d;
        gauss += g;
    }
    for (double& d : along) d = d > 0 ? d / positive : (negative < 0 ? d / -negative : 0);
    for (double& g : across) g /= gauss;
}

// |edge| and |point| response of the normalised luminance (Y / Y_white, in [0, 1]).
struct Features {
    std::vector<double> edge, point;
};

Features features(const std::vector<Vec3>& rgb, int width, int height, double ppd) {
    std::vector<double> luminance(rgb.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) luminance[i] = (xyz_to_ycxcz(multiply(k_rgb_to_xyz, rgb[i]))[0] + 16) / 116;
    Features f;
    for (int order = 1; order <= 2; ++order) {
        std::vector<double> along, across;
        feature_kernels(ppd, order, along, across);
        const auto dx = convolve(luminance, width, height, along, across);
        const auto dy = convolve(luminance, width, height, across, along);
        auto& out = order == 1 ? f.edge : f.point;
        out.resize(rgb.size());
        for (std::size_t i = 0; i < rgb.size(); ++i) out[i] = std::hypot(dx[i], dy[i]);
    }
    return f;
}

}  // namespace

double flip_pixels_per_degree(double distance_m, double width_m, double pixels) {
    return distance_m * (pixels / width_m) * (k_pi / 180.0);
}

double FlipMap::mean() const {
    if (error.empty()) return 0;
    double sum = 0;
    for (const float e : error) sum += e;
    return sum / static_cast<double>(error.size());
}

double FlipMap::percentile(double p) const {
    if (error.empty()) return 0;
    std::vector<float> sorted = error;
    const auto rank = static_cast<std::size_t>(
        std::clamp(std::ceil(p / 100.0 * static_cast<double>(sorted.size())) - 1, 0.0, static_cast<double>(sorted.size() - 1)));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank), sorted.end());
    return sorted[rank];
}

Expected<FlipMap> flip_error(const Image& reference, const Image& test, double ppd) {
    if (reference.width != test.width || reference.height != test.height)
        return Diagnostic::error("flip: the images differ in size (" + std::to_string(reference.width) + "x" +
                                 std::to_string(reference.height) + " against " + std::to_string(test.width) + "x" +
                                 std::to_string(test.height) + ")");
    if (reference.empty() || reference.channels < 1 || test.channels < 1) return Diagnostic::error("flip: an image is empty");
    if (!(ppd > 0) || !std::isfinite(ppd)) return Diagnostic::error("flip: pixels per degree must be a positive number");
    const int w = reference.width, h = reference.height;
    const auto rgb_ref = linear_rgb(reference), rgb_test = linear_rgb(test);

    const auto filtered_ref = csf_filtered(rgb_ref, w, h, ppd), filtered_test = csf_filtered(rgb_test, w, h, ppd);
    const Features feat_ref = features(rgb_ref, w, h, ppd), feat_test = features(rgb_test, w, h, ppd);

    const Vec3 green = hunt_lab_of_linear_rgb({0, 1, 0}), blue = hunt_lab_of_linear_rgb({0, 0, 1});
    const double cmax = std::pow(hyab(green, blue), k_qc);

    FlipMap map{w, h, std::vector<float>(rgb_ref.size())};
    auto back_to_rgb = [](const std::array<std::vector<double>, 3>& c, std::size_t i) {
        Vec3 rgb = multiply(k_xyz_to_rgb, ycxcz_to_xyz({c[0][i], c[1][i], c[2][i]}));
        for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
        return rgb;
    };
    for (std::size_t i = 0; i < map.error.size(); ++i) {
        const double distance =
            std::pow(hyab(hunt_lab_of_linear_rgb(back_to_rgb(filtered_ref, i)), hunt_lab_of_linear_rgb(back_to_rgb(filtered_test, i))), k_qc);
        const double colour = distance < k_pc * cmax ? distance * k_pt / (k_pc * cmax)
                                                     : k_pt + (distance - k_pc * cmax) / (cmax - k_pc * cmax) * (1 - k_pt);
        const double feature_difference = std::max(std::abs(feat_ref.edge[i] - feat_test.edge[i]),
                                                   std::abs(feat_ref.point[i] - feat_test.point[i]));
        const double feature = std::pow(feature_difference / std::sqrt(2.0), k_qf);
        map.error[i] = static_cast<float>(std::clamp(std::pow(colour, 1.0 - feature), 0.0, 1.0));
    }
    return map;
}

void magma(double t, unsigned char rgb[3]) {
    static constexpr unsigned char k_stops[9][3] = {{0x00, 0x00, 0x04}, {0x1D, 0x11, 0x47}, {0x51, 0x12, 0x7C},
                                                    {0x82, 0x26, 0x81}, {0xB6, 0x36, 0x79}, {0xE6, 0x51, 0x64},
                                                    {0xFB, 0x88, 0x61}, {0xFE, 0xC2, 0x87}, {0xFC, 0xFD, 0xBF}};
    const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
    const int i = std::min(static_cast<int>(x), 7);
    const double f = x - i;
    for (int c = 0; c < 3; ++c)
        rgb[c] = static_cast<unsigned char>(std::lround(k_stops[i][c] + f * (k_stops[i + 1][c] - k_stops[i][c])));
}

Image flip_heatmap(const FlipMap& map) {
    Image image = make_image(map.width, map.height, 3, PixelType::u8, ColorEncoding::srgb);
    for (std::size_t i = 0; i < map.error.size(); ++i) magma(map.error[i], &image.pixels[i * 3]);
    return image;
}

FlipVerdict judge_flip(double flip_mean, double max_abs_difference, const FlipThresholds& thresholds) {
    char reason[200];
    if (flip_mean > thresholds.mean) {
        std::snprintf(reason, sizeof reason, "mean FLIP error %.4f over the threshold %.4f", flip_mean, thresholds.mean);
        return {false, reason};
    }
    if (max_abs_difference > thresholds.max_abs) {
        std::snprintf(reason, sizeof reason,
                      "mean FLIP error %.4f is within %.4f, but a pixel differs by %.4f, over the guard %.4f "
                      "(--max-abs-diff)",
                      flip_mean, thresholds.mean, max_abs_difference, thresholds.max_abs);
        return {false, reason};
    }
    return {true, ""};
}

}  // namespace tamarin
