// The conformance tests' second opinion: a plain GL program drawing the same thing in the same
// context, sharing nothing with the renderer under test. An RGBA8 framebuffer with
// GL_FRAMEBUFFER_SRGB off (the bytes are what the shader wrote, as in legacy colour), no depth,
// no culling; the caller binds its own vertex data and draws, then reads the frame back.
#pragma once

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"

namespace tamarin::testing {

class PlainGl {
public:
    PlainGl(int width, int height, const float clear[4]) : m_width(width), m_height(height) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glBindVertexArray(0);
        glUseProgram(0);
        glGenFramebuffers(1, &m_framebuffer);
        glGenRenderbuffers(1, &m_color);
        glBindRenderbuffer(GL_RENDERBUFFER, m_color);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color);
        glViewport(0, 0, width, height);
        glDisable(GL_FRAMEBUFFER_SRGB);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glClearColor(clear[0], clear[1], clear[2], clear[3]);
        glClear(GL_COLOR_BUFFER_BIT);
        glGenVertexArrays(1, &m_vao);  // a core context draws nothing without one
        glBindVertexArray(m_vao);
    }
    ~PlainGl() {
        glUseProgram(0);
        glBindVertexArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        for (GLuint b : m_buffers) glDeleteBuffers(1, &b);
        for (GLuint t : m_textures) glDeleteTextures(1, &t);
        if (m_program) glDeleteProgram(m_program);
        glDeleteVertexArrays(1, &m_vao);
        glDeleteRenderbuffers(1, &m_color);
        glDeleteFramebuffers(1, &m_framebuffer);
    }
    PlainGl(const PlainGl&) = delete;
    PlainGl& operator=(const PlainGl&) = delete;

    // Compiles, links and uses the program; attribute locations bound before linking.
    GLuint use_program(const std::string& vertex, const std::string& fragment,
                       const std::vector<std::pair<GLuint, std::string>>& locations = {}) {
        m_program = glCreateProgram();
        const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
        glAttachShader(m_program, vs);
        glAttachShader(m_program, fs);
        for (const auto& [location, name] : locations) glBindAttribLocation(m_program, location, name.c_str());
        glLinkProgram(m_program);
        GLint linked = 0;
        glGetProgramiv(m_program, GL_LINK_STATUS, &linked);
        EXPECT_TRUE(linked) << "plain GL: the program did not link";
        glDeleteShader(vs);
        glDeleteShader(fs);
        glUseProgram(m_program);
        return m_program;
    }
    GLint uniform(const char* name) const { return glGetUniformLocation(m_program, name); }

    // A buffer of `data`, left bound to GL_ARRAY_BUFFER for the caller's pointer calls.
    GLuint array_buffer(const std::vector<float>& data) {
        GLuint buffer = 0;
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
        m_buffers.push_back(buffer);
        return buffer;
    }
    // Indices for glDrawElements (GL_UNSIGNED_INT), recorded in the vertex array.
    void element_buffer(const std::vector<std::uint32_t>& indices) {
        GLuint buffer = 0;
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                     indices.data(), GL_STATIC_DRAW);
        m_buffers.push_back(buffer);
    }
    // A generic attribute at `location` from floats of `components`.
    void attribute(GLuint location, GLint components, const std::vector<float>& data) {
        array_buffer(data);
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    // A 2D RGBA8 texture of an image's bytes on `unit`, the image's top row at t = 1 (as GL
    // reads a picture uploaded bottom row first).
    GLuint texture_2d(GLenum unit, const Image& image, GLenum filter = GL_NEAREST) {
        std::vector<std::uint8_t> rgba(static_cast<std::size_t>(image.width) * image.height * 4, 255);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                for (int c = 0; c < std::min(image.channels, 4); ++c)
                    rgba[(static_cast<std::size_t>(image.height - 1 - y) * image.width + x) * 4 + c] =
                        image.pixels[(static_cast<std::size_t>(y) * image.width + x) * image.channels + c];
        GLuint texture = 0;
        glActiveTexture(unit);
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter));
        glActiveTexture(GL_TEXTURE0);
        m_textures.push_back(texture);
        return texture;
    }

    // The frame, RGB bytes, top row first (as Tamarin's images are).
    Image read() const {
        Image image = make_image(m_width, m_height, 3, PixelType::u8, ColorEncoding::srgb);
        std::vector<std::uint8_t> bottom_up(image.pixels.size());
        glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, m_width, m_height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
        const std::size_t row = static_cast<std::size_t>(m_width) * 3;
        for (int y = 0; y < m_height; ++y)
            std::copy_n(&bottom_up[static_cast<std::size_t>(m_height - 1 - y) * row], row,
                        &image.pixels[static_cast<std::size_t>(y) * row]);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "plain GL reported an error";
        return image;
    }

private:
    static GLuint compile(GLenum stage, const std::string& text) {
        const GLuint shader = glCreateShader(stage);
        const char* source = text.c_str();
        glShaderSource(shader, 1, &source, nullptr);
        glCompileShader(shader);
        GLint ok = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048] = {};
            glGetShaderInfoLog(shader, sizeof log, nullptr, log);
            ADD_FAILURE() << "plain GL: the shader did not compile: " << log;
        }
        return shader;
    }

    int m_width, m_height;
    GLuint m_framebuffer = 0, m_color = 0, m_vao = 0, m_program = 0;
    std::vector<GLuint> m_buffers, m_textures;
};

}  // namespace tamarin::testing
