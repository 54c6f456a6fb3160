// Loading and saving images. PNG and JPEG go through libpng and libjpeg directly (png_codec.h);
// every other format, and EXR output, through OpenImageIO in tamarin_image_oiio.so, loaded on
// first use (oiio_module.h). Saving is atomic (temporary file + rename) and deterministic (no
// timestamps or software tags), so frames can be diffed byte for byte.
#include <cctype>
#include <string>
#include <system_error>

#include "core/file_access.h"
#include "image/atomic_write.h"
#include "image/image.h"
#include "image/oiio_module.h"
#include "image/png_codec.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string size_text(std::int64_t w, std::int64_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

}  // namespace

Expected<Image> load_image(const fs::path& file, const ImageLimits& limits, std::optional<ColorEncoding> encoding) {
    const std::string name = file.string();
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (!fs::exists(status)) return Diagnostic::error(name, 0, 0, "cannot open image: no such file");
    if (fs::is_directory(status)) return Diagnostic::error(name, 0, 0, "cannot open image: is a directory");
    // The same confinement as shaders, at the moment of reading: a file swapped for a FIFO or a
    // symlink out of the workspace since the manifest was read is refused, not opened.
    if (auto readable = check_readable_file(file, FileLimits{limits.max_file_bytes, limits.roots}); !readable) {
        Diagnostic d = readable.error();
        d.file = name;
        d.message = "cannot open image: " + d.message;
        return d;
    }

    Expected<Image> image = Diagnostic::error("");
    switch (detail::file_signature(file)) {
        case detail::FileSignature::png: image = detail::decode_png(file, limits, encoding); break;
        case detail::FileSignature::jpeg:
            image = detail::decode_jpeg(file, limits);
            if (image && encoding) image->encoding = *encoding;
            break;
        case detail::FileSignature::unknown: {
            auto api = detail::oiio_api();
            if (!api) return Diagnostic::error(name, 0, 0, "cannot read image: " + api.error().message);
            image = (*api)->load_image(file, limits, encoding);
            break;
        }
    }
    if (image) return image;
    Diagnostic d = image.error();
    d.file = name;
    return d;
}

Expected<std::vector<std::uint8_t>> png_file_bytes(const Image& image, const SaveOptions& options) {
    return detail::encode_png(image, options.png_compression);
}

Status save_image(const Image& image, const fs::path& file, const SaveOptions& options) {
    const std::string name = file.string();
    auto fail = [&](std::string message) {
        return Diagnostic::error(name, 0, 0, std::move(message));
    };

    const std::string extension = lower(file.extension().string());
    if (extension != ".png" && extension != ".exr")
        return fail("unsupported output format '" + file.extension().string() +
                    "'; expected .png or .exr");
    if (image.empty() || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != image.byte_size())
        return fail("cannot write image: invalid image (" + size_text(image.width, image.height) +
                    ", " + std::to_string(image.channels) + " channels, " +
                    std::to_string(image.pixels.size()) + " bytes)");
    if (auto made = detail::make_parent_folder(file); !made) return made;

    const fs::path temp = detail::temporary_path(file, extension);
    if (extension == ".png") {
        auto bytes = detail::encode_png(image, options.png_compression);
        if (!bytes) return fail(bytes.error().message);
        if (auto written = detail::write_bytes(temp, *bytes); !written) return written;
        return detail::replace_file(temp, file);
    }
    auto api = detail::oiio_api();
    if (!api) return fail("cannot write image: " + api.error().message);
    if (auto saved = (*api)->save_exr(image, temp, options.exr_half); !saved) {
        std::error_code ec;
        fs::remove(temp, ec);
        return fail(saved.error().message);
    }
    return detail::replace_file(temp, file);
}

}  // namespace tamarin
