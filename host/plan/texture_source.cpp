#include "plan/texture_source.h"

namespace tamarin {

std::string SamplerState::key() const {
    return std::to_string(static_cast<int>(filter)) + "|" + std::to_string(static_cast<int>(wrap)) + "," +
           std::to_string(static_cast<int>(wrap_t)) + "," + std::to_string(static_cast<int>(wrap_r)) + "|" +
           std::to_string(lod_bias) + "|" + std::to_string(max_anisotropy());
}

bool TextureSource::is_cube() const {
    return !faces.empty() || !cube_file.empty() || !cross.empty() || !equirect.empty() ||
           (generator == "environment" && layout == "cube");
}

std::string TextureSource::describe() const {
    if (!file.empty()) return "'" + file.string() + "'";
    if (!cross.empty()) return "cross '" + cross.string() + "'";
    if (!cube_file.empty()) return "cube map '" + cube_file.string() + "'";
    if (!equirect.empty()) return "equirectangular '" + equirect.string() + "'";
    if (!faces.empty()) return "cube faces '" + faces[0].string() + "' …";
    return "generated " + generator + (layout.empty() ? "" : " (" + layout + ")");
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
    if (!file.empty()) return "file:" + file.string();
    if (!cross.empty()) return "cross:" + cross.string();
    if (!cube_file.empty()) return "cube:" + cube_file.string();
    if (!equirect.empty()) return "equirect:" + equirect.string() + ":" + std::to_string(face_size);
    if (!faces.empty()) {
        std::string k = "faces";
        for (const auto& f : faces) k += ":" + f.string();
        return k;
    }
    std::string k = "generate:" + generator + ":" + layout + ":" + std::to_string(size) + ":" +
                    std::to_string(cells) + ":" + std::to_string(face_size);
    if (layout == "sphere")  // the sphere map depends on the camera's orientation
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) k += ":" + std::to_string(eye_to_world[c][r]);
    return k;
}

}  // namespace tamarin
