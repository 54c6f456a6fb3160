// The pixels of a texture source, without GL: what render/'s textures are made of and what
// bench/'s CPU reference samples, read and decoded by the same code.
#pragma once

#include "core/expected.h"
#include "image/cube_map.h"
#include "image/image.h"
#include "image/stored_texture.h"
#include "plan/texture_source.h"

namespace tamarin {

// A 2D source's picture: a file's (level 0 of a DDS chain), level 0 of `levels`, or a generator's.
Expected<Image> load_image_source(const TextureSource& source, const ImageLimits& limits = {});
Expected<CubeImage> load_cube_source(const TextureSource& source, const ImageLimits& limits = {});

// generate = "noise": size³ RGBA8 texels of white noise, stored as `size` slices of size × size
// stacked in one image (width size, height size²), in GL's order: texel (x, y, z) is row
// z·size + y, from the first row, with no flip. Each byte is the top byte of a 32-bit integer
// hash (Wang's) of (x, y, z, channel), so the volume is the same everywhere.
Image generate_noise_volume(int size);

// A 2D texture's levels: a file's own (a DDS file's stored mip chain; one level for any other
// image) or one file per level (`levels`), each level of a chain half the one before as GL's
// are (max(1, size >> level)), of level 0's pixel type and encoding; anything else is an error
// naming the level's file and the size it must have. A generator gives its one level.
Expected<StoredTexture> load_levels_source(const TextureSource& source, const ImageLimits& limits = {});

// A 3D texture: generated noise (one level, GL's row order, no flip), a DDS volume with the
// levels it stores, or slices one file each (one level; every slice of slice 0's size, pixel
// type and encoding). Files come top row first, as every Image.
Expected<StoredTexture> load_volume_source(const TextureSource& source, const ImageLimits& limits = {});

}  // namespace tamarin
