// The replay floor (label bench): what `tamarin replay` of one basic_texture technique must do at
// the least, written as a plain program on raw EGL and GL. The same workspace is read (scene,
// camera, size, frames), the same mesh and checker texture are built, the same shaders drawn into
// an sRGB framebuffer, read back with glReadPixels, and each frame is encoded on this one thread
// and written to a temporary file renamed into place. No plugin, no reflection, no reload
// engine, no threads: whatever Tamarin spends above this is its own overhead.
//
// Built twice: `replay_floor` encodes with Tamarin's exact PNG encoder and level (image/png_codec:
// the same bytes as Tamarin, libdeflate inside); `replay_floor_oiio` encodes through OpenImageIO at zlib level 6, as
// Tamarin did before issue 17 ("today's floor" in that table).
//
// With --timings FILE, it writes there the seconds spent in each step, summed over the frames:
// "draw read encode write" (wall time; the draw is timed to glFinish, which the read-back would
// otherwise wait for).
//
//   replay_floor WORKSPACE --out DIR [--frames N] [--png-compression fast|N] [--timings FILE]
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "image/image.h"
#include "manifest/load_workspace.h"
#include "scene/frame_matrices.h"
#include "scene/mesh.h"
#include "workspace/workspace.h"

#ifdef TAMARIN_FLOOR_OIIO
#include <OpenImageIO/imageio.h>
#else
#include "image/atomic_write.h"
#include "image/png_codec.h"
#endif

namespace fs = std::filesystem;
using namespace tamarin;

namespace {

[[noreturn]] void die(const std::string& message) {
    std::fprintf(stderr, "replay_floor: error: %s\n", message.c_str());
    std::exit(2);
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) die("cannot read " + file.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void make_context() {
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) die("no EGL surfaceless display");
    if (!eglBindAPI(EGL_OPENGL_API)) die("eglBindAPI");
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1) die("no EGL config");
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION_KHR, 4, EGL_CONTEXT_MINOR_VERSION_KHR, 5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                                         EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
    if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        die("cannot create an OpenGL 4.5 core context");
}

GLuint compile(GLenum stage, const std::string& source) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) die("shader does not compile");
    return shader;
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point& start) {  // and restarts the clock
    const Clock::time_point now = Clock::now();
    const double s = std::chrono::duration<double>(now - start).count();
    start = now;
    return s;
}

// Encodes (the time added to `encode`) and writes (to `write`).
void write_png(const Image& image, const fs::path& file, int level, double& encode, double& write) {
    Clock::time_point start = Clock::now();
#ifdef TAMARIN_FLOOR_OIIO
    (void)level;
    const fs::path temp = file.parent_path() / ("." + file.filename().string() + ".tmp.png");
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 6);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("oiio:ColorSpace", "sRGB");
    auto out = OIIO::ImageOutput::create(temp.string());
    if (!out || !out->open(temp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) ||
        !out->close())
        die("cannot write " + temp.string());
    encode += seconds_since(start);  // OpenImageIO encodes and writes in one
#else
    const fs::path temp = detail::temporary_path(file, ".png");
    auto bytes = detail::encode_png(image, level);
    if (!bytes) die(bytes.error().message);
    encode += seconds_since(start);
    if (!detail::write_bytes(temp, *bytes)) die("cannot write " + temp.string());
#endif
    std::error_code ec;
    fs::rename(temp, file, ec);
    if (ec) die("cannot rename " + temp.string());
    write += seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
    fs::path workspace_dir, out, timings;
    int frames = -1;
    std::optional<int> level;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help") {
            std::printf("replay_floor WORKSPACE --out DIR [--frames N] [--png-compression fast|N] [--timings FILE]\n");
            return 0;
        }
        if (a == "--out" && i + 1 < argc) out = argv[++i];
        else if (a == "--timings" && i + 1 < argc) timings = argv[++i];
        else if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
        else if (a == "--png-compression" && i + 1 < argc) {
            const std::string v = argv[++i];
            level = v == "fast" ? k_png_fast : std::atoi(v.c_str());
        }
        else workspace_dir = a;
    }
    if (workspace_dir.empty() || out.empty()) die("usage: replay_floor WORKSPACE --out DIR [--frames N]");
    auto workspace = load_workspace(workspace_dir);
    if (!workspace) die(format_diagnostic(workspace.error()));
    if (workspace->techniques.size() != 1 || workspace->techniques[0].plugin != "basic_texture")
        die("the floor draws exactly one basic_texture technique");
    if (frames < 0) frames = workspace->replay.frames;
    if (!level) level = workspace->replay.png_compression;
    const int width = workspace->replay.width, height = workspace->replay.height;

    make_context();
    const fs::path shaders = fs::path(TAMARIN_SOURCE_DIR) / "shaders/basic_texture";
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, read_text(shaders / "basic_texture.vert")));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, read_text(shaders / "basic_texture.frag")));
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) die("program does not link");

    // The mesh: positions and texture coordinates, interleaved as the scene builds them.
    const Mesh mesh = build_mesh(workspace->scene.mesh);
    GLuint vao = 0, vbo = 0, ibo = 0;
    glCreateVertexArrays(1, &vao);
    glCreateBuffers(1, &vbo);
    glCreateBuffers(1, &ibo);
    glNamedBufferStorage(vbo, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(), 0);
    glNamedBufferStorage(ibo, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(), 0);
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, ibo);
    const GLint position = glGetAttribLocation(program, "a_position");
    const GLint texcoord = glGetAttribLocation(program, "a_texcoord");
    glEnableVertexArrayAttrib(vao, static_cast<GLuint>(position));
    glVertexArrayAttribFormat(vao, static_cast<GLuint>(position), 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
    glVertexArrayAttribBinding(vao, static_cast<GLuint>(position), 0);
    glEnableVertexArrayAttrib(vao, static_cast<GLuint>(texcoord));
    glVertexArrayAttribFormat(vao, static_cast<GLuint>(texcoord), 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, texcoord));
    glVertexArrayAttribBinding(vao, static_cast<GLuint>(texcoord), 0);

    // The workspace's checker, sRGB with mipmaps, trilinear and repeating (the plugin's defaults).
    Image checker = generate_checker(256, 8);
    flip_rows(checker);  // GL's first row is the bottom one, as the host uploads it
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    GLsizei levels = 1;
    for (int s = checker.width; s > 1; s /= 2) ++levels;
    glTextureStorage2D(texture, levels, GL_SRGB8_ALPHA8, checker.width, checker.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, checker.width, checker.height, GL_RGBA, GL_UNSIGNED_BYTE, checker.pixels.data());
    glGenerateTextureMipmap(texture);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_REPEAT);

    GLuint framebuffer = 0, colour = 0, depth = 0;
    glCreateFramebuffers(1, &framebuffer);
    glCreateRenderbuffers(1, &colour);
    glCreateRenderbuffers(1, &depth);
    glNamedRenderbufferStorage(colour, GL_SRGB8_ALPHA8, width, height);
    glNamedRenderbufferStorage(depth, GL_DEPTH_COMPONENT32F, width, height);
    glNamedFramebufferRenderbuffer(framebuffer, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glNamedFramebufferRenderbuffer(framebuffer, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);

    glUseProgram(program);
    glUniform2f(glGetUniformLocation(program, "u_texcoord_scale"), 1.0f, 1.0f);
    glUniform2f(glGetUniformLocation(program, "u_texcoord_offset"), 0.0f, 0.0f);
    glUniform1i(glGetUniformLocation(program, "tex"), 0);
    const GLint mvp = glGetUniformLocation(program, "u_model_view_projection");
    glBindTextureUnit(0, texture);
    glBindVertexArray(vao);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    const glm::dvec4 c = workspace->scene.clear_color;
    glClearColor(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), static_cast<float>(c.a));
    glClearDepth(1.0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    const fs::path dir = out / "basic_texture";
    fs::create_directories(dir);
    const double step = workspace->replay.time_step;
    double draw = 0, read = 0, encode = 0, write = 0;
    for (int f = 0; f < frames; ++f) {
        Clock::time_point start = Clock::now();
        const FrameMatrices m = compute_frame_matrices(workspace->scene, f * step, width, height);
        const glm::mat4 matrix(m.model_view_projection);
        glUniformMatrix4fv(mvp, 1, GL_FALSE, glm::value_ptr(matrix));
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
        if (!timings.empty()) glFinish();  // else the read-back's wait holds the draw
        draw += seconds_since(start);
        Image image = make_image(width, height, 3, PixelType::u8, ColorEncoding::srgb);
        glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, image.pixels.data());
        flip_rows(image);
        read += seconds_since(start);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", f);
        write_png(image, dir / name, *level, encode, write);
    }
    if (!timings.empty()) std::ofstream(timings) << draw << ' ' << read << ' ' << encode << ' ' << write << '\n';
    return 0;
}
