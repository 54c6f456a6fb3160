// Inside tamarin_image_oiio.so (see oiio_module.h): reading every format OpenImageIO knows, and
// writing EXR. No timestamps or software tags are written, so the same image gives the same bytes.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>
#include <system_error>

#include "image/image.h"
#include "image/oiio_backend.h"

namespace tamarin::detail {
namespace {

namespace fs = std::filesystem;

// OIIO messages may span lines and end in a newline; a diagnostic is one line.
std::string one_line(std::string message) {
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
        message.pop_back();
    std::string out;
    for (char c : message) {
        if (c == '\n')
            out += "; ";
        else if (c != '\r')
            out += c;
    }
    return out.empty() ? std::string("unknown error") : out;
}

// Errors from an ImageInput/ImageOutput, falling back to OIIO's global (per-thread) error, which
// is where open() and create() failures end up.
template <class Io>
std::string oiio_error(const Io* io) {
    std::string message = io ? io->geterror() : std::string();
    const std::string global = OIIO::geterror();
    if (message.empty()) message = global;
    return one_line(std::move(message));
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// OIIO's colour-space names vary by format and version ("Linear", "linear", "lin_srgb",
// "scene_linear"); anything naming linearity counts.
bool names_linear(const std::string& color_space) {
    const std::string s = lower(color_space);
    return s.find("linear") != std::string::npos || s.rfind("lin_", 0) == 0;
}

std::string size_text(std::int64_t w, std::int64_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

bool is_integer(OIIO::TypeDesc t) {
    return t.basetype != OIIO::TypeDesc::HALF && t.basetype != OIIO::TypeDesc::FLOAT &&
           t.basetype != OIIO::TypeDesc::DOUBLE;
}

bool is_8bit(OIIO::TypeDesc t) {
    return t.basetype == OIIO::TypeDesc::UINT8 || t.basetype == OIIO::TypeDesc::INT8;
}

float* float_data(Image& image) { return reinterpret_cast<float*>(image.pixels.data()); }

}  // namespace

Expected<Image> oiio_load_image(const fs::path& file, const ImageLimits& limits,
                                std::optional<ColorEncoding> encoding) {
    const std::string name = file.string();
    auto fail = [&](std::string message) { return Diagnostic::error(std::move(message)); };

    OIIO::geterror();  // drop stale errors so the message below is about this file
    // OIIO premultiplies PNG/TGA/TIFF colour by alpha on reading unless asked not to; textures
    // and golden images are compared as stored, so keep straight alpha straight.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    // Only the reader the file's extension names (never OIIO's fall-back through every plugin)
    // and never FFmpeg's: a movie container can name other files (an ffconcat list opens
    // them), so a texture could show a file from outside the workspace.
    auto in = OIIO::ImageInput::create(name, false, &config);
    if (!in) return fail("corrupt or unsupported image: " + oiio_error<OIIO::ImageInput>(nullptr));
    if (std::string_view(in->format_name()).find("FFmpeg") != std::string_view::npos ||
        std::string_view(in->format_name()) == "ffmpeg")
        return fail("'" + file.extension().string() + "' is a movie format; a texture is a still image (PNG, JPEG, EXR, "
                    "HDR, TIFF, TGA …), and movie containers can name other files");
    OIIO::ImageSpec opened;
    if (!in->open(name, opened, config))
        return fail("corrupt or unsupported image: " + oiio_error<OIIO::ImageInput>(in.get()));
    OIIO::geterror();

    const OIIO::ImageSpec& spec = in->spec();
    // Limits come before any pixel is read: a hostile header must not make us allocate.
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return fail("corrupt or unsupported image: empty image (" +
                    size_text(spec.width, spec.height) + ", " +
                    std::to_string(spec.nchannels) + " channels)");
    if (spec.width > limits.max_dimension || spec.height > limits.max_dimension)
        return fail("image is " + size_text(spec.width, spec.height) +
                    ", larger than the limit of " + std::to_string(limits.max_dimension) +
                    " pixels per side");
    const std::uint64_t pixel_count =
        static_cast<std::uint64_t>(spec.width) * static_cast<std::uint64_t>(spec.height);
    if (pixel_count > limits.max_pixels)
        return fail("image is " + size_text(spec.width, spec.height) + " (" +
                    std::to_string(pixel_count) + " pixels), more than the limit of " +
                    std::to_string(limits.max_pixels) + " pixels");
    if (spec.depth > 1) return fail("unsupported image: volume images are not supported");
    if (spec.deep) return fail("unsupported image: deep images are not supported");

    // OpenImageIO 2.4 hands a DDS cube map over as one image of the six faces stacked
    // vertically (width N, height 6N, tiles of N × N), the faces present named in
    // dds:CubeMapSides in DDS's order, which is GL's.
    const bool cube = spec.get_string_attribute("textureformat") == "CubeFace Environment";
    if (cube) {
        const std::string sides = spec.get_string_attribute("dds:CubeMapSides");
        if (sides != "+x -x +y -y +z -z") {
            std::string missing;
            for (const char* face : {"+x", "-x", "+y", "-y", "+z", "-z"})
                if (sides.find(face) == std::string::npos) missing += std::string(missing.empty() ? "" : ", ") + face;
            return fail("the cube map has faces '" + sides + "' but no " + (missing.empty() ? "faces in GL's order" : missing) +
                        "; a cube map needs all six");
        }
        if (spec.height != 6 * spec.width)
            return fail("the cube map's faces are stored as " + size_text(spec.width, spec.height) +
                        "; expected six square faces stacked (N x 6N)");
    }
    const std::string color_space = spec.get_string_attribute("oiio:ColorSpace");
    const int channels = std::min(spec.nchannels, 4);  // extra channels (AOVs, masks) dropped
    const bool u8 = is_8bit(spec.format);
    const bool linear = encoding ? *encoding == ColorEncoding::linear : names_linear(color_space);
    Image image = make_image(spec.width, spec.height, channels, u8 ? PixelType::u8 : PixelType::f32,
                             u8 && linear ? ColorEncoding::linear : ColorEncoding::srgb);

    // OIIO normalises integer data to [0, 1] when asked for float.
    const OIIO::TypeDesc read_type = u8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
    const bool ok = in->read_image(0, 0, 0, channels, read_type, image.pixels.data());
    // A truncated PNG makes read_image fail (libpng also prints to stderr); a reader that only
    // records an error without failing must not hand back half-filled pixels either.
    if (!ok || in->has_error() || OIIO::has_error())
        return fail("corrupt or unsupported image: " + oiio_error(in.get()));
    if (!in->close()) return fail("corrupt or unsupported image: " + oiio_error(in.get()));
    image.cube_strip = cube;

    // 16-bit (and other wide integer) files hold sRGB-encoded colour like 8-bit ones, unless
    // the file says otherwise; float data (EXR, HDR) is linear already.
    if (!u8 && is_integer(spec.format) && !linear) {
        float* p = float_data(image);
        const std::size_t n = image.pixels.size() / sizeof(float);
        const int alpha = spec.alpha_channel;  // coverage, not colour: never decoded
        for (std::size_t i = 0; i < n; ++i)
            if (static_cast<int>(i % channels) != alpha) p[i] = srgb_to_linear(p[i]);
    }
    return image;
}

namespace {

// The pixel buffer and spec OIIO is given for one output format.
struct Encoded {
    OIIO::ImageSpec spec;
    OIIO::TypeDesc data_type;
    std::vector<std::uint8_t> bytes;  // empty: write the image's own pixels
};

bool is_alpha_channel(int c, int channels) {
    return (channels == 2 || channels == 4) && c == channels - 1;
}

Encoded encode_exr(const Image& image, bool half) {
    Encoded e{OIIO::ImageSpec(image.width, image.height, image.channels,
                              half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT),
              OIIO::TypeDesc::FLOAT, {}};
    e.spec.attribute("compression", "zip");
    // OIIO's EXR writer stamps the current time into "capDate" unless DateTime is given; an
    // empty one keeps the file reproducible.
    e.spec.attribute("DateTime", "");
    if (image.type == PixelType::u8) {
        const std::size_t n = image.pixels.size();
        e.bytes.resize(n * sizeof(float));
        float* dst = reinterpret_cast<float*>(e.bytes.data());
        for (std::size_t i = 0; i < n; ++i) {
            const float v = image.pixels[i] / 255.0f;
            const int c = static_cast<int>(i % image.channels);
            dst[i] = image.encoding == ColorEncoding::srgb && !is_alpha_channel(c, image.channels)
                         ? srgb_to_linear(v)
                         : v;
        }
    }
    return e;
}

}  // namespace

Status oiio_save_exr(const Image& image, const fs::path& file, bool half) {
    const Encoded encoded = encode_exr(image, half);
    const void* data = encoded.bytes.empty() ? static_cast<const void*>(image.pixels.data())
                                             : static_cast<const void*>(encoded.bytes.data());
    const std::string name = file.string();
    OIIO::geterror();
    auto out = OIIO::ImageOutput::create(name);
    if (!out) return Diagnostic::error("cannot write image: " + oiio_error<OIIO::ImageOutput>(nullptr));
    bool ok = out->open(name, encoded.spec) && out->write_image(encoded.data_type, data);
    ok = out->close() && ok;  // close even after a failed write so the file handle is released
    if (!ok || out->has_error()) return Diagnostic::error("cannot write image: " + oiio_error(out.get()));
    return ok_status();
}

}  // namespace tamarin::detail
