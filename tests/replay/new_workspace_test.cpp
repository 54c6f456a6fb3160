// `tamarin new NAME` then `tamarin replay NAME`: the first ten minutes of a user without a
// plugin. Each template must draw its lit, orange sphere at once, with no warning printed, and
// `new` must never touch a folder that exists.
#include <gtest/gtest.h>

#include "image/image.h"
#include "run_tamarin.h"

namespace tamarin::testing {
namespace {

using NewWorkspace = ScratchFolder;

struct Rgb {
    int r, g, b;
};

Rgb pixel(const Image& image, int x, int y) {
    const std::size_t at = (static_cast<std::size_t>(y) * image.width + x) * image.channels;
    return {image.pixels[at], image.pixels[at + 1], image.pixels[at + 2]};
}

void expect_lit_sphere(const fs::path& frame) {
    auto image = load_image(frame);
    ASSERT_TRUE(image.ok()) << format_diagnostic(image.error());
    ASSERT_EQ(image->type, PixelType::u8);
    const int w = image->width, h = image->height;
    // Outside the sphere: the dark clear colour.
    const Rgb corner = pixel(*image, 2, 2);
    EXPECT_LT(corner.r, 80);
    EXPECT_LT(corner.g, 80);
    EXPECT_LT(corner.b, 80);
    // The light is the scene's, up and to the right (not a headlight): the sphere's right side
    // is bright and orange (u_color (1, 0.35, 0.1) reached the shader) and brighter than its
    // left, the bottom left darker still.
    const Rgb right = pixel(*image, w / 2 + w / 6, h / 2), left = pixel(*image, w / 2 - w / 6, h / 2);
    EXPECT_GT(right.r, 150);
    EXPECT_GT(right.r, right.g + 30);
    EXPECT_GT(right.g, right.b + 10);
    EXPECT_GT(right.r, left.r + 10);
    const Rgb away = pixel(*image, w / 2 - w / 6, h / 2 + h / 6);
    EXPECT_LT(away.r + 40, right.r);
}

TEST_F(NewWorkspace, EachTemplateReplaysToALitSphereWithNoWarning) {
    for (const std::string glsl : {"450", "110"}) {
        SCOPED_TRACE("--glsl " + glsl);
        const fs::path dir = m_dir / ("first_" + glsl);
        RunResult r = run_tamarin("new " + quoted(dir) + " --glsl " + glsl);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        for (const char* file : {"workspace.toml", "effect.vert", "effect.frag", "README.md"})
            EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
        EXPECT_NE(read_bytes(dir / "workspace.toml").find("tamarin help manifest"), std::string::npos);
        r = run_tamarin("replay " + quoted(dir) + " --out " + quoted(m_dir / ("out_" + glsl)));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
        expect_lit_sphere(m_dir / ("out_" + glsl) / "effect/frame_0000.png");
    }
}

TEST_F(NewWorkspace, AnExistingFolderOrFileIsNeverTouched) {
    fs::create_directories(m_dir / "taken");
    write("taken/mine.txt", "the user's");
    RunResult r = run_tamarin("new " + quoted(m_dir / "taken"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("it exists; nothing was written"), std::string::npos) << r.output;
    EXPECT_EQ(read_bytes(m_dir / "taken/mine.txt"), "the user's");
    EXPECT_FALSE(fs::exists(m_dir / "taken/workspace.toml"));
    write("file", "x");
    r = run_tamarin("new " + quoted(m_dir / "file"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(read_bytes(m_dir / "file"), "x");
    r = run_tamarin("new " + quoted(m_dir / "other") + " --glsl 300");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("--glsl is 450"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "other"));
    // Nothing half-made is left beside them.
    for (const auto& entry : fs::directory_iterator(m_dir))
        EXPECT_NE(entry.path().filename().string().rfind(".", 0), 0u) << entry.path();
}

}  // namespace
}  // namespace tamarin::testing
