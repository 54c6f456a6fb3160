#include "render/texture_library.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace tamarin {
namespace {

// Expands to four channels (grey → rgb, alpha = 1) so every upload uses one RGBA format.
Image to_rgba(const Image& in) {
    if (in.channels == 4) return in;
    Image out = make_image(in.width, in.height, 4, in.type, in.encoding);
    const std::size_t pixels = static_cast<std::size_t>(in.width) * in.height;
    const std::size_t bpc = in.bytes_per_channel();
    const float one_f = 1.0f;
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* src = in.pixels.data() + p * in.bytes_per_pixel();
        std::uint8_t* dst = out.pixels.data() + p * out.bytes_per_pixel();
        for (int c = 0; c < 4; ++c) {
            int from = c;
            if (in.channels == 1 || in.channels == 2) from = c < 3 ? 0 : (in.channels == 2 ? 1 : -1);
            else if (c == 3) from = -1;
            if (from >= 0) std::memcpy(dst + c * bpc, src + from * bpc, bpc);
            else if (in.type == PixelType::u8) dst[c] = 255;
            else std::memcpy(dst + c * bpc, &one_f, sizeof one_f);
        }
    }
    return out;
}

GLint gl_wrap(tam_wrap wrap) {
    switch (wrap) {
        case TAM_WRAP_CLAMP: return GL_CLAMP_TO_EDGE;
        case TAM_WRAP_MIRROR: return GL_MIRRORED_REPEAT;
        default: return GL_REPEAT;
    }
}

}  // namespace

std::string TextureSource::key() const {
    if (!file.empty()) return "file:" + file.string();
    return "generate:" + generator + ":" + std::to_string(size) + ":" + std::to_string(cells);
}

gl::Texture upload_texture_2d(const Image& source, const SamplerState& sampler) {
    Image image = to_rgba(source);
    flip_rows(image);  // GL's first row is t = 0, the bottom of the picture
    const bool mipmaps = sampler.filter == TAM_FILTER_TRILINEAR;
    const int levels = mipmaps ? std::bit_width(static_cast<unsigned>(std::max(image.width, image.height))) : 1;
    gl::Texture texture = gl::Texture::create(GL_TEXTURE_2D);
    const bool is_u8 = image.type == PixelType::u8;
    const GLenum internal = is_u8 ? (image.encoding == ColorEncoding::srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8)
                                  : GL_RGBA32F;
    glTextureStorage2D(texture.name(), levels, internal, image.width, image.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture.name(), 0, 0, 0, image.width, image.height, GL_RGBA,
                        is_u8 ? GL_UNSIGNED_BYTE : GL_FLOAT, image.pixels.data());
    // Mesa and the other drivers filter sRGB levels in linear space, as the spec asks.
    if (mipmaps) glGenerateTextureMipmap(texture.name());
    const GLint min_filter = sampler.filter == TAM_FILTER_NEAREST    ? GL_NEAREST
                             : sampler.filter == TAM_FILTER_BILINEAR ? GL_LINEAR
                                                                     : GL_LINEAR_MIPMAP_LINEAR;
    glTextureParameteri(texture.name(), GL_TEXTURE_MIN_FILTER, min_filter);
    glTextureParameteri(texture.name(), GL_TEXTURE_MAG_FILTER,
                        sampler.filter == TAM_FILTER_NEAREST ? GL_NEAREST : GL_LINEAR);
    glTextureParameteri(texture.name(), GL_TEXTURE_WRAP_S, gl_wrap(sampler.wrap));
    glTextureParameteri(texture.name(), GL_TEXTURE_WRAP_T, gl_wrap(sampler.wrap));
    return texture;
}

Expected<GLuint> TextureLibrary::get(const TextureSource& source, const SamplerState& sampler) {
    const std::string key = source.key() + "|" + std::to_string(static_cast<int>(sampler.filter)) +
                            "|" + std::to_string(static_cast<int>(sampler.wrap));
    if (auto it = m_textures.find(key); it != m_textures.end()) return it->second.name();
    Image image;
    if (!source.file.empty()) {
        auto loaded = load_image(source.file, m_limits);
        if (!loaded) return loaded.error();
        image = std::move(*loaded);
    } else if (source.generator == "checker") {
        image = generate_checker(source.size, source.cells);
    } else if (source.generator == "gradient") {
        image = generate_gradient(source.size);
    } else {
        return Diagnostic::error("unknown image generator '" + source.generator +
                                 "'; expected checker or gradient");
    }
    auto [it, inserted] = m_textures.emplace(key, upload_texture_2d(image, sampler));
    ++m_uploads;
    return it->second.name();
}

}  // namespace tamarin
