#include "plan/texture_pixels.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>

#include "scene/procedural_environment.h"

namespace tamarin {

namespace {

// Generated environments cost millions of radiance evaluations and are the same every time;
// they are made once per process. Files are not cached: they may change on disk.
template <class T>
std::shared_ptr<const T> generated_once(const std::string& key, const std::function<T()>& make) {
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const T>> cache;
    std::lock_guard lock(mutex);
    auto& slot = cache[key];
    if (!slot) slot = std::make_shared<const T>(make());
    return slot;
}

}  // namespace

Expected<CubeImage> load_cube_source(const TextureSource& source, const ImageLimits& limits) {
    ImageLimits confined = limits;
    confined.roots = source.roots;
    using namespace texture_origin;
    if (const auto* six = std::get_if<Faces>(&source.origin)) {
        std::array<std::filesystem::path, 6> files;
        std::copy_n(six->faces.begin(), 6, files.begin());
        auto cube = load_cube_faces(files, confined);
        if (cube && source.encoding)
            for (auto& face : cube->faces)
                if (face.type == PixelType::u8) face.encoding = *source.encoding;
        return cube;
    }
    if (const auto* dds = std::get_if<CubeFile>(&source.origin)) {
        auto image = load_image(dds->file, confined, source.encoding);
        if (!image) return image.error();
        return cube_from_strip(*image, dds->file.string());
    }
    if (const auto* cross = std::get_if<Cross>(&source.origin)) {
        auto image = load_image(cross->file, confined, source.encoding);
        if (!image) return image.error();
        return cube_from_cross(*image, cross->file.string());
    }
    if (const auto* equirect = std::get_if<Equirect>(&source.origin)) {
        auto image = load_image(equirect->file, confined, source.encoding);
        if (!image) return image.error();
        return cube_from_equirect(*image, source.face_size, equirect->file.string());
    }
    return *generated_once<CubeImage>(source.key(), [&] {
        const ProceduralEnvironment environment;
        return generate_cube([&](const glm::dvec3& d) { return environment.radiance(d); }, source.face_size);
    });
}

namespace {

std::uint32_t wang_hash(std::uint32_t v) {
    v = (v ^ 61u) ^ (v >> 16);
    v *= 9u;
    v ^= v >> 4;
    v *= 0x27d4eb2du;
    v ^= v >> 15;
    return v;
}

}  // namespace

Image generate_noise_volume(int size) {
    Image volume = make_image(size, size * size, 4, PixelType::u8, ColorEncoding::linear);
    const auto n = static_cast<std::uint32_t>(size);
    for (std::uint32_t z = 0; z < n; ++z)
        for (std::uint32_t y = 0; y < n; ++y)
            for (std::uint32_t x = 0; x < n; ++x)
                for (std::uint32_t c = 0; c < 4; ++c) {
                    const std::uint32_t index = ((z * n + y) * n + x) * 4 + c;
                    volume.pixels[index] = static_cast<std::uint8_t>(wang_hash(index) >> 24);
                }
    return volume;
}

Expected<Image> load_volume_source(const TextureSource& source) {
    const texture_origin::Generated* generator = generated(source.origin);
    if (!generator || generator->generator != TextureGenerator::noise)
        return Diagnostic::error("no volume for " + source.describe() + "; expected generate = \"noise\"");
    return *generated_once<Image>(source.key(), [&] { return generate_noise_volume(generator->size); });
}

Expected<Image> load_image_source(const TextureSource& source, const ImageLimits& limits) {
    const texture_origin::Generated* generator = generated(source.origin);
    if (generator && generator->generator == TextureGenerator::environment) {
        return *generated_once<Image>(source.key(), [&] {
            const ProceduralEnvironment environment;
            const RadianceFn radiance = [&](const glm::dvec3& d) { return environment.radiance(d); };
            return generator->layout == EnvironmentLayout::equirect
                       ? generate_equirect(radiance, 2 * generator->size)
                       : generate_sphere_map(radiance, source.eye_to_world, generator->size);
        });
    }
    if (const auto* image_file = std::get_if<texture_origin::File>(&source.origin)) {
        const auto& file = image_file->file;
        ImageLimits confined = limits;
        confined.roots = source.roots;
        auto image = load_image(file, confined, source.encoding);
        if (image && image->cube_strip)
            return Diagnostic::error(file.string(), 0, 0,
                                     "'" + file.filename().string() + "' is a cube map; bind it as { cube = \"" +
                                         file.filename().string() + "\" } to a samplerCube");
        return image;
    }
    const auto decoded_as = [&](Image image) {
        if (source.encoding) image.encoding = *source.encoding;
        return image;
    };
    if (generator && generator->generator == TextureGenerator::checker)
        return decoded_as(generate_checker(generator->size, generator->cells));
    if (generator && generator->generator == TextureGenerator::gradient) return decoded_as(generate_gradient(generator->size));
    return Diagnostic::error("no image for " + source.describe() + "; expected a file or a generator (checker, "
                             "gradient or environment)");
}

}  // namespace tamarin
