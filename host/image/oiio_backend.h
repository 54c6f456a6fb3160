// Inside tamarin_image_oiio.so only: the OpenImageIO implementations behind OiioApi.
#pragma once

#include "image/oiio_module.h"

namespace tamarin::detail {

Expected<Image> oiio_load_image(const std::filesystem::path& file, const ImageLimits& limits,
                                std::optional<ColorEncoding> encoding);
Status oiio_save_exr(const Image& image, const std::filesystem::path& file, bool half);
Expected<Image> oiio_make_contact_sheet(const std::vector<LabeledImage>& images,
                                        const ContactSheetOptions& options);

}  // namespace tamarin::detail
