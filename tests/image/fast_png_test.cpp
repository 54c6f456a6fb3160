// The fast PNG encoder (png_compression "fast", replay's default) writes its own DEFLATE stream:
// every stream must inflate to its input exactly (zlib's rules, checked by libdeflate), and every
// PNG must decode to exactly the image's pixels in libpng and OpenImageIO, on images chosen to
// reach its edges: 1x1, one row, one column, constant, noise (stored blocks), alpha, and runs
// that end at, before and after the longest match.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <libdeflate.h>
#include <png.h>

#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "image/fast_deflate.h"
#include "image/png_codec.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

std::vector<std::uint8_t> compress(const std::vector<std::uint8_t>& data) {
    std::vector<std::uint8_t> out(detail::fast_zlib_bound(data.size()));
    out.resize(detail::fast_zlib_compress(data.data(), data.size(), out.data()));
    return out;
}

// libdeflate's zlib decoder checks the header, every block and the Adler-32.
std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& stream, std::size_t size) {
    std::vector<std::uint8_t> out(size + 1);
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    std::size_t actual = 0;
    const auto result = libdeflate_zlib_decompress(d, stream.data(), stream.size(), out.data(), out.size(), &actual);
    libdeflate_free_decompressor(d);
    EXPECT_EQ(result, LIBDEFLATE_SUCCESS);
    out.resize(actual);
    return out;
}

// Bytes with runs of every length around the encoder's limits (1..4, 257..259, 516, long) of
// assorted values, between noise.
std::vector<std::uint8_t> runs_and_noise(unsigned seed, std::size_t size) {
    std::mt19937 rng(seed);
    std::vector<std::uint8_t> data;
    const std::size_t lengths[] = {1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 255, 257, 258, 259, 260, 261, 516, 517, 5000};
    while (data.size() < size) {
        const auto value = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() : 0);
        const std::size_t run = lengths[rng() % std::size(lengths)];
        data.insert(data.end(), run, value);
        for (std::size_t k = rng() % 12; k > 0; --k) data.push_back(static_cast<std::uint8_t>(rng()));
    }
    data.resize(size);
    return data;
}

TEST(FastDeflate, EveryStreamInflatesToItsInput) {
    std::vector<std::vector<std::uint8_t>> inputs = {{}, {0}, {7}, {0, 0}, {1, 1, 1}, {1, 1, 1, 1, 1}};
    inputs.emplace_back(1u << 20, 0);            // one long run: matches of 258 and the rest
    inputs.emplace_back(258 * 3 + 2, 200);       // a remainder of one or two after the matches
    inputs.emplace_back(100000, 9);
    for (unsigned seed = 1; seed <= 40; ++seed) inputs.push_back(runs_and_noise(seed, 1 + seed * 997));
    inputs.push_back(runs_and_noise(99, 300000));  // past the sampled table's small-input limit
    std::vector<std::uint8_t> noise(200000);
    std::mt19937 rng(5);
    for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
    inputs.push_back(noise);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        SCOPED_TRACE("input " + std::to_string(i) + ", " + std::to_string(inputs[i].size()) + " bytes");
        const auto stream = compress(inputs[i]);
        EXPECT_LE(stream.size(), detail::fast_zlib_bound(inputs[i].size()));
        EXPECT_EQ(inflate(stream, inputs[i].size()), inputs[i]);
    }
}

TEST(FastDeflate, RunsCompressAndNoiseIsStoredNotExpanded) {
    const std::vector<std::uint8_t> flat(1u << 20, 0);
    EXPECT_LT(compress(flat).size(), flat.size() / 100) << "runs should become matches";
    std::vector<std::uint8_t> noise(1u << 20);
    std::mt19937 rng(11);
    for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
    // Stored: the data, 5 bytes a 64 KiB block, the zlib header and checksum.
    EXPECT_LE(compress(noise).size(), noise.size() + 5 * (noise.size() / 65535 + 1) + 6);
}

TEST(FastDeflate, SameInputSameBytes) {
    const auto data = runs_and_noise(3, 50000);
    EXPECT_EQ(compress(data), compress(data));
}

std::vector<std::uint8_t> decode_with_libpng(const std::vector<std::uint8_t>& png, int channels) {
    png_image decoded{};
    decoded.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&decoded, png.data(), png.size())) {
        ADD_FAILURE() << "libpng: " << decoded.message;
        return {};
    }
    static const png_uint_32 formats[] = {0, PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB, PNG_FORMAT_RGBA};
    EXPECT_EQ(PNG_IMAGE_SAMPLE_CHANNELS(decoded.format), static_cast<png_uint_32>(channels));
    decoded.format = formats[channels];
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(decoded));
    if (!png_image_finish_read(&decoded, nullptr, pixels.data(), 0, nullptr)) {
        ADD_FAILURE() << "libpng: " << decoded.message;
        return {};
    }
    return pixels;
}

std::vector<std::uint8_t> decode_with_oiio(const std::vector<std::uint8_t>& png, int channels) {
    testing::TempFolder dir;
    const std::string file = (dir.path() / "frame.png").string();
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png.data()),
                                                static_cast<std::streamsize>(png.size()));
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // PNG alpha is straight; keep it so
    auto in = OIIO::ImageInput::open(file, &config);
    if (!in) {
        ADD_FAILURE() << "OpenImageIO: " << OIIO::geterror();
        return {};
    }
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.nchannels, channels);
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data()));
    return pixels;
}

enum class Content { constant, noise, gradient, shapes };

Image make(int width, int height, int channels, Content content, unsigned seed) {
    Image image = make_image(width, height, channels, PixelType::u8, ColorEncoding::srgb);
    std::mt19937 rng(seed);
    const int cx = static_cast<int>(rng() % static_cast<unsigned>(width)), r = 1 + width / 3;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) {
                const std::size_t i = (static_cast<std::size_t>(y) * width + x) * channels + c;
                int v = 0;
                switch (content) {
                    case Content::constant: v = 17 * (c + 1); break;
                    case Content::noise: v = static_cast<int>(rng() & 0xFF); break;
                    case Content::gradient: v = (x + 2 * y + 50 * c) & 0xFF; break;
                    case Content::shapes:  // a disc of texture on flat ground, as a rendered frame
                        v = (x - cx) * (x - cx) + (y - height / 2) * (y - height / 2) < r * r
                                ? ((x / 8 + y / 8) % 2 ? 200 : 40) + (x + y) % 5 + c
                                : 10 + c;
                        break;
                }
                image.pixels[i] = static_cast<std::uint8_t>(v);
            }
    return image;
}

TEST(FastPng, LibpngAndOpenImageIoDecodeExactlyThePixels) {
    struct Size {
        int width, height;
    };
    const Size sizes[] = {{1, 1}, {2, 1}, {1, 2}, {3, 3}, {1000, 1}, {1, 700}, {513, 7}, {64, 64}, {300, 200}};
    unsigned seed = 1;
    for (const Size size : sizes)
        for (int channels : {1, 2, 3, 4})
            for (Content content : {Content::constant, Content::noise, Content::gradient, Content::shapes}) {
                const Image image = make(size.width, size.height, channels, content, ++seed);
                SCOPED_TRACE(std::to_string(size.width) + "x" + std::to_string(size.height) + ", " +
                             std::to_string(channels) + " channels, content " +
                             std::to_string(static_cast<int>(content)));
                const auto png = detail::encode_png(image, k_png_fast);
                ASSERT_TRUE(png.ok()) << format_diagnostic(png.error());
                EXPECT_EQ(decode_with_libpng(*png, channels), image.pixels);
                EXPECT_EQ(decode_with_oiio(*png, channels), image.pixels);
            }
}

TEST(FastPng, NoiseIsStoredNotGrown) {
    // Random pixels do not compress; the encoder then stores them (5 bytes a 64 KiB block) rather
    // than write Huffman codes longer than the bytes.
    const Image noise = make(256, 256, 4, Content::noise, 4);
    const auto stored = detail::encode_png(noise, k_png_fast);
    ASSERT_TRUE(stored.ok());
    const std::size_t raw = noise.pixels.size() + 256;  // and the filter bytes
    EXPECT_LT(stored->size(), raw + 5 * (raw / 65535 + 1) + 200);
}

}  // namespace
}  // namespace tamarin
