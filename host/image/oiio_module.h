// The part of image/ that needs OpenImageIO, built as its own MODULE library
// (tamarin_image_oiio.so) and loaded with dlopen on first use. Debian's OpenImageIO brings about
// 255 shared libraries (OpenCV, FFmpeg, GDAL …); linked into the executable they cost every
// command 0.4 s and 110 MiB before main(). PNG and JPEG go through libpng and libjpeg directly,
// so only EXR, HDR, TIFF, TGA … input, EXR output and contact sheets load the module.
//
// The module is built with the host, from the same sources and compiler, so the table passes
// C++ types; struct_size and the sizes of the types passed check that both sides agree.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "image/contact_sheet.h"
#include "image/image.h"

namespace tamarin::detail {

struct OiioApi {
    std::uint32_t struct_size;      // sizeof(OiioApi)
    std::uint32_t image_size;       // sizeof(Image)
    std::uint32_t diagnostic_size;  // sizeof(Diagnostic)
    // load_image's rules (image.h) for any format OpenImageIO reads; errors name no file.
    Expected<Image> (*load_image)(const std::filesystem::path& file, const ImageLimits& limits,
                                  std::optional<ColorEncoding> encoding);
    // 32-bit float (half when `half`), zip-compressed, no timestamp, written straight to `file`
    // (the caller renames).
    Status (*save_exr)(const Image& image, const std::filesystem::path& file, bool half);
    Expected<Image> (*make_contact_sheet)(const std::vector<LabeledImage>& images,
                                          const ContactSheetOptions& options);
};

// The module's file name, and the one symbol it exports.
inline constexpr const char* k_oiio_module_name = "tamarin_image_oiio.so";
inline constexpr const char* k_oiio_module_entry = "tamarin_image_oiio_api";

// Loads the module once (thread-safe): beside the executable, then in ../lib/tamarin/ of it
// (installed), then in the build tree. A failure is an error (without a file: the message names
// the paths) saying where it looked and why.
Expected<const OiioApi*> oiio_api();

}  // namespace tamarin::detail
