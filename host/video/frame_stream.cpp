#include "video/frame_stream.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>
#include <system_error>

namespace tamarin {

namespace {

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace

Image to_srgb8(const Image& image, int channels) {
    Image out = make_image(image.width, image.height, channels, PixelType::u8, ColorEncoding::srgb);
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    const int in_channels = image.channels;
    const bool f32 = image.type == PixelType::f32;
    const auto* floats = reinterpret_cast<const float*>(image.pixels.data());
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int c = 0; c < channels; ++c) {
            // Grey (1 or 2 channels) spreads over R, G, B; alpha is channel 1 of grey+alpha.
            int source = c;
            if (in_channels <= 2) source = c < 3 ? 0 : 1;
            const bool is_alpha = c == 3;
            std::uint8_t v = 255;
            if (!is_alpha || in_channels == 4 || in_channels == 2) {
                const std::size_t i = p * in_channels + source;
                if (f32) {
                    const float value = floats[i];
                    v = to_byte(255.0 * (is_alpha ? std::clamp(value, 0.0f, 1.0f) : linear_to_srgb(value)));
                } else {
                    v = image.pixels[i];
                }
            }
            out.pixels[p * channels + c] = v;
        }
    }
    return out;
}

void rgb_to_ycbcr(const std::uint8_t rgb[3], std::uint8_t ycbcr[3]) {
    const double r = rgb[0] / 255.0, g = rgb[1] / 255.0, b = rgb[2] / 255.0;
    ycbcr[0] = to_byte(16.0 + 65.481 * r + 128.553 * g + 24.966 * b);
    ycbcr[1] = to_byte(128.0 - 37.797 * r - 74.203 * g + 112.0 * b);
    ycbcr[2] = to_byte(128.0 + 112.0 * r - 93.786 * g - 18.214 * b);
}

void ycbcr_to_rgb(const std::uint8_t ycbcr[3], std::uint8_t rgb[3]) {
    const double y = (ycbcr[0] - 16.0) * 255.0 / 219.0;
    const double cb = (ycbcr[1] - 128.0) * 255.0 / 224.0;
    const double cr = (ycbcr[2] - 128.0) * 255.0 / 224.0;
    // The inverse of the matrix above (Kr = 0.299, Kb = 0.114).
    rgb[0] = to_byte(y + 1.402 * cr);
    rgb[1] = to_byte(y - 0.344136 * cb - 0.714136 * cr);
    rgb[2] = to_byte(y + 1.772 * cb);
}

std::vector<std::uint8_t> stream_header(StreamFormat format, int width, int height, FrameRate rate) {
    if (format != StreamFormat::y4m) return {};
    const std::string header = "YUV4MPEG2 W" + std::to_string(width) + " H" + std::to_string(height) + " F" +
                               std::to_string(rate.numerator) + ":" + std::to_string(rate.denominator) +
                               " Ip A1:1 C444\n";
    return {header.begin(), header.end()};
}

Expected<std::vector<std::uint8_t>> stream_frame(StreamFormat format, const Image& image, int png_compression) {
    if (format == StreamFormat::png) return png_file_bytes(image, SaveOptions{png_compression, false});
    const Image rgba = image.type == PixelType::u8 && image.channels == 4 ? Image{} : to_srgb8(image, 4);
    const Image& pixels = rgba.empty() ? image : rgba;
    if (format == StreamFormat::raw) return pixels.pixels;

    static constexpr char k_frame[] = "FRAME\n";
    const std::size_t plane = static_cast<std::size_t>(pixels.width) * pixels.height;
    std::vector<std::uint8_t> bytes(sizeof k_frame - 1 + 3 * plane);
    std::memcpy(bytes.data(), k_frame, sizeof k_frame - 1);
    std::uint8_t* y = bytes.data() + sizeof k_frame - 1;
    for (std::size_t p = 0; p < plane; ++p) {
        std::uint8_t ycbcr[3];
        rgb_to_ycbcr(&pixels.pixels[p * 4], ycbcr);
        y[p] = ycbcr[0];
        y[plane + p] = ycbcr[1];
        y[2 * plane + p] = ycbcr[2];
    }
    return bytes;
}

Expected<int> take_stdout_for_stream() {
    if (::isatty(STDOUT_FILENO))
        return Diagnostic::error("--out -: stdout is a terminal; pipe the frames to a program (| ffmpeg -i - out.mp4) "
                                 "or redirect them to a file (> frames.y4m)");
    const int stream = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
    if (stream < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0)
        return Diagnostic::error(std::string("--out -: cannot take stdout for the stream: ") + std::strerror(errno));
    return stream;
}

Status write_all(int fd, const std::vector<std::uint8_t>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int why = n < 0 ? errno : EIO;
            return Diagnostic::error("stdout", 0, 0,
                                     why == EPIPE ? std::string("the reader closed the stream")
                                                  : std::string("cannot write the stream: ") + std::strerror(why));
        }
        done += static_cast<std::size_t>(n);
    }
    return ok_status();
}

}  // namespace tamarin
