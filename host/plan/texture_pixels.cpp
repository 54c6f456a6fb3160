#include "plan/texture_pixels.h"

#include <algorithm>
#include <array>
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
    if (!source.faces.empty()) {
        std::array<std::filesystem::path, 6> files;
        std::copy_n(source.faces.begin(), 6, files.begin());
        auto cube = load_cube_faces(files, confined);
        if (cube && source.encoding)
            for (auto& face : cube->faces)
                if (face.type == PixelType::u8) face.encoding = *source.encoding;
        return cube;
    }
    if (!source.cube_file.empty()) {
        auto image = load_image(source.cube_file, confined, source.encoding);
        if (!image) return image.error();
        return cube_from_strip(*image, source.cube_file.string());
    }
    if (!source.cross.empty() || !source.equirect.empty()) {
        const auto& file = source.cross.empty() ? source.equirect : source.cross;
        auto image = load_image(file, confined, source.encoding);
        if (!image) return image.error();
        return source.cross.empty() ? cube_from_equirect(*image, source.face_size, file.string())
                                    : cube_from_cross(*image, file.string());
    }
    return *generated_once<CubeImage>(source.key(), [&] {
        const ProceduralEnvironment environment;
        return generate_cube([&](const glm::dvec3& d) { return environment.radiance(d); }, source.face_size);
    });
}

Expected<Image> load_image_source(const TextureSource& source, const ImageLimits& limits) {
    if (source.generator == "environment") {
        return *generated_once<Image>(source.key(), [&] {
            const ProceduralEnvironment environment;
            const RadianceFn radiance = [&](const glm::dvec3& d) { return environment.radiance(d); };
            return source.layout == "equirect" ? generate_equirect(radiance, 2 * source.size)
                                               : generate_sphere_map(radiance, source.eye_to_world, source.size);
        });
    }
    if (!source.file.empty()) {
        ImageLimits confined = limits;
        confined.roots = source.roots;
        auto image = load_image(source.file, confined, source.encoding);
        if (image && image->cube_strip)
            return Diagnostic::error(source.file.string(), 0, 0,
                                     "'" + source.file.filename().string() + "' is a cube map; bind it as { cube = \"" +
                                         source.file.filename().string() + "\" } to a samplerCube");
        return image;
    }
    const auto decoded_as = [&](Image image) {
        if (source.encoding) image.encoding = *source.encoding;
        return image;
    };
    if (source.generator == "checker") return decoded_as(generate_checker(source.size, source.cells));
    if (source.generator == "gradient") return decoded_as(generate_gradient(source.size));
    return Diagnostic::error("unknown image generator '" + source.generator +
                             "'; expected checker, gradient or environment");
}

}  // namespace tamarin
