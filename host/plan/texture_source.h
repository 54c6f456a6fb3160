// What a sampler reads, as plain data decided by the technique plan before any GL: where the
// pixels come from and how they are decoded (TextureSource), and how they are filtered and
// wrapped (SamplerState). The texture library turns the two into a GL texture.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"
#include "workspace/texture_origin.h"
#include "tamarin/plugin.h"

namespace tamarin {

// Where a texture's pixels come from (workspace/texture_origin.h: a file, six face files, a
// DDS cube map, a cross, an equirectangular image resampled to cube faces, or a generator) and
// how they are decoded. A generated environment's layout is decided here (never by_slot).
struct TextureSource {
    TextureOrigin origin;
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

    bool is_cube() const { return tamarin::is_cube(origin); }
    bool is_volume() const { return tamarin::is_volume(origin); }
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
    // The workspace's finer GL sampling, which the plugin ABI does not name: GL's other mipmap
    // filters (with a mipmapped `filter`), clamping to a border colour per axis, the level range
    // and the LOD clamp. The defaults are GL's.
    enum class MipFilter { by_filter, nearest_mipmap_nearest, nearest_mipmap_linear, linear_mipmap_nearest };
    MipFilter mip_filter = MipFilter::by_filter;
    std::array<bool, 3> border{false, false, false};  // s, t, r: GL_CLAMP_TO_BORDER
    std::array<float, 4> border_color{0.0f, 0.0f, 0.0f, 0.0f};
    int base_level = 0;
    int max_level = 1000;
    float min_lod = -1000.0f;
    float max_lod = 1000.0f;
    std::string key() const;
};

}  // namespace tamarin
