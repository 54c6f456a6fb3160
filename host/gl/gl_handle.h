// Move-only RAII for GL object names. A handle is empty (name 0) without a context, deletes
// its name when destroyed, and release() hands the raw name out at the GL edge. No naked
// glGen*/glDelete* outside host/gl/.
#pragma once

#include <atomic>
#include <utility>

#include <epoxy/gl.h>

namespace tamarin::gl {

// The highest GL name a handle has held, so a census (object_census.h) knows how far to look.
inline std::atomic<GLuint> g_highest_name{0};
inline void note_name(GLuint name) {
    GLuint seen = g_highest_name.load(std::memory_order_relaxed);
    while (name > seen && !g_highest_name.compare_exchange_weak(seen, name, std::memory_order_relaxed)) {}
}

template <class Traits>
class Handle {
public:
    Handle() = default;
    static Handle create() { return Handle(Traits::create()); }
    static Handle wrap(GLuint name) { return Handle(name); }

    Handle(Handle&& other) noexcept : m_name(std::exchange(other.m_name, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            m_name = std::exchange(other.m_name, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    GLuint name() const { return m_name; }
    explicit operator bool() const { return m_name != 0; }
    GLuint release() { return std::exchange(m_name, 0); }
    void reset() {
        if (m_name != 0) Traits::destroy(m_name);
        m_name = 0;
    }

private:
    explicit Handle(GLuint name) : m_name(name) { note_name(name); }
    GLuint m_name = 0;
};

struct BufferTraits {
    static GLuint create() { GLuint n = 0; glCreateBuffers(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteBuffers(1, &n); }
};
struct VertexArrayTraits {
    static GLuint create() { GLuint n = 0; glCreateVertexArrays(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); }
};
struct FramebufferTraits {
    static GLuint create() { GLuint n = 0; glCreateFramebuffers(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); }
};
struct RenderbufferTraits {
    static GLuint create() { GLuint n = 0; glCreateRenderbuffers(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteRenderbuffers(1, &n); }
};
struct ProgramTraits {
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint n) { glDeleteProgram(n); }
};
struct ShaderTraits {  // created with a stage, so only wrap() is used
    static GLuint create() { return 0; }
    static void destroy(GLuint n) { glDeleteShader(n); }
};
struct QueryTraits {
    static GLuint create() { GLuint n = 0; glGenQueries(1, &n); return n; }
    static void destroy(GLuint n) { glDeleteQueries(1, &n); }
};

using Buffer = Handle<BufferTraits>;
using VertexArray = Handle<VertexArrayTraits>;
using Framebuffer = Handle<FramebufferTraits>;
using Renderbuffer = Handle<RenderbufferTraits>;
using Program = Handle<ProgramTraits>;
using Shader = Handle<ShaderTraits>;
using Query = Handle<QueryTraits>;

// Textures are created for a target (2D, cube map), so they carry a creator taking it.
class Texture {
public:
    Texture() = default;
    static Texture create(GLenum target) {
        GLuint n = 0;
        glCreateTextures(target, 1, &n);
        return Texture(n, target);
    }
    // A view of `layers` layers of an immutable texture from `min_layer` (a cube map's face is
    // a layer), every level, in the texture's own format; empty when GL refuses. The view
    // shares the texture's storage, so it stays valid while the texture is deleted under it.
    static Texture view_of(GLuint original, GLenum target, GLuint min_layer, GLuint layers) {
        GLint format = 0, levels = 0;
        glGetTextureLevelParameteriv(original, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
        glGetTextureParameteriv(original, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
        if (levels <= 0) return {};
        GLuint n = 0;
        glGenTextures(1, &n);  // glTextureView wants a name that was never bound
        glTextureView(n, target, original, static_cast<GLenum>(format), 0, static_cast<GLuint>(levels), min_layer, layers);
        if (glIsTexture(n) == GL_FALSE) {
            while (glGetError() != GL_NO_ERROR) {}  // the refusal is the empty view, not a frame's error
            glDeleteTextures(1, &n);
            return {};
        }
        return Texture(n, target);
    }
    Texture(Texture&& o) noexcept
        : m_name(std::exchange(o.m_name, 0)), m_target(o.m_target) {}
    Texture& operator=(Texture&& o) noexcept {
        if (this != &o) {
            reset();
            m_name = std::exchange(o.m_name, 0);
            m_target = o.m_target;
        }
        return *this;
    }
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
    ~Texture() { reset(); }

    GLuint name() const { return m_name; }
    GLenum target() const { return m_target; }
    explicit operator bool() const { return m_name != 0; }
    GLuint release() { return std::exchange(m_name, 0); }
    void reset() {
        if (m_name != 0) glDeleteTextures(1, &m_name);
        m_name = 0;
    }

private:
    Texture(GLuint name, GLenum target) : m_name(name), m_target(target) { note_name(name); }
    GLuint m_name = 0;
    GLenum m_target = GL_TEXTURE_2D;
};

}  // namespace tamarin::gl
