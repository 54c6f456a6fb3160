// The image loaders' entry: any bytes as a texture file through load_image, which sniffs the
// signature and hands PNG to libpng and JPEG to libjpeg (this build has no OpenImageIO module,
// so any other bytes end at its "cannot find" error). The limits are a workspace's, made
// smaller so that a header claiming a huge image costs milliseconds, not a 512 MB allocation:
// check_limits is the same code either way.
#include <cstdint>
#include <cstdlib>

#include "image/image.h"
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
    return 0;
}
