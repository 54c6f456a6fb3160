// The documentation that a user runs or trusts as written: the README's "Your first effect"
// lines, run one by one as a user would paste them, and docs/manifest.md, which must be what
// `tamarin help manifest --markdown` prints from the reader's rows today.
#include <gtest/gtest.h>

#include "image/image.h"
#include "run_tamarin.h"

namespace tamarin::testing {
namespace {

using ReadmeFirstEffect = ScratchFolder;

// The shell lines of the block between `<!-- first-effect` and `<!-- /first-effect -->`.
std::vector<std::string> first_effect_lines() {
    const std::string readme = read_bytes(k_source_dir / "README.md");
    const std::size_t begin = readme.find("<!-- first-effect");
    const std::size_t end = readme.find("<!-- /first-effect -->");
    if (begin == std::string::npos || end == std::string::npos) return {};
    std::vector<std::string> lines;
    std::size_t at = readme.find('\n', begin) + 1;
    while (at < end) {
        const std::size_t next = readme.find('\n', at);
        std::string line = readme.substr(at, next - at);
        at = next + 1;
        if (line.rfind("```", 0) == 0 || line.empty()) continue;
        if (const std::size_t comment = line.find("  #"); comment != std::string::npos) line.resize(comment);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        lines.push_back(line);
    }
    return lines;
}

// The frame's colour at the sphere's right side, where it is lit and has no highlight.
std::array<int, 3> lit_colour(const fs::path& frame) {
    auto image = load_image(frame);
    EXPECT_TRUE(image.ok()) << (image.ok() ? "" : format_diagnostic(image.error()));
    if (!image) return {};
    const std::size_t at = (static_cast<std::size_t>(image->height / 2) * image->width + image->width * 2 / 3) *
                           image->channels;
    return {image->pixels[at], image->pixels[at + 1], image->pixels[at + 2]};
}

TEST_F(ReadmeFirstEffect, TheLinesRunAsWrittenAndTheEditShows) {
    const auto lines = first_effect_lines();
    ASSERT_EQ(lines.size(), 4u) << "the README's first-effect block changed: update this test with it";
    std::vector<std::array<int, 3>> frames;
    for (const std::string& line : lines) {
        SCOPED_TRACE(line);
        std::string command = line;
        if (command.rfind("build/tamarin ", 0) == 0) command = TAMARIN_EXECUTABLE + command.substr(13);
        const std::string shell = "cd " + quoted(m_dir) + " && " + command + " 2>&1";
        FILE* pipe = ::popen(shell.c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        std::string output;
        std::array<char, 4096> buffer{};
        while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
        const int status = ::pclose(pipe);
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
        EXPECT_EQ(output.find("warning"), std::string::npos) << output;
        if (line.find(" replay ") != std::string::npos) frames.push_back(lit_colour(m_dir / "out/hello/effect/frame_0000.png"));
    }
    ASSERT_EQ(frames.size(), 2u);
    // First the orange of u_color, then the blue the edit wrote.
    EXPECT_GT(frames[0][0], frames[0][2] + 60);
    EXPECT_GT(frames[1][2], frames[1][0] + 60);
}

TEST(ManifestReference, DocsManifestIsWhatTheRowsPrintToday) {
    const RunResult r = run_tamarin("help manifest --markdown");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_bytes(k_source_dir / "docs/manifest.md"), r.output)
        << "docs/manifest.md is out of date: build/tamarin help manifest --markdown > docs/manifest.md";
}

}  // namespace
}  // namespace tamarin::testing
