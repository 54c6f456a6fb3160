// The image loaders' entry: any bytes as a texture file through load_image, which sniffs the
// signature and hands PNG to libpng and JPEG to libjpeg (this build has no OpenImageIO module,
// so any other bytes end at its "cannot find" error), and through load_stored_texture, which
// reads a DDS file's levels itself (bytes starting "DDS "). The limits are a workspace's, made
// smaller so that a header claiming a huge image costs milliseconds, not a 512 MB allocation:
// check_limits is the same code either way.
#include <cstdint>
#include <cstdlib>

#include "image/image.h"
#include "image/stored_texture.h"
#include "scratch_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path folder = tamarin::fuzz::scratch_folder() / "image";
    static const std::filesystem::path file = folder / "texture";
    tamarin::fuzz::write_file(file, tamarin::fuzz::as_text(data, size));
    tamarin::ImageLimits limits;
    limits.max_dimension = 4096;
    limits.max_pixels = 1u << 20;
    limits.roots = {folder};
    auto image = tamarin::load_image(file, limits);
    if (image) {
        if (image->empty() || image->channels < 1 || image->channels > 4 ||
            image->pixels.size() != image->byte_size())
            std::abort();  // a decoded image is always one save_image and the uploads accept
    } else if (image.error().file != file.string() || image.error().message.empty()) {
        std::abort();  // the error names the file (load_image's contract)
    }
    auto stored = tamarin::load_stored_texture(file, limits);
    if (stored) {
        for (std::size_t level = 0; level < stored->levels.size(); ++level) {
            const tamarin::Image& l = stored->levels[level];
            if (l.empty() || l.pixels.size() != l.byte_size() || l.height % stored->level_depth(level) != 0)
                std::abort();  // every level is whole, its slices stacked
        }
        if (stored->levels.empty()) std::abort();
    } else if (stored.error().file != file.string() || stored.error().message.empty()) {
        std::abort();
    }
    return 0;
}
