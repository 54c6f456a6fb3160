// Image comparison and difference images, with the metrics of OpenImageIO's
// ImageBufAlgo::compare (largest error and where, RMSE over every channel, pixels with any
// channel over the threshold), computed here so that comparing PNGs needs no OpenImageIO.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>

#include "image/image.h"

namespace tamarin {
namespace {

// Amplification of |a − b| in difference images: one 8-bit step becomes 10 steps, visible when
// the image is viewed with the contrast turned up, and a clear error is saturated.
constexpr float difference_gain = 10.0f;

std::string size_text(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

std::optional<Diagnostic> check_comparable(const Image& actual, const Image& expected) {
    if (actual.width != expected.width || actual.height != expected.height)
        return Diagnostic::error("image sizes differ: " + size_text(actual) + " vs " +
                                 size_text(expected));
    if (actual.channels != expected.channels)
        return Diagnostic::error("image channel counts differ: " +
                                 std::to_string(actual.channels) + " vs " +
                                 std::to_string(expected.channels));
    for (const Image* image : {&actual, &expected})
        if (image->channels < 1 || image->channels > 4 ||
            image->pixels.size() != image->byte_size())
            return Diagnostic::error("invalid image: " + size_text(*image) + ", " +
                                     std::to_string(image->channels) + " channels, " +
                                     std::to_string(image->pixels.size()) + " bytes");
    return std::nullopt;
}

// Pixel values in [0, 1] units as floats. `to_srgb` encodes linear f32 colour (not alpha) to
// sRGB so it can be compared with an sRGB u8 image in that image's encoding.
std::vector<float> unit_floats(const Image& image, bool to_srgb) {
    std::vector<float> out(static_cast<std::size_t>(image.width) * image.height * image.channels);
    if (image.type == PixelType::u8) {
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = image.pixels[i] / 255.0f;
        return out;
    }
    std::memcpy(out.data(), image.pixels.data(), out.size() * sizeof(float));
    if (to_srgb) {
        const bool has_alpha = image.channels == 2 || image.channels == 4;
        for (std::size_t i = 0; i < out.size(); ++i)
            if (!(has_alpha && i % image.channels == std::size_t(image.channels - 1)))
                out[i] = linear_to_srgb(out[i]);
    }
    return out;
}

// Both images as float data in one encoding: the u8 one's when exactly one of them is sRGB u8.
struct FloatPair {
    std::vector<float> a, b;
};

FloatPair common_encoding(const Image& actual, const Image& expected) {
    auto is_srgb_u8 = [](const Image& i) {
        return i.type == PixelType::u8 && i.encoding == ColorEncoding::srgb;
    };
    const bool a_srgb = is_srgb_u8(actual), b_srgb = is_srgb_u8(expected);
    return {unit_floats(actual, b_srgb && !a_srgb), unit_floats(expected, a_srgb && !b_srgb)};
}

}  // namespace

Expected<ImageComparison> compare_images(const Image& actual, const Image& expected,
                                         double tolerance) {
    if (auto error = check_comparable(actual, expected)) return *error;
    ImageComparison result;
    result.pixel_count = static_cast<std::uint64_t>(actual.width) * actual.height;
    result.psnr = std::numeric_limits<double>::infinity();
    if (result.pixel_count == 0) return result;

    const FloatPair data = common_encoding(actual, expected);
    // 8-bit differences are whole steps of 1/255, but they are measured between float values,
    // so a one-step difference can come out a hair above a one-step tolerance. Half a millionth
    // absorbs that and can never admit a further step.
    const bool quantised = actual.type == PixelType::u8 && expected.type == PixelType::u8;
    const auto t = static_cast<float>(tolerance + (quantised ? 5e-7 : 0.0));
    const int n = actual.channels;
    double squares = 0.0;
    float max_error = 0.0f;
    std::size_t i = 0;
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            bool failed = false;
            for (int c = 0; c < n; ++c, ++i) {
                const float e = std::fabs(data.a[i] - data.b[i]);
                squares += static_cast<double>(e) * e;
                failed = failed || e > t;
                if (e > max_error) {  // the first pixel with the largest error, as OIIO reports
                    max_error = e;
                    result.max_error_x = x;
                    result.max_error_y = y;
                }
            }
            result.failing_pixels += failed ? 1 : 0;
        }
    }
    result.max_error = max_error;
    result.rmse = std::sqrt(squares / static_cast<double>(data.a.size()));
    result.psnr = result.rmse > 0.0 ? 20.0 * std::log10(1.0 / result.rmse)
                                    : std::numeric_limits<double>::infinity();
    return result;
}

Expected<Image> difference_image(const Image& actual, const Image& expected) {
    if (auto error = check_comparable(actual, expected)) return *error;
    Image out = make_image(actual.width, actual.height, 3, PixelType::u8, ColorEncoding::srgb);
    if (out.empty()) return out;

    const FloatPair data = common_encoding(actual, expected);
    // Fold everything into RGB: grey images are replicated, and an alpha difference lightens
    // all three channels so it is not lost.
    const int n = actual.channels;
    const bool has_alpha = n == 2 || n == 4;
    const auto amplified = [&](std::size_t pixel, int c) {
        const std::size_t i = pixel * n + c;
        return std::clamp(std::fabs(data.a[i] - data.b[i]) * difference_gain, 0.0f, 1.0f);
    };
    const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int c = 0; c < 3; ++c) {
            float v = amplified(p, n < 3 ? 0 : c);
            if (has_alpha) v = std::max(v, amplified(p, n - 1));
            out.pixels[p * 3 + c] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
        }
    }
    return out;
}

}  // namespace tamarin
