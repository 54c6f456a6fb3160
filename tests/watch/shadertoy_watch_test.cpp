// `tamarin watch shader.frag`: one Shadertoy shader and no workspace; a save reloads it, a
// broken save keeps the last image and names the file's own line, and a save that turns it
// into a plain `void main()` shader is followed too.
#include "watch_fixture.h"

namespace tamarin::testing {
namespace {

class WatchShaderFile : public WatchTest {
protected:
    void start_on(const std::string& file) {
        std::vector<std::string> args{"watch", (m_dir / file).string(), "--out", (m_dir / "out").string(),
                                      "--size", "16x16"};
        m_watch = std::make_unique<ChildProcess>(k_tamarin, args, m_dir / "watch.log");
        ASSERT_TRUE(m_watch->started());
        ASSERT_TRUE(m_watch->wait_for_output("tamarin: watching")) << m_watch->output();
    }
    // Same length whatever the colour: an in-place rewrite leaves no stale bytes.
    static std::string shadertoy(const std::string& rgb) {
        return "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n    fragColor = vec4(" + rgb +
               ", 1.0);\n}\n";
    }
};

TEST_F(WatchShaderFile, ASaveOfTheShaderReloadsIt) {
    write("toy.frag", shadertoy(k_red_rgb));
    ASSERT_NO_FATAL_FAILURE(start_on("toy.frag"));
    ASSERT_TRUE(shows("toy", k_red));

    write("toy.frag", shadertoy(k_green_rgb));
    EXPECT_TRUE(shows("toy", k_green));

    const std::string before = read_bytes(image("toy"));
    write("toy.frag", "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n    fragColor = nope;\n}\n");
    ASSERT_TRUE(said((m_dir / "toy.frag").string() + ":2:"));
    EXPECT_EQ(output().find("wrapper"), std::string::npos) << output();
    EXPECT_EQ(read_bytes(image("toy")), before) << "a broken save changed the image";

    // The same file, now a plain fragment shader.
    write("toy.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(" + k_blue_rgb + ", 1.0); }\n");
    EXPECT_TRUE(shows("toy", k_blue));
}

}  // namespace
}  // namespace tamarin::testing
