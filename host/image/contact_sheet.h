// Contact sheets: many same-sized images in one labelled grid, so a gallery workspace's techniques
// can be compared side by side (`tamarin replay` writes one for the whole gallery).
#pragma once

#include <string>
#include <vector>

#include "core/expected.h"
#include "image/image.h"

namespace tamarin {

struct LabeledImage {
    std::string label;  // UTF-8; "" draws no label
    Image image;
};

struct ContactSheetOptions {
    int columns = 0;        // 0 = ceil(sqrt(n)); never more than the number of images
    int padding = 8;        // pixels around and between cells
    int label_height = 0;   // pixels under each image; 0 = from font_size (1.5 × font_size)
    float font_size = 16;   // pixels
};

// All images must have the same size; they are placed left to right, top to bottom, each with
// its label drawn under it (centred, light text on the sheet's dark background). The sheet is an
// opaque 8-bit sRGB RGB image. f32 and u8 linear images are encoded to sRGB first; u8 sRGB
// pixels are copied as they are. Grey images are replicated into RGB, and images with alpha are
// composited (straight alpha, in linear light) over the background. A label wider than its cell
// is drawn smaller (down to 3/4 of font_size), then truncated with an ellipsis; labels are
// clipped to their own cell, so they never reach a neighbour. With OpenImageIO 2.4, whose text
// rendering mis-decodes multi-byte UTF-8, non-ASCII characters are drawn as '?'. Labels use DejaVu Sans
// (Debian package fonts-dejavu-core); when it cannot be found, the result is an error, not a
// sheet without labels. The same input always gives the same pixels.
Expected<Image> make_contact_sheet(const std::vector<LabeledImage>& images,
                                   const ContactSheetOptions& options = {});

}  // namespace tamarin
