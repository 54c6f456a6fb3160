// FrameWriter: frames encoded on a pool, renamed into place in submission order, with bounded
// memory, the same bytes as save_image, and the first error reported.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "image/frame_writer.h"
#include "image/image.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const Image> noise(int size, int channels, unsigned seed) {
    Image image = make_image(size, size, channels, PixelType::u8, ColorEncoding::srgb);
    std::mt19937 rng(seed);
    for (auto& b : image.pixels) b = static_cast<std::uint8_t>(rng() & 0xFF);
    return std::make_shared<const Image>(std::move(image));
}

std::string bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path frame(const fs::path& dir, int i) {
    return dir / ("frame_" + std::to_string(1000 + i) + ".png");
}

TEST(FrameWriter, WritesEveryFrameInOrderWithTheBytesOfSaveImage) {
    testing::TempFolder dir;
    std::mutex mutex;
    std::vector<fs::path> written;
    FrameWriterOptions options;
    options.threads = 4;  // more encoders than frames in flight on this machine's cores
    options.on_written = [&](const fs::path& file) {
        std::lock_guard lock(mutex);
        written.push_back(file);
    };
    std::vector<std::shared_ptr<const Image>> images;
    {
        FrameWriter writer(options);
        for (int i = 0; i < 24; ++i) {
            // Sizes differ so that encodes finish out of order; channel counts 3 and 4 (RGB, RGBA).
            images.push_back(noise(i % 2 ? 96 : 8, 3 + i % 2, static_cast<unsigned>(i)));
            ASSERT_TRUE(writer.submit(images.back(), frame(dir.path() / "a", i)).ok());
        }
        ASSERT_TRUE(writer.finish().ok());
    }
    ASSERT_EQ(written.size(), 24u);
    for (int i = 0; i < 24; ++i) {
        EXPECT_EQ(written[i], frame(dir.path() / "a", i)) << "written out of order";
        ASSERT_TRUE(save_image(*images[i], dir.path() / "ref.png").ok());
        EXPECT_EQ(bytes_of(frame(dir.path() / "a", i)), bytes_of(dir.path() / "ref.png")) << i;
    }
    for (const auto& entry : fs::directory_iterator(dir.path() / "a"))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

// The queue is bounded: submit() blocks while it is full, so at most threads + queue_depth
// frames (plus the one being submitted) are held, however many the caller renders.
TEST(FrameWriter, HoldsABoundedNumberOfFrames) {
    testing::TempFolder dir;
    FrameWriterOptions options;
    options.threads = 1;
    options.queue_depth = 2;
    options.save.png_compression = 9;  // slow encodes, so an unbounded queue would fill up
    FrameWriter writer(options);
    std::vector<std::weak_ptr<const Image>> submitted;
    std::size_t most_alive = 0;
    for (int i = 0; i < 16; ++i) {
        auto image = noise(256, 3, static_cast<unsigned>(i));
        submitted.push_back(image);
        ASSERT_TRUE(writer.submit(std::move(image), frame(dir.path(), i)).ok());
        std::size_t alive = 0;
        for (const auto& w : submitted) alive += w.expired() ? 0 : 1;
        most_alive = std::max(most_alive, alive);
    }
    ASSERT_TRUE(writer.finish().ok());
    EXPECT_LE(most_alive, 1u + 2u + 1u);  // encoding, queued, and the last submitted
    for (int i = 0; i < 16; ++i) EXPECT_TRUE(fs::exists(frame(dir.path(), i))) << i;
}

// A static scene submits one image for every frame: encoded once, the same bytes in each file.
TEST(FrameWriter, OneImageForManyFramesGivesIdenticalFiles) {
    testing::TempFolder dir;
    FrameWriter writer;
    const auto image = noise(64, 3, 5);
    for (int i = 0; i < 6; ++i) ASSERT_TRUE(writer.submit(image, frame(dir.path(), i)).ok());
    ASSERT_TRUE(writer.finish().ok());
    const std::string first = bytes_of(frame(dir.path(), 0));
    ASSERT_FALSE(first.empty());
    for (int i = 1; i < 6; ++i) EXPECT_EQ(bytes_of(frame(dir.path(), i)), first) << i;
}

TEST(FrameWriter, HigherCompressionGivesSmallerFilesOfTheSamePixels) {
    testing::TempFolder dir;
    Image gradient = generate_gradient(128);
    const auto image = std::make_shared<const Image>(gradient);
    for (int level : {0, 1, 9}) {
        FrameWriterOptions options;
        options.save.png_compression = level;
        FrameWriter writer(options);
        ASSERT_TRUE(writer.submit(image, dir.path() / ("l" + std::to_string(level) + ".png")).ok());
        ASSERT_TRUE(writer.finish().ok());
        const auto loaded = load_image(dir.path() / ("l" + std::to_string(level) + ".png"));
        ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.error());
        EXPECT_EQ(loaded->pixels, gradient.pixels) << level;
    }
    const auto size = [&](int level) { return fs::file_size(dir.path() / ("l" + std::to_string(level) + ".png")); };
    EXPECT_GT(size(0), size(1));
    EXPECT_GT(size(1), size(9));
}

// A frame that cannot be written is reported, naming its file, and nothing after it is written.
TEST(FrameWriter, TheFirstErrorStopsTheFramesAfterIt) {
    testing::TempFolder dir;
    dir.write("blocked", "a file where a folder should be");
    FrameWriterOptions options;
    options.threads = 1;
    options.queue_depth = 1;
    FrameWriter writer(options);
    const auto image = noise(16, 3, 1);
    ASSERT_TRUE(writer.submit(image, dir.path() / "ok/frame_0.png").ok());
    ASSERT_TRUE(writer.submit(image, dir.path() / "blocked/frame_1.png").ok());
    Status status = ok_status();
    for (int i = 2; i < 40 && status.ok(); ++i) status = writer.submit(noise(16, 3, 2), dir.path() / "ok" / ("frame_" + std::to_string(i) + ".png"));
    const Status finished = writer.finish();
    ASSERT_FALSE(finished.ok());
    EXPECT_EQ(finished.error().file, (dir.path() / "blocked/frame_1.png").string());
    EXPECT_EQ(finished.error().message.rfind("cannot write image: ", 0), 0u) << finished.error().message;
    EXPECT_TRUE(fs::exists(dir.path() / "ok/frame_0.png"));
    // Frames submitted after the failing one may have been encoded, but none was renamed into place.
    for (int i = 2; i < 40; ++i)
        EXPECT_FALSE(fs::exists(dir.path() / "ok" / ("frame_" + std::to_string(i) + ".png"))) << i;
    for (const auto& entry : fs::directory_iterator(dir.path() / "ok"))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace tamarin
