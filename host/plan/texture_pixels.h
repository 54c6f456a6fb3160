// The pixels of a texture source, without GL: what render/'s textures are made of and what
// bench/'s CPU reference samples, read and decoded by the same code.
#pragma once

#include "core/expected.h"
#include "image/cube_map.h"
#include "image/image.h"
#include "plan/texture_source.h"

namespace tamarin {

Expected<Image> load_image_source(const TextureSource& source, const ImageLimits& limits = {});
Expected<CubeImage> load_cube_source(const TextureSource& source, const ImageLimits& limits = {});

// generate = "noise": size³ RGBA8 texels of white noise, stored as `size` slices of size × size
// stacked in one image (width size, height size²), in GL's order: texel (x, y, z) is row
// z·size + y, from the first row, with no flip. Each byte is the top byte of a 32-bit integer
// hash (Wang's) of (x, y, z, channel), so the volume is the same everywhere.
Image generate_noise_volume(int size);
Expected<Image> load_volume_source(const TextureSource& source);

}  // namespace tamarin
