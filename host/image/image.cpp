// Image basics that need no OpenImageIO: allocation, row flipping and the sRGB transfer functions.
#include "image/image.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tamarin {

Image make_image(int width, int height, int channels, PixelType type, ColorEncoding encoding) {
    Image image;
    // Negative sizes would wrap around in byte_size(); treat them as empty instead.
    image.width = std::max(width, 0);
    image.height = std::max(height, 0);
    image.channels = std::clamp(channels, 0, 4);
    image.type = type;
    image.encoding = type == PixelType::f32 ? ColorEncoding::linear : encoding;
    image.pixels.assign(image.byte_size(), 0);
    return image;
}

void flip_rows(Image& image) { flip_rows_of_slices(image, image.height); }

void flip_rows_of_slices(Image& image, int rows) {
    const std::size_t row = image.bytes_per_pixel() * static_cast<std::size_t>(image.width);
    if (row == 0 || rows < 2 || image.pixels.size() < row * image.height) return;
    for (int first = 0; first + rows <= image.height; first += rows) {
        std::uint8_t* top = image.pixels.data() + row * static_cast<std::size_t>(first);
        std::uint8_t* bottom = top + row * static_cast<std::size_t>(rows - 1);
        for (; top < bottom; top += row, bottom -= row) std::swap_ranges(top, top + row, bottom);
    }
}

float srgb_to_linear(float encoded) { return srgb_decode_as(encoded); }

float linear_to_srgb(float linear) { return srgb_encode_as(linear); }

}  // namespace tamarin
