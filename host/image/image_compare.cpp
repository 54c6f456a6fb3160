// Image comparison and difference images, with the metrics computed by OpenImageIO's
// ImageBufAlgo rather than by hand.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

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

OIIO::ImageBuf wrap(const Image& image, std::vector<float>& data) {
    const OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    return OIIO::ImageBuf(spec, data.data());
}

}  // namespace

Expected<ImageComparison> compare_images(const Image& actual, const Image& expected,
                                         double tolerance) {
    if (auto error = check_comparable(actual, expected)) return *error;
    ImageComparison result;
    result.pixel_count = static_cast<std::uint64_t>(actual.width) * actual.height;
    result.psnr = std::numeric_limits<double>::infinity();
    if (result.pixel_count == 0) return result;

    FloatPair data = common_encoding(actual, expected);
    const OIIO::ImageBuf a = wrap(actual, data.a);
    const OIIO::ImageBuf b = wrap(expected, data.b);
    // 8-bit differences are whole steps of 1/255, but OIIO measures them between float values,
    // so a one-step difference can come out a hair above a one-step tolerance. Half a millionth
    // absorbs that and can never admit a further step.
    const bool quantised = actual.type == PixelType::u8 && expected.type == PixelType::u8;
    const auto t = static_cast<float>(tolerance + (quantised ? 5e-7 : 0.0));
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(a, b, t, t);
    // OIIO sets `error` whenever any pixel fails the threshold; only without failures does it
    // mean the comparison itself could not run.
    if (r.error && r.nfail == 0)
        return Diagnostic::error("cannot compare images: " + OIIO::geterror());

    result.max_error = r.maxerror;
    result.rmse = r.rms_error;
    // OIIO's PSNR is 20·log10(1 / rmse) as well; computing it here pins +inf for identity.
    result.psnr = r.rms_error > 0.0 ? 20.0 * std::log10(1.0 / r.rms_error)
                                    : std::numeric_limits<double>::infinity();
    result.failing_pixels = r.nfail;
    if (r.maxerror > 0.0) {
        result.max_error_x = r.maxx;
        result.max_error_y = r.maxy;
    }
    return result;
}

Expected<Image> difference_image(const Image& actual, const Image& expected) {
    if (auto error = check_comparable(actual, expected)) return *error;
    Image out = make_image(actual.width, actual.height, 3, PixelType::u8, ColorEncoding::srgb);
    if (out.empty()) return out;

    namespace iba = OIIO::ImageBufAlgo;
    FloatPair data = common_encoding(actual, expected);
    const OIIO::ImageBuf a = wrap(actual, data.a);
    const OIIO::ImageBuf b = wrap(expected, data.b);
    OIIO::ImageBuf diff = iba::absdiff(a, b);
    diff = iba::clamp(iba::mul(diff, difference_gain), 0.0f, 1.0f);

    // Fold everything into RGB: grey images are replicated, and an alpha difference lightens
    // all three channels so it is not lost.
    const int n = actual.channels;
    const bool has_alpha = n == 2 || n == 4;
    const int grey[] = {0, 0, 0};
    const int rgb[] = {0, 1, 2};
    OIIO::ImageBuf colour = iba::channels(diff, 3, n < 3 ? grey : rgb);
    if (has_alpha) {
        const int alpha[] = {n - 1, n - 1, n - 1};
        colour = iba::max(colour, iba::channels(diff, 3, alpha));
    }
    if (colour.has_error() ||
        !colour.get_pixels(colour.roi(), OIIO::TypeDesc::UINT8, out.pixels.data()))
        return Diagnostic::error("cannot build difference image: " + colour.geterror());
    return out;
}

}  // namespace tamarin
