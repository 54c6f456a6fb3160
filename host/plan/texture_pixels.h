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

}  // namespace tamarin
