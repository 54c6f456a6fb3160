// Textures for sampler bindings: image files through the image module or generated images,
// uploaded once per distinct source (8-bit colour as sRGB, float as linear, mipmaps generated)
// and shared between techniques.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/expected.h"
#include "gl/gl_handle.h"
#include "image/image.h"
#include "tamarin/plugin.h"

namespace tamarin {

// Where a texture's pixels come from.
struct TextureSource {
    std::filesystem::path file;  // empty for generated images
    std::string generator;       // "checker" | "gradient"
    int size = 256;
    int cells = 8;
    std::string key() const;
};

struct SamplerState {
    tam_filter filter = TAM_FILTER_TRILINEAR;
    tam_wrap wrap = TAM_WRAP_REPEAT;
};

class TextureLibrary {
public:
    explicit TextureLibrary(ImageLimits limits = {}) : m_limits(limits) {}

    // The GL texture for `source` with `sampler` applied; the same source and sampler give the
    // same texture. Errors come from the image module and name the file.
    Expected<GLuint> get(const TextureSource& source, const SamplerState& sampler);

    std::size_t uploads() const { return m_uploads; }

private:
    ImageLimits m_limits;
    std::map<std::string, gl::Texture> m_textures;
    std::size_t m_uploads = 0;
};

// Uploads an image as a 2D texture with a full mip chain (top row of the image at v = 1).
gl::Texture upload_texture_2d(const Image& image, const SamplerState& sampler);

}  // namespace tamarin
