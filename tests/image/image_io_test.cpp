#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <sys/stat.h>

#include "image/image.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> list_dir(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
}

std::string read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::string& bytes) {
    std::ofstream out(file, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Writes a fixture in a format save_image does not produce (JPEG, HDR, 16-bit PNG).
void write_with_oiio(const fs::path& file, int width, int height, int channels,
                     OIIO::TypeDesc file_type, OIIO::TypeDesc data_type, const void* data) {
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, file_type);
    ASSERT_TRUE(out->open(file.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(data_type, data)) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

std::vector<float> floats(const Image& image) {
    std::vector<float> v(image.pixels.size() / sizeof(float));
    std::memcpy(v.data(), image.pixels.data(), image.pixels.size());
    return v;
}

Image float_image(int w, int h, int c, const std::vector<float>& values) {
    Image image = make_image(w, h, c, PixelType::f32, ColorEncoding::linear);
    EXPECT_EQ(values.size() * sizeof(float), image.pixels.size());
    std::memcpy(image.pixels.data(), values.data(), image.pixels.size());
    return image;
}

Image noise_image(int size, int channels, unsigned seed) {
    Image image = make_image(size, size, channels, PixelType::u8, ColorEncoding::srgb);
    std::mt19937 rng(seed);
    for (auto& b : image.pixels) b = static_cast<std::uint8_t>(rng() & 0xFF);
    return image;
}

TEST(ImageIo, PngRoundTripIsExact) {
    testing::TempFolder dir;
    for (int channels : {1, 2, 3, 4}) {
        const Image image = noise_image(17, channels, 42u + static_cast<unsigned>(channels));
        const fs::path file = dir.path() / ("noise" + std::to_string(channels) + ".png");
        ASSERT_TRUE(save_image(image, file).ok());
        const Expected<Image> loaded = load_image(file);
        ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
        EXPECT_EQ(loaded->width, 17);
        EXPECT_EQ(loaded->height, 17);
        EXPECT_EQ(loaded->channels, channels);
        EXPECT_EQ(loaded->type, PixelType::u8);
        EXPECT_EQ(loaded->encoding, ColorEncoding::srgb);
        EXPECT_EQ(loaded->pixels, image.pixels) << channels << " channels";
    }
}

TEST(ImageIo, PngKeepsLinearMarkOfU8Image) {
    testing::TempFolder dir;
    Image image = generate_gradient(8);
    image.encoding = ColorEncoding::linear;
    ASSERT_TRUE(save_image(image, dir.path() / "linear.png").ok());
    const Expected<Image> loaded = load_image(dir.path() / "linear.png");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    EXPECT_EQ(loaded->encoding, ColorEncoding::linear);
    EXPECT_EQ(loaded->pixels, image.pixels);
}

TEST(ImageIo, FloatImageIsEncodedToSrgbForPng) {
    testing::TempFolder dir;
    // Colour goes through the sRGB OETF and is clamped; alpha is stored linearly.
    const Image image =
        float_image(2, 1, 4, {0.0f, 0.5f, 1.0f, 0.5f, 2.0f, -1.0f, 0.0031308f, 1.0f});
    ASSERT_TRUE(save_image(image, dir.path() / "f.png").ok());
    const Expected<Image> loaded = load_image(dir.path() / "f.png");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    ASSERT_EQ(loaded->type, PixelType::u8);
    EXPECT_EQ(loaded->pixels, (std::vector<std::uint8_t>{0, 188, 255, 128, 255, 0, 10, 255}));
}

TEST(ImageIo, ExrRoundTripsThirtyTwoBitFloatsExactly) {
    testing::TempFolder dir;
    // Beyond half's range (65504 → Inf) and needing more than its 11-bit mantissa.
    const std::vector<float> values = {70000.5f, 1.0f + 1.0f / (1 << 20), 3.0e38f, 1.0e-30f, 0.1f, 123456.789f};
    const Image image = float_image(2, 1, 3, values);
    ASSERT_TRUE(save_image(image, dir.path() / "full.exr").ok());
    const Expected<Image> loaded = load_image(dir.path() / "full.exr");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    EXPECT_EQ(floats(*loaded), values);
}

TEST(ImageIo, ExrRoundTripWithinHalfPrecisionOnRequest) {
    testing::TempFolder dir;
    std::vector<float> values;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> dist(0.0f, 4.0f);
    for (int i = 0; i < 9 * 7 * 3; ++i) values.push_back(dist(rng));
    const Image image = float_image(9, 7, 3, values);
    ASSERT_TRUE(save_image(image, dir.path() / "hdr.exr", {.exr_half = true}).ok());
    const Expected<Image> loaded = load_image(dir.path() / "hdr.exr");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    EXPECT_EQ(loaded->type, PixelType::f32);
    EXPECT_EQ(loaded->encoding, ColorEncoding::linear);
    ASSERT_EQ(loaded->channels, 3);
    const std::vector<float> got = floats(*loaded);
    ASSERT_EQ(got.size(), values.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_NEAR(got[i], values[i], values[i] / 1024.0f + 1e-6f) << i;  // half: 11-bit mantissa
}

TEST(ImageIo, U8ImageIsDecodedFromSrgbForExr) {
    testing::TempFolder dir;
    Image image = make_image(1, 1, 4, PixelType::u8, ColorEncoding::srgb);
    image.pixels = {188, 0, 255, 128};
    ASSERT_TRUE(save_image(image, dir.path() / "u8.exr").ok());
    const Expected<Image> loaded = load_image(dir.path() / "u8.exr");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    const std::vector<float> got = floats(*loaded);
    ASSERT_EQ(got.size(), 4u);
    EXPECT_NEAR(got[0], srgb_to_linear(188.0f / 255.0f), 1e-3);
    EXPECT_EQ(got[1], 0.0f);
    EXPECT_EQ(got[2], 1.0f);
    EXPECT_NEAR(got[3], 128.0f / 255.0f, 1e-3);  // alpha is not decoded
}

TEST(ImageIo, JpegLoadsAsSrgbU8) {
    testing::TempFolder dir;
    const Image gradient = generate_gradient(32);
    Image rgb = make_image(32, 32, 3, PixelType::u8, ColorEncoding::srgb);
    for (std::size_t i = 0; i < 32 * 32; ++i)
        for (std::size_t c = 0; c < 3; ++c) rgb.pixels[i * 3 + c] = gradient.pixels[i * 4 + c];
    write_with_oiio(dir.path() / "g.jpg", 32, 32, 3, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8,
                    rgb.pixels.data());
    const Expected<Image> loaded = load_image(dir.path() / "g.jpg");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    EXPECT_EQ(loaded->type, PixelType::u8);
    EXPECT_EQ(loaded->encoding, ColorEncoding::srgb);
    ASSERT_EQ(loaded->channels, 3);
    const auto cmp = compare_images(*loaded, rgb, 0.1);
    ASSERT_TRUE(cmp.ok());
    EXPECT_LT(cmp->max_error, 0.1);  // lossy, but close
    EXPECT_EQ(cmp->failing_pixels, 0u);
}

TEST(ImageIo, HdrLoadsAsLinearFloat) {
    testing::TempFolder dir;
    const std::vector<float> values = {0.25f, 1.0f, 4.0f, 0.5f, 0.5f, 0.5f,
                                       8.0f, 0.125f, 2.0f, 0.0f, 0.0f, 0.0f};
    write_with_oiio(dir.path() / "sky.hdr", 2, 2, 3, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::FLOAT,
                    values.data());
    const Expected<Image> loaded = load_image(dir.path() / "sky.hdr");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    EXPECT_EQ(loaded->type, PixelType::f32);
    EXPECT_EQ(loaded->encoding, ColorEncoding::linear);
    ASSERT_EQ(loaded->channels, 3);
    const std::vector<float> got = floats(*loaded);
    ASSERT_EQ(got.size(), values.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_NEAR(got[i], values[i], 0.02f * 8.0f) << i;  // RGBE shares one exponent per pixel
    EXPECT_NEAR(got[2], 4.0f, 0.05f);
    EXPECT_NEAR(got[6], 8.0f, 0.1f);
}

TEST(ImageIo, SixteenBitPngLoadsAsLinearFloat) {
    testing::TempFolder dir;
    const std::vector<std::uint16_t> values = {0, 32768, 65535, 65535, 13107, 52428, 65535, 0};
    write_with_oiio(dir.path() / "deep.png", 2, 1, 4, OIIO::TypeDesc::UINT16, OIIO::TypeDesc::UINT16,
                    values.data());
    const Expected<Image> loaded = load_image(dir.path() / "deep.png");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    EXPECT_EQ(loaded->type, PixelType::f32);
    EXPECT_EQ(loaded->encoding, ColorEncoding::linear);
    ASSERT_EQ(loaded->channels, 4);
    const std::vector<float> got = floats(*loaded);
    ASSERT_EQ(got.size(), values.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        const float unit = values[i] / 65535.0f;
        const float expected = i % 4 == 3 ? unit : srgb_to_linear(unit);  // alpha stays linear
        EXPECT_NEAR(got[i], expected, 1e-5) << i;
    }
}

TEST(ImageIo, KeepsFirstFourOfMoreChannels) {
    testing::TempFolder dir;
    std::vector<float> values = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
    write_with_oiio(dir.path() / "aov.exr", 1, 1, 5, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::FLOAT,
                    values.data());
    const Expected<Image> loaded = load_image(dir.path() / "aov.exr");
    ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
    ASSERT_EQ(loaded->channels, 4);
    const std::vector<float> got = floats(*loaded);
    ASSERT_EQ(got.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(got[i], values[i], 1e-6) << i;
}

TEST(ImageIo, MissingFileIsAnError) {
    testing::TempFolder dir;
    const fs::path file = dir.path() / "nope.png";
    const Expected<Image> loaded = load_image(file);
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().file, file.string());
    EXPECT_EQ(loaded.error().line, 0);
    EXPECT_EQ(loaded.error().message, "cannot open image: no such file");
}

TEST(ImageIo, CorruptFileIsAnError) {
    testing::TempFolder dir;
    std::string junk(4096, '\0');
    std::mt19937 rng(3);
    for (char& c : junk) c = static_cast<char>(rng() & 0xFF);
    write_bytes(dir.path() / "junk.png", junk);
    const Expected<Image> loaded = load_image(dir.path() / "junk.png");
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().file, (dir.path() / "junk.png").string());
    EXPECT_EQ(loaded.error().message.rfind("corrupt or unsupported image: ", 0), 0u)
        << loaded.error().message;
}

// libjpeg decodes a cut-short file to the end, grey where the data is missing, and only warns:
// the texture would render as if whole. It is an error, as a truncated PNG is.
TEST(ImageIo, TruncatedJpegIsAnError) {
    testing::TempFolder dir;
    const fs::path file = dir.path() / "cut.jpg";
    const Image noise = noise_image(128, 3, 5);
    write_with_oiio(file, 128, 128, 3, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8, noise.pixels.data());
    ASSERT_TRUE(load_image(file).ok()) << "the whole file loads";
    const std::string bytes = read_bytes(file);
    ASSERT_GT(bytes.size(), 4000u);
    write_bytes(file, bytes.substr(0, bytes.size() / 2));
    const Expected<Image> loaded = load_image(file);
    ASSERT_FALSE(loaded.ok()) << "a JPEG cut in half loaded without a word";
    EXPECT_EQ(loaded.error().file, file.string());
    EXPECT_EQ(loaded.error().message.rfind("corrupt or unsupported image: ", 0), 0u) << loaded.error().message;
    EXPECT_NE(loaded.error().message.find("end of JPEG"), std::string::npos) << loaded.error().message;
}

TEST(ImageIo, TruncatedPngIsAnError) {
    testing::TempFolder dir;
    const fs::path file = dir.path() / "cut.png";
    ASSERT_TRUE(save_image(noise_image(128, 4, 9), file).ok());  // noise barely compresses
    const std::string bytes = read_bytes(file);
    ASSERT_GT(bytes.size(), 10000u);
    write_bytes(file, bytes.substr(0, bytes.size() / 2));
    const Expected<Image> loaded = load_image(file);
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().message.rfind("corrupt or unsupported image: ", 0), 0u)
        << loaded.error().message;
    EXPECT_EQ(loaded.error().message.find('\n'), std::string::npos);
}

long peak_rss_kb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// Found by fuzz_image: libpng allocated and cleared the 2 GB a tEXt chunk claimed before
// reading it, so a 300-byte texture cost 2 GB and 5 s before its error.
TEST(ImageIo, ChunkClaimingMoreBytesThanThePngHasIsRefusedBeforeAllocating) {
    testing::TempFolder dir;
    const fs::path file = dir.path() / "huge_text.png";
    ASSERT_TRUE(save_image(generate_checker(8, 2), file).ok());
    std::string bytes = read_bytes(file);
    const std::size_t after_ihdr = 8 + 12 + 13;
    ASSERT_EQ(bytes.substr(12, 4), "IHDR");
    const std::string claims_2_gb{"\x7a\x00\x00\x48tEXtExif:ImageHistory", 25};
    bytes.insert(after_ihdr, claims_2_gb);
    write_bytes(file, bytes);

    const long rss_before = peak_rss_kb();
    const Expected<Image> loaded = load_image(file);
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().file, file.string());
    EXPECT_EQ(loaded.error().message.rfind("corrupt or unsupported image: truncated file: chunk tEXt at byte 33 claims "
                                           "2046820424 bytes", 0), 0u)
        << loaded.error().message;
    EXPECT_LT(peak_rss_kb() - rss_before, 256 * 1024) << "kB of peak memory grown while refusing the file";
}

TEST(ImageIo, TruncatedExrIsAnError) {
    testing::TempFolder dir;
    const fs::path file = dir.path() / "cut.exr";
    Image image = make_image(64, 64, 4, PixelType::f32, ColorEncoding::linear);
    std::mt19937 rng(11);
    float* p = reinterpret_cast<float*>(image.pixels.data());
    for (std::size_t i = 0; i < image.pixels.size() / 4; ++i)
        p[i] = static_cast<float>(rng() % 1000) / 7.0f;
    ASSERT_TRUE(save_image(image, file).ok());
    const std::string bytes = read_bytes(file);
    write_bytes(file, bytes.substr(0, bytes.size() / 2));
    const Expected<Image> loaded = load_image(file);
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().message.rfind("corrupt or unsupported image: ", 0), 0u)
        << loaded.error().message;
}

TEST(ImageIo, OversizedImageIsRejected) {
    testing::TempFolder dir;
    const fs::path file = dir.path() / "wide.png";
    ASSERT_TRUE(save_image(make_image(100, 20, 3, PixelType::u8, ColorEncoding::srgb), file).ok());

    ImageLimits side;
    side.max_dimension = 64;
    const Expected<Image> wide = load_image(file, side);
    ASSERT_FALSE(wide.ok());
    EXPECT_EQ(wide.error().message, "image is 100x20, larger than the limit of 64 pixels per side");

    ImageLimits area;
    area.max_pixels = 1000;
    const Expected<Image> big = load_image(file, area);
    ASSERT_FALSE(big.ok());
    EXPECT_EQ(big.error().message,
              "image is 100x20 (2000 pixels), more than the limit of 1000 pixels");

    EXPECT_TRUE(load_image(file).ok());
}

TEST(ImageIo, SaveLeavesNoTemporaryFiles) {
    testing::TempFolder dir;
    ASSERT_TRUE(save_image(generate_checker(16, 4), dir.path() / "frame.png").ok());
    ASSERT_TRUE(save_image(generate_gradient(16), dir.path() / "frame.png").ok());  // replaces
    ASSERT_TRUE(save_image(generate_gradient(16), dir.path() / "frame.exr").ok());
    EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"frame.exr", "frame.png"}));
    const Expected<Image> loaded = load_image(dir.path() / "frame.png");
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->pixels, generate_gradient(16).pixels);
}

TEST(ImageIo, SaveCreatesParentDirectories) {
    testing::TempFolder dir;
    const fs::path file = dir.path() / "a/b/c/frame.png";
    ASSERT_TRUE(save_image(generate_checker(8, 2), file).ok());
    EXPECT_TRUE(fs::is_regular_file(file));
    EXPECT_EQ(list_dir(file.parent_path()), (std::vector<std::string>{"frame.png"}));
}

TEST(ImageIo, SaveFailsWhenParentIsAFile) {
    testing::TempFolder dir;
    write_bytes(dir.path() / "blocker", "x");
    const fs::path file = dir.path() / "blocker/frame.png";
    const Status status = save_image(generate_checker(8, 2), file);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().file, file.string());
    EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"blocker"}));
    EXPECT_EQ(read_bytes(dir.path() / "blocker"), "x");
}

TEST(ImageIo, SaveFailsWhenTargetIsADirectoryAndCleansUp) {
    testing::TempFolder dir;
    fs::create_directories(dir.path() / "frame.png/inside");
    const fs::path file = dir.path() / "frame.png";
    const Status status = save_image(generate_checker(8, 2), file);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().file, file.string());
    EXPECT_EQ(status.error().message.rfind("cannot write image: ", 0), 0u)
        << status.error().message;
    EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"frame.png"}));  // no temp file
}

TEST(ImageIo, UnsupportedExtensionIsAnError) {
    testing::TempFolder dir;
    const Status status = save_image(generate_checker(8, 2), dir.path() / "frame.bmp");
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().message, "unsupported output format '.bmp'; expected .png or .exr");
    EXPECT_TRUE(list_dir(dir.path()).empty());
}

TEST(ImageIo, InvalidImageIsNotWritten) {
    testing::TempFolder dir;
    Image image = generate_checker(8, 2);
    image.pixels.resize(10);
    EXPECT_FALSE(save_image(image, dir.path() / "bad.png").ok());
    EXPECT_FALSE(save_image(Image{}, dir.path() / "empty.png").ok());
    EXPECT_TRUE(list_dir(dir.path()).empty());
}

// Blocks until the wall clock's second changes, so a timestamp written into a file would differ.
void wait_for_next_second() {
    const std::time_t start = std::time(nullptr);
    while (std::time(nullptr) == start) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

TEST(ImageIo, SavingIsDeterministic) {
    testing::TempFolder dir;
    const Image image = generate_gradient(24);
    for (const std::string ext : {".png", ".exr"})
        ASSERT_TRUE(save_image(image, dir.path() / ("a" + ext)).ok());
    wait_for_next_second();
    for (const std::string ext : {".png", ".exr"}) {
        ASSERT_TRUE(save_image(image, dir.path() / ("b" + ext)).ok());
        const std::string a = read_bytes(dir.path() / ("a" + ext));
        ASSERT_FALSE(a.empty());
        EXPECT_EQ(a, read_bytes(dir.path() / ("b" + ext))) << ext;
        // Nothing that varies by machine or time: no tIME chunk, software or date tags.
        for (const char* tag : {"tIME", "DateTime", "Software", "OpenImageIO", "HostComputer"})
            EXPECT_EQ(a.find(tag), std::string::npos) << ext << " contains " << tag;
    }
}

// Textures are read under the shaders' rules when they are opened, whatever the manifest saw:
// a FIFO is refused without blocking, and a file outside the read roots (here through a
// symlink inside them) is never decoded.
TEST(ImageIo, OnlyARegularFileInsideTheReadRootsIsOpened) {
    testing::TempFolder inside, outside;
    ASSERT_TRUE(save_image(generate_checker(4, 2), outside.path() / "secret.png").ok());
    ASSERT_TRUE(save_image(generate_checker(4, 2), inside.path() / "wood.png").ok());
    std::filesystem::create_symlink(outside.path() / "secret.png", inside.path() / "linked.png");
    ImageLimits confined;
    confined.roots = {inside.path()};
    EXPECT_TRUE(load_image(inside.path() / "wood.png", confined).ok());
    auto linked = load_image(inside.path() / "linked.png", confined);
    ASSERT_FALSE(linked.ok());
    EXPECT_EQ(linked.error().file, (inside.path() / "linked.png").string());
    EXPECT_NE(linked.error().message.find("cannot open image"), std::string::npos) << linked.error().message;
    EXPECT_TRUE(load_image(inside.path() / "linked.png").ok());  // no roots: anywhere, as before

    const auto fifo = inside.path() / "fifo.png";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    auto blocked = load_image(fifo, confined);  // would block in the decoder's open()
    ASSERT_FALSE(blocked.ok());
    EXPECT_NE(blocked.error().message.find("FIFO"), std::string::npos) << blocked.error().message;
}

}  // namespace
}  // namespace tamarin
