// Replay's PNG frames as users' tools read them: every frame of an animated replay written with
// the default (fast) encoder decodes, in libpng and in OpenImageIO, to exactly the pixels of the
// same replay written stored (level 0, the rows as they are), RGB and RGBA; and the default is
// the fast encoder (the frames are its bytes).
#include "run_tamarin.h"

#include <OpenImageIO/imageio.h>
#include <png.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "image/image.h"
#include "image/png_codec.h"

namespace tamarin::testing {
namespace {

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> decode_with_libpng(const fs::path& file, int channels) {
    png_image decoded{};
    decoded.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&decoded, file.c_str())) {
        ADD_FAILURE() << file << ": libpng: " << decoded.message;
        return {};
    }
    decoded.format = channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(decoded));
    if (!png_image_finish_read(&decoded, nullptr, pixels.data(), 0, nullptr)) {
        ADD_FAILURE() << file << ": libpng: " << decoded.message;
        return {};
    }
    return pixels;
}

std::vector<std::uint8_t> decode_with_oiio(const fs::path& file) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // PNG alpha is straight; keep it so
    auto in = OIIO::ImageInput::open(file.string(), &config);
    if (!in) {
        ADD_FAILURE() << file << ": OpenImageIO: " << OIIO::geterror();
        return {};
    }
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data()));
    return pixels;
}

class ReplayPng : public ScratchFolder {};

TEST_F(ReplayPng, EveryFastFrameDecodesToTheStoredFramesPixels) {
    constexpr int k_frames = 12;
    for (const bool alpha : {false, true}) {
        SCOPED_TRACE(alpha ? "RGBA" : "RGB");
        // A textured, lit, spinning sphere on a flat background, as the gallery's frames; an odd
        // width so that rows do not fall on 8-byte steps.
        write("ws/workspace.toml", std::string("[scene.mesh]\nkind = \"uv_sphere\"\n[scene.transform]\nspin = [0, 50, 0]\n"
                                               "[replay]\nsize = [97, 80]\nframes = ") +
                                       std::to_string(k_frames) + "\nalpha = " + (alpha ? "true" : "false") +
                                       "\n[[technique]]\nplugin = \"basic_texture\"\n"
                                       "[technique.textures]\ntex = { generate = \"checker\", size = 64, cells = 8 }\n");
        fs::remove_all(m_dir / "fast");
        fs::remove_all(m_dir / "stored");
        const auto fast = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "fast"));
        ASSERT_EQ(fast.exit_code, 0) << fast.output;
        const auto stored = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "stored") +
                                        " --png-compression 0");
        ASSERT_EQ(stored.exit_code, 0) << stored.output;
        const int channels = alpha ? 4 : 3;
        for (int f = 0; f < k_frames; ++f) {
            char name[32];
            std::snprintf(name, sizeof name, "basic_texture/frame_%04d.png", f);
            SCOPED_TRACE(name);
            const fs::path fast_file = m_dir / "fast" / name, stored_file = m_dir / "stored" / name;
            const std::vector<std::uint8_t> expected = decode_with_libpng(stored_file, channels);
            ASSERT_EQ(expected.size(), std::size_t{97} * 80 * channels);
            EXPECT_EQ(decode_with_libpng(fast_file, channels), expected);
            EXPECT_EQ(decode_with_oiio(fast_file), expected);
            // The default is the fast encoder: the frame is its bytes for these pixels.
            Image image = make_image(97, 80, channels, PixelType::u8, ColorEncoding::srgb);
            image.pixels = expected;
            const auto bytes = detail::encode_png(image, k_png_fast);
            ASSERT_TRUE(bytes.ok());
            EXPECT_EQ(read_bytes(fast_file), *bytes);
        }
    }
}

// Replay reads frame N back while frame N+1 draws (a ring of pixel-pack buffers, --read-ring):
// the files are byte for byte those of reading each frame before the next draws (0), for
// rings of every depth, and with --compare every frame matches goldens written the old way,
// in order (the frames differ, so a frame written under the wrong number would mismatch).
TEST_F(ReplayPng, PipelinedReadsWriteTheSynchronousReadsFiles) {
    constexpr int k_frames = 10;
    write("ws/workspace.toml", "[scene.mesh]\nkind = \"uv_sphere\"\n[scene.transform]\nspin = [0, 50, 0]\n"
                               "[replay]\nsize = [61, 40]\nframes = 10\n"
                               "[[technique]]\nplugin = \"basic_texture\"\n"
                               "[technique.textures]\ntex = { generate = \"checker\", size = 64, cells = 8 }\n");
    const auto sync = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "sync") +
                                  " --read-ring 0");
    ASSERT_EQ(sync.exit_code, 0) << sync.output;
    auto frame = [&](const std::string& run, int f) {
        char name[40];
        std::snprintf(name, sizeof name, "basic_texture/frame_%04d.png", f);
        return read_bytes(m_dir / run / name);
    };
    for (int f = 1; f < k_frames; ++f) ASSERT_NE(frame("sync", f), frame("sync", f - 1)) << "the frames must differ";
    for (const char* depth : {"1", "2", "3", "8"}) {
        const std::string run = std::string("ring") + depth;
        const auto ring = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / run) +
                                      " --read-ring " + depth);
        ASSERT_EQ(ring.exit_code, 0) << ring.output;
        for (int f = 0; f < k_frames; ++f) EXPECT_EQ(frame(run, f), frame("sync", f)) << "depth " << depth << " frame " << f;
    }
    const auto goldens = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "g") +
                                     " --read-ring 0 --update-goldens " + quoted(m_dir / "goldens"));
    ASSERT_EQ(goldens.exit_code, 0) << goldens.output;
    const auto compared = run_tamarin("replay " + quoted(m_dir / "ws") + " --out " + quoted(m_dir / "c") +
                                      " --compare " + quoted(m_dir / "goldens") + " --tolerance 0");
    EXPECT_EQ(compared.exit_code, 0) << compared.output;
    std::size_t matched = 0;
    for (std::size_t at = compared.output.find(": ok"); at != std::string::npos; at = compared.output.find(": ok", at + 1))
        ++matched;
    EXPECT_EQ(matched, static_cast<std::size_t>(k_frames)) << compared.output;
}

}  // namespace
}  // namespace tamarin::testing
