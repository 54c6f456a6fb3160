// The PNG encoder writes the container itself around a libdeflate stream, or its own (fast):
// what it writes must be a PNG that the two readers Tamarin's users meet (libpng, behind most
// tools, and OpenImageIO) decode to exactly the pixels it was given, with every filter, at every
// level and with the fast encoder (its section at the end).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <libdeflate.h>
#include <png.h>

#include <cmath>
#include <cstring>
#include <vector>
#include <fstream>
#include <random>
#include <set>
#include <string>

#include "image/fast_deflate.h"
#include "image/png_codec.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

// Noise in the left half and smooth ramps in the right, then sparse spikes on black, then a flat
// band: content on which the adaptive choice uses every filter (checked below), so that each is
// decoded back.
Image mixed_image(int width, int height, int channels, unsigned seed) {
    Image image = make_image(width, height, channels, PixelType::u8, ColorEncoding::srgb);
    std::mt19937 rng(seed);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) {
                const std::size_t i = (static_cast<std::size_t>(y) * width + x) * channels + c;
                const int value = y >= height * 3 / 4 ? 200
                                  : y >= height / 2 ? (rng() % 16 == 0 ? 100 : 0)
                                  : x < width / 2 ? static_cast<int>(rng() & 0xFF)
                                                  : (x * 7 + y * 3 + c * 40) & 0xFF;
                image.pixels[i] = static_cast<std::uint8_t>(value);
            }
    return image;
}

std::uint32_t be32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// The filter byte of every row, read from the inflated IDAT data.
std::set<int> filters_used(const std::vector<std::uint8_t>& png, const Image& image) {
    std::vector<std::uint8_t> idat;
    for (std::size_t p = 8; p + 12 <= png.size();) {
        const std::uint32_t length = be32(&png[p]);
        if (std::memcmp(&png[p + 4], "IDAT", 4) == 0) idat.insert(idat.end(), &png[p + 8], &png[p + 8] + length);
        p += 12 + length;
    }
    const std::size_t stride = static_cast<std::size_t>(image.width) * image.channels + 1;
    std::vector<std::uint8_t> raw(stride * image.height);
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    const auto result = libdeflate_zlib_decompress(d, idat.data(), idat.size(), raw.data(), raw.size(), nullptr);
    libdeflate_free_decompressor(d);
    EXPECT_EQ(result, LIBDEFLATE_SUCCESS);
    std::set<int> used;
    for (int y = 0; y < image.height; ++y) used.insert(raw[stride * y]);
    return used;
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

std::vector<std::uint8_t> decode_with_oiio(const fs::path& file, int channels, std::string& color_space) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // PNG alpha is straight; keep it so
    auto in = OIIO::ImageInput::open(file.string(), &config);
    if (!in) {
        ADD_FAILURE() << "OpenImageIO: " << OIIO::geterror();
        return {};
    }
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.nchannels, channels);
    EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
    color_space = spec.get_string_attribute("oiio:ColorSpace");
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data()));
    return pixels;
}

TEST(PngEncoder, LibpngAndOpenImageIoDecodeExactlyThePixelsAtEveryLevel) {
    testing::TempFolder dir;
    for (int channels : {1, 2, 3, 4}) {
        const Image image = mixed_image(37, 29, channels, 7u * static_cast<unsigned>(channels));
        for (int level = 0; level <= 9; ++level) {
            SCOPED_TRACE("channels " + std::to_string(channels) + ", level " + std::to_string(level));
            const auto png = detail::encode_png(image, level);
            ASSERT_TRUE(png.ok()) << format_diagnostic(png.error());
            EXPECT_EQ(decode_with_libpng(*png, channels), image.pixels);
            const fs::path file = dir.path() / ("c" + std::to_string(channels) + "_l" + std::to_string(level) + ".png");
            std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png->data()),
                                                        static_cast<std::streamsize>(png->size()));
            std::string color_space;
            EXPECT_EQ(decode_with_oiio(file, channels, color_space), image.pixels);
            EXPECT_EQ(color_space, "sRGB");
            const std::set<int> used = filters_used(*png, image);
            if (level == 0) {
                EXPECT_EQ(used, std::set<int>{0});
            } else if (level == 1) {
                EXPECT_EQ(used, std::set<int>{1});
            } else {
                EXPECT_GE(used.size(), 3u) << "the adaptive choice should mix filters here";
            }
        }
    }
}

TEST(PngEncoder, EveryFilterOfTheAdaptiveChoiceDecodesBack) {
    // Over all channel counts and levels above, the adaptive choice must have used each of the
    // five filters at least once, or a broken one could go unnoticed.
    std::set<int> used;
    for (int channels : {1, 2, 3, 4})
        for (int level = 2; level <= 9; ++level) {
            const Image image = mixed_image(37, 29, channels, 7u * static_cast<unsigned>(channels));
            const auto png = detail::encode_png(image, level);
            ASSERT_TRUE(png.ok());
            for (int f : filters_used(*png, image)) used.insert(f);
        }
    EXPECT_EQ(used, (std::set<int>{0, 1, 2, 3, 4}));
}

TEST(PngEncoder, FloatImageIsWrittenAsEightBitSrgbThatLibpngReads) {
    Image image = make_image(3, 1, 4, PixelType::f32, ColorEncoding::linear);
    const float values[] = {0.0f, 0.5f, 1.0f, 0.25f, 2.0f, -1.0f, 0.0031308f, 1.0f, 0.5f, 0.5f, 0.5f, 0.0f};
    std::memcpy(image.pixels.data(), values, sizeof values);
    const auto png = detail::encode_png(image, 1);
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(decode_with_libpng(*png, 4),
              (std::vector<std::uint8_t>{0, 188, 255, 64, 255, 0, 10, 255, 188, 188, 188, 0}));
}

TEST(PngEncoder, CompressionLevelsKeepTheirMeaning) {
    // 0 stores (at least the raw rows), 1 compresses, 9 is no larger than 1.
    Image image = make_image(128, 128, 3, PixelType::u8, ColorEncoding::srgb);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = static_cast<std::uint8_t>(std::lround(127.5 + 127.5 * std::sin(static_cast<double>(i) * 0.001)));
    const std::size_t raw = image.pixels.size() + static_cast<std::size_t>(image.height);
    const auto stored = detail::encode_png(image, 0), fastest = detail::encode_png(image, 1),
               smallest = detail::encode_png(image, 9);
    ASSERT_TRUE(stored.ok() && fastest.ok() && smallest.ok());
    EXPECT_GE(stored->size(), raw);
    EXPECT_LT(fastest->size(), raw / 2);
    EXPECT_LE(smallest->size(), fastest->size());
    EXPECT_FALSE(detail::encode_png(image, 10).ok());
    EXPECT_FALSE(detail::encode_png(image, -2).ok());  // -1 is k_png_fast
}

// The chunk types in file order, and the data of one of them.
std::vector<std::string> chunk_types(const std::vector<std::uint8_t>& png) {
    std::vector<std::string> types;
    for (std::size_t p = 8; p + 12 <= png.size(); p += 12 + be32(&png[p]))
        types.emplace_back(reinterpret_cast<const char*>(&png[p + 4]), 4);
    return types;
}

std::uint32_t gamma_of(const std::vector<std::uint8_t>& png) {
    for (std::size_t p = 8; p + 12 <= png.size(); p += 12 + be32(&png[p]))
        if (std::memcmp(&png[p + 4], "gAMA", 4) == 0) return be32(&png[p + 8]);
    return 0;
}

TEST(PngEncoder, SrgbImageSaysSrgbAndLinearImageSaysGammaOne) {
    const Image srgb = mixed_image(9, 9, 3, 1u);
    Image linear = srgb;
    linear.encoding = ColorEncoding::linear;
    const auto srgb_png = detail::encode_png(srgb, 1), linear_png = detail::encode_png(linear, 1);
    ASSERT_TRUE(srgb_png.ok() && linear_png.ok());
    EXPECT_EQ(chunk_types(*srgb_png), (std::vector<std::string>{"IHDR", "gAMA", "sRGB", "cHRM", "IDAT", "IEND"}));
    EXPECT_EQ(gamma_of(*srgb_png), 45455u);
    EXPECT_EQ(chunk_types(*linear_png), (std::vector<std::string>{"IHDR", "gAMA", "IDAT", "IEND"}));
    EXPECT_EQ(gamma_of(*linear_png), 100000u);
}


// [SECTION] The fast encoder (png_compression "fast", replay's default) writes its own DEFLATE
// stream: every stream must inflate to its input exactly (zlib's rules, checked by libdeflate),
// and every PNG must decode to exactly the image's pixels in libpng and OpenImageIO, on images
// chosen to reach its edges: 1x1, one row, one column, constant, noise (stored blocks), alpha,
// and runs that end at, before and after the longest match.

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
    testing::TempFolder dir;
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
                const fs::path file = dir.path() / "fast.png";
                std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png->data()),
                                                            static_cast<std::streamsize>(png->size()));
                std::string color_space;
                EXPECT_EQ(decode_with_oiio(file, channels, color_space), image.pixels);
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
