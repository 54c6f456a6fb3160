#include "plan/texture_source.h"

namespace tamarin {

std::string SamplerState::key() const {
    return std::to_string(static_cast<int>(filter)) + "|" + std::to_string(static_cast<int>(wrap)) + "," +
           std::to_string(static_cast<int>(wrap_t)) + "," + std::to_string(static_cast<int>(wrap_r)) + "|" +
           std::to_string(lod_bias) + "|" + std::to_string(max_anisotropy()) + "|" +
           std::to_string(static_cast<int>(mip_filter)) + "|" + std::to_string(border[0]) + std::to_string(border[1]) +
           std::to_string(border[2]) + "," + std::to_string(border_color[0]) + "," + std::to_string(border_color[1]) +
           "," + std::to_string(border_color[2]) + "," + std::to_string(border_color[3]) + "|" +
           std::to_string(base_level) + "," + std::to_string(max_level) + "|" + std::to_string(min_lod) + "," +
           std::to_string(max_lod);
}

std::string TextureSource::describe() const {
    using namespace texture_origin;
    if (const auto* o = std::get_if<File>(&origin)) return "'" + o->file.string() + "'";
    if (const auto* o = std::get_if<Cross>(&origin)) return "cross '" + o->file.string() + "'";
    if (const auto* o = std::get_if<CubeFile>(&origin)) return "cube map '" + o->file.string() + "'";
    if (const auto* o = std::get_if<Equirect>(&origin)) return "equirectangular '" + o->file.string() + "'";
    if (const auto* o = std::get_if<Faces>(&origin); o && !o->faces.empty()) return "cube faces '" + o->faces[0].string() + "' …";
    if (const auto* o = std::get_if<Levels>(&origin); o && !o->levels.empty())
        return "mip levels '" + o->levels[0].string() + "' …";
    if (const auto* o = std::get_if<VolumeFile>(&origin)) return "volume '" + o->file.string() + "'";
    if (const auto* o = std::get_if<Slices>(&origin); o && !o->slices.empty())
        return "volume slices '" + o->slices[0].string() + "' …";
    const Generated* g = generated(origin);
    if (!g) return "generated";
    const std::string layout = layout_name(g->layout);
    return std::string("generated ") + generator_name(g->generator) + (layout.empty() ? "" : " (" + layout + ")");
}

std::string TextureSource::key() const {
    std::string k = pixels_key();
    if (encoding) k += *encoding == ColorEncoding::linear ? "|linear" : "|srgb";
    if (normal_map) k += "|normal";
    if (display_referred) k += "|display";
    if (flip_y) k += "|flip_y";
    return k;
}

std::string TextureSource::pixels_key() const {
    using namespace texture_origin;
    if (const auto* o = std::get_if<File>(&origin)) return "file:" + o->file.string();
    if (const auto* o = std::get_if<Cross>(&origin)) return "cross:" + o->file.string();
    if (const auto* o = std::get_if<CubeFile>(&origin)) return "cube:" + o->file.string();
    if (const auto* o = std::get_if<Equirect>(&origin)) return "equirect:" + o->file.string() + ":" + std::to_string(face_size);
    if (const auto* o = std::get_if<VolumeFile>(&origin)) return "volume:" + o->file.string();
    const auto list = [](std::string k, const std::vector<std::filesystem::path>& files) {
        for (const auto& f : files) k += ":" + f.string();
        return k;
    };
    if (const auto* o = std::get_if<Faces>(&origin)) return list("faces", o->faces);
    if (const auto* o = std::get_if<Levels>(&origin)) return list("levels", o->levels);
    if (const auto* o = std::get_if<Slices>(&origin)) return list("slices", o->slices);
    const Generated none{};
    const Generated& g = generated(origin) ? *generated(origin) : none;
    const std::string layout = layout_name(g.layout);
    std::string k = std::string("generate:") + (generated(origin) ? generator_name(g.generator) : "") + ":" + layout +
                    ":" + std::to_string(g.size) + ":" + std::to_string(g.cells) + ":" + std::to_string(face_size);
    if (g.layout == EnvironmentLayout::sphere)  // the sphere map depends on the camera's orientation
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) k += ":" + std::to_string(eye_to_world[c][r]);
    return k;
}

}  // namespace tamarin
