// Textures for sampler bindings: image files through the image module or generated images,
// uploaded once per distinct source (8-bit colour as sRGB, float as linear, mipmaps generated)
// and shared between techniques.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/expected.h"
#include "gl/gl_handle.h"
#include <glm/glm.hpp>

#include "image/cube_map.h"
#include "image/image.h"
#include "tamarin/plugin.h"

namespace tamarin {

// Where a texture's pixels come from: one of a file, six face files, a cross, an
// equirectangular image (resampled to cube faces), or a generator.
struct TextureSource {
    std::filesystem::path file;                // a 2D image
    std::vector<std::filesystem::path> faces;  // +X −X +Y −Y +Z −Z
    std::filesystem::path cube_file;           // six faces in one file (a DDS cube map)
    std::filesystem::path cross;
    std::filesystem::path equirect;
    std::string generator;       // "checker" | "gradient" | "environment"
    std::string layout;          // environment: "cube" | "sphere" | "equirect"
    int size = 256;
    int cells = 8;
    int face_size = 256;
    glm::dmat3 eye_to_world{1.0};  // sphere maps are made for one camera orientation
    // Decoding of integer texels: unset = what the file says (PNG gAMA/sRGB chunks through
    // OpenImageIO), else sRGB. Float images are linear whatever this says.
    std::optional<ColorEncoding> encoding;
    bool normal_map = false;       // mip levels renormalised as unit vectors
    // Legacy colour: the texture is sampled as an 8-bit file would store it. Integer texels are
    // then not decoded (encoding = linear), and float images (generated environments, EXR) are
    // encoded to sRGB values first, the bytes such a file would hold.
    bool display_referred = false;
    bool flip_y = false;  // 2D: the stored first row at t = 0 (RenderMonkey's upper-left origin)
    // Where files may be read from (the workspace and its asset folders), checked again when
    // each file is opened; empty = anywhere (tests, generated images). Not part of the key.
    std::vector<std::filesystem::path> roots;

    bool is_cube() const;
    std::string describe() const;  // for messages: the file(s) or the generator
    std::string key() const;         // pixels_key() and how they are decoded
    std::string pixels_key() const;  // the pixels alone
};

// Shared: a technique keeps the textures it samples alive, so a reload that drops a texture
// from the library never pulls it from under a technique that is still drawing.
struct BoundTexture {
    std::shared_ptr<const gl::Texture> texture;
    GLuint name() const { return texture ? texture->name() : 0; }
    GLenum target() const { return texture ? texture->target() : GL_TEXTURE_2D; }
};

struct SamplerState {
    tam_filter filter = TAM_FILTER_TRILINEAR;
    tam_wrap wrap = TAM_WRAP_REPEAT;    // s
    tam_wrap wrap_t = TAM_WRAP_REPEAT;
    tam_wrap wrap_r = TAM_WRAP_REPEAT;
    float lod_bias = 0.0f;              // GL_TEXTURE_LOD_BIAS
    // GL_TEXTURE_MAX_ANISOTROPY: 1 … 16; 0 = 16 for TAM_FILTER_ANISOTROPIC, else 1.
    int anisotropy = 0;
    int max_anisotropy() const { return anisotropy > 0 ? anisotropy : filter == TAM_FILTER_ANISOTROPIC ? 16 : 1; }
    std::string key() const;
};

class TextureLibrary {
public:
    explicit TextureLibrary(ImageLimits limits = {}) : m_limits(limits) {}

    // The GL texture for `source` with `sampler` applied; the same source and sampler give the
    // same texture. Errors come from the image module and name the file.
    Expected<BoundTexture> get(const TextureSource& source, const SamplerState& sampler);

    std::size_t uploads() const { return m_uploads; }
    // Drops every texture made from `file` (a 2D image, a face, a cross or an equirect).
    void invalidate_file(const std::filesystem::path& file);

private:
    ImageLimits m_limits;
    std::map<std::string, std::shared_ptr<const gl::Texture>> m_textures;
    std::size_t m_uploads = 0;
};

// The pixels of a source, without GL: what the textures are made of, and what the reference
// renderer samples.
Expected<Image> load_image_source(const TextureSource& source, const ImageLimits& limits = {});
Expected<CubeImage> load_cube_source(const TextureSource& source, const ImageLimits& limits = {});

// Uploads an image as a 2D texture with a full mip chain (top row of the image at v = 1). A
// normal map's levels are made here instead of by the driver: each texel of a level is the
// normalised mean of the unit vectors below it (averaged encoded values would shorten them).
gl::Texture upload_texture_2d(const Image& image, const SamplerState& sampler, bool normal_map = false,
                              bool flip_y = false);

// The mip level below `level` of an 8-bit linear RGBA normal map (xyz = 2·rgb − 1): 2×2 means
// of the decoded vectors, renormalised, re-encoded; alpha averaged. Sizes halve as GL's do.
Image next_normal_map_level(const Image& level);

// Whether TAM_FILTER_ANISOTROPIC really filters anisotropically on the current context.
bool anisotropic_filtering_available();

// Uploads six faces (top row first, as the GL cube-map table expects) with a full mip chain,
// clamped, for seamless filtering.
gl::Texture upload_texture_cube(const CubeImage& cube, const SamplerState& sampler);

}  // namespace tamarin
