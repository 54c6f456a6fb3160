// One fragment shader and no workspace: `tamarin replay shader.frag` draws a Shadertoy shader
// (mainImage, no main) with Shadertoy's inputs, and a plain `void main()` shader with the
// uniforms it declares by the documented names. Pixels are checked against values computed
// from the inputs: the frame is legacy colour (the byte written is round(255 · value), as in
// the browser's canvas), so every check allows ±1 for the rounding of x.5 values.
#include "run_tamarin.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "image/image.h"

namespace tamarin::testing {
namespace {

class ShaderFile : public ScratchFolder {
protected:
    RunResult replay(const std::string& file, const std::string& extra) {
        return run_tamarin("replay " + quoted(m_dir / file) + " --out " + quoted(m_dir / "out") + " " + extra);
    }
    Image frame(const std::string& technique, int index) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", index);
        auto image = load_image(m_dir / "out" / technique / name);
        EXPECT_TRUE(image.ok()) << (image.ok() ? "" : format_diagnostic(image.error()));
        return image.ok() ? std::move(*image) : Image{};
    }
    // The channel c of the pixel at (x, y) counted from the bottom left, as gl_FragCoord is.
    static int at(const Image& image, int x, int y, int c) {
        const int row = image.height - 1 - y;
        return image.pixels[(static_cast<std::size_t>(row) * image.width + x) * image.channels + c];
    }
    static int byte(double value) { return static_cast<int>(std::lround(value * 255.0)); }
    // Replays `file` with `extra` flags and returns frame `index` of its one technique.
    Image replayed(const std::string& file, const std::string& extra, int index) {
        const auto r = replay(file, extra);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        return frame(fs::path(file).stem().string(), index);
    }
    static void expect_rgb(const Image& image, int x, int y, double r, double g, double b) {
        ASSERT_FALSE(image.empty());
        EXPECT_NEAR(at(image, x, y, 0), byte(r), 1) << x << "," << y;
        EXPECT_NEAR(at(image, x, y, 1), byte(g), 1) << x << "," << y;
        EXPECT_NEAR(at(image, x, y, 2), byte(b), 1) << x << "," << y;
    }
};

// fragCoord / iResolution.xy at pixel centres, and iResolution.z (Shadertoy's pixel aspect, 1).
TEST_F(ShaderFile, AShadertoyShaderDrawsItsGradientOfFragCoordOverIResolution) {
    write("gradient.frag",
          "// A Shadertoy shader: mainImage and no main.\n"
          "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
          "    vec2 uv = fragCoord / iResolution.xy;\n"
          "    fragColor = vec4(uv, iResolution.z * 0.5, 0.0);\n"
          "}\n");
    const Image image = replayed("gradient.frag", "--size 64x32", 0);
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 32);
    for (const auto& [x, y] : {std::pair{0, 0}, {63, 0}, {0, 31}, {17, 9}, {40, 25}})
        expect_rgb(image, x, y, (x + 0.5) / 64.0, (y + 0.5) / 32.0, 0.5);
}

// iTime, iFrame and iTimeDelta at frame 3 of a replay at 8 frames per second: frame N is at N / 8 s.
TEST_F(ShaderFile, ShadertoysTimeInputsFollowTheReplaysFrames) {
    write("clock.frag",
          "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
          "    fragColor = vec4(iTime, float(iFrame) / 10.0, iTimeDelta * 4.0, 1.0);\n"
          "}\n");
    const auto r = replay("clock.frag", "--size 8x8 --frames 4 --fps 8");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (int f = 1; f < 4; ++f) {
        SCOPED_TRACE("frame " + std::to_string(f));
        expect_rgb(frame("clock", f), 4, 4, f / 8.0, f / 10.0, 0.5);
    }
}

// The inputs without a pointer or media: iMouse and iChannelResolution are zero, iSampleRate
// 44100, iFrameRate 1 / iTimeDelta, iDate counts from 2000-01-01 00:00 (month 0, day 1).
TEST_F(ShaderFile, ShadertoysOtherInputsHaveTheirDefinedValues) {
    write("inputs.frag",
          "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
          "    bool date = iDate == vec4(2000.0, 0.0, 1.0, iTime);\n"
          "    bool idle = iMouse == vec4(0.0) && iChannelResolution[3] == vec3(0.0) && iChannelTime[1] == 0.0;\n"
          "    fragColor = vec4(iFrameRate / 100.0, iSampleRate / 88200.0, date && idle ? 1.0 : 0.0, 1.0);\n"
          "}\n");
    expect_rgb(replayed("inputs.frag", "--size 8x8 --frames 2 --fps 50", 1), 2, 2, 0.5, 0.5, 1.0);
}

// A plain fragment shader gets the uniforms it declares by the documented names, both families.
TEST_F(ShaderFile, APlainMainShaderIsDrawnWithTheUniformsItNames) {
    write("plain.frag",
          "#version 330 core\n"
          "uniform vec2 u_resolution;\n"
          "uniform float iTime;\n"
          "out vec4 colour;\n"
          "void main() {\n"
          "    colour = vec4(gl_FragCoord.xy / u_resolution, iTime, 1.0);\n"
          "}\n");
    expect_rgb(replayed("plain.frag", "--size 16x16 --frames 3 --fps 4", 2), 3, 12, 3.5 / 16.0, 12.5 / 16.0, 0.5);
}

// The driver's error names the user's file and line, never the wrapper's. `float f = 1;` is
// legal desktop GLSL but not GLSL ES 3.00: the shader is compiled as Shadertoy compiles it.
TEST_F(ShaderFile, AnErrorInAShadertoyShaderNamesItsOwnFileAndLine) {
    write("broken.frag",
          "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
          "    fragColor = vec4(1.0);\n"
          "    float f = 1;\n"
          "}\n");
    const auto r = replay("broken.frag", "--size 8x8");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("broken.frag:3:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("wrapper"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "out")) << "partial output left behind";
}

TEST_F(ShaderFile, AFileWithNeitherMainNorMainImageIsRefusedAtItsFirstLine) {
    write("nothing.frag", "// mainImage( is only a comment here\nvec4 colour() { return vec4(1.0); }\n");
    const auto r = replay("nothing.frag", "--size 8x8");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("nothing.frag:1:1: error: expected a fragment shader"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tamarin::testing

namespace tamarin::testing {
namespace {

// `tamarin import shader.frag` writes the workspace the file stands for: replaying the folder
// gives the same bytes as replaying the file, for a Shadertoy shader and a plain one.
class ImportShaderFile : public ScratchFolder {};

TEST_F(ImportShaderFile, TheWrittenWorkspaceReplaysToTheSameBytesAsTheFile) {
    write("toy.frag",
          "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
          "    fragColor = vec4(fragCoord / iResolution.xy, fract(iTime), 1.0);\n"
          "}\n");
    write("plain.frag",
          "#version 330 core\nuniform vec2 u_resolution;\nuniform float u_time;\nout vec4 c;\n"
          "void main() { c = vec4(gl_FragCoord.xy / u_resolution, fract(u_time), 1.0); }\n");
    for (const std::string name : {"toy", "plain"}) {
        const auto imported = run_tamarin("import " + quoted(m_dir / (name + ".frag")) + " --out " + quoted(m_dir / name));
        ASSERT_EQ(imported.exit_code, 0) << imported.output;
        ASSERT_TRUE(fs::exists(m_dir / name / "workspace.toml")) << imported.output;
        const auto from_file = run_tamarin("replay " + quoted(m_dir / (name + ".frag")) + " --out " +
                                           quoted(m_dir / "a") + " --size 16x8 --frames 3");
        ASSERT_EQ(from_file.exit_code, 0) << from_file.output;
        const auto from_folder = run_tamarin("replay " + quoted(m_dir / name) + " --out " + quoted(m_dir / "b") +
                                             " --size 16x8 --frames 3");
        ASSERT_EQ(from_folder.exit_code, 0) << from_folder.output << read_bytes(m_dir / name / "workspace.toml");
        const fs::path frame = fs::path(name) / "frame_0002.png";
        ASSERT_TRUE(fs::exists(m_dir / "a" / frame)) << from_file.output;
        EXPECT_EQ(read_bytes(m_dir / "a" / frame), read_bytes(m_dir / "b" / frame)) << name;
        // The folder's technique has the file's name, and is drawn from the folder's own files.
        EXPECT_TRUE(fs::exists(m_dir / name / (name + ".frag")));
        fs::remove_all(m_dir / "a");
        fs::remove_all(m_dir / "b");
    }
    // An existing folder is not written over without --replace.
    const auto again = run_tamarin("import " + quoted(m_dir / "toy.frag") + " --out " + quoted(m_dir / "toy"));
    EXPECT_EQ(again.exit_code, 2) << again.output;
    EXPECT_NE(again.output.find("--replace"), std::string::npos) << again.output;
}

}  // namespace
}  // namespace tamarin::testing
