// A texture's texels as its file stores them, every level: what a DDS file holds (its mip chain,
// a volume's slices), read here without OpenImageIO, or a single level that load_image reads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "core/expected.h"
#include "image/image.h"

namespace tamarin {

struct StoredTexture {
    // Level 0 first, each of one pixel type, encoding and channel count, rows top to bottom;
    // a volume's level holds its slices stacked (slice 0 first), so its height is rows × slices.
    std::vector<Image> levels;
    bool volume = false;
    int depth = 1;  // level 0's slices; level i has max(1, depth >> i)
    int level_depth(std::size_t level) const { return std::max(1, depth >> level); }
    int level_rows(std::size_t level) const { return levels[level].height / level_depth(level); }
};

// load_image for one file, keeping what a DDS file stores: every mip level, and a volume's
// slices. The DDS formats read here are the uncompressed 8-bit ones (RGBA, BGRA, RGB, BGR, with
// or without alpha, luminance with or without alpha; DX10's R8G8B8A8 and B8G8R8A8, UNORM and
// SRGB), with the header's every level checked against the image limits and the file's length
// before a byte is copied. Any other file (a compressed or cube-map DDS, PNG, EXR …) is
// load_image's one level. Errors name the file.
Expected<StoredTexture> load_stored_texture(const std::filesystem::path& file, const ImageLimits& limits = {},
                                            std::optional<ColorEncoding> encoding = std::nullopt);

namespace detail {
// A DDS file's bytes: its levels, or nullopt when the file is a DDS this reader leaves to
// OpenImageIO (block-compressed, a cube map, a format of other than 8-bit channels). Errors say
// what is wrong ("corrupt DDS file: …") without the file's name.
Expected<std::optional<StoredTexture>> decode_dds(std::string_view bytes, const ImageLimits& limits,
                                                  std::optional<ColorEncoding> encoding);
}  // namespace detail

}  // namespace tamarin
