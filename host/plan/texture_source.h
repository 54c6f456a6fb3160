// What a sampler reads, as plain data decided by the technique plan before any GL: where the
// pixels come from and how they are decoded (TextureSource), and how they are filtered and
// wrapped (SamplerState). The texture library turns the two into a GL texture.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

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

}  // namespace tamarin
