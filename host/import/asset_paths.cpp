#include "import/asset_paths.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/file_access.h"
#include "image/image.h"
#include "model/model_import.h"

namespace fs = std::filesystem;

namespace tamarin::import {

namespace {

std::string lower(std::string text) {
    for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::vector<std::string> split(const std::string& path) {
    std::vector<std::string> parts;
    std::string part;
    for (char c : path) {
        if (c == '/') {
            parts.push_back(part);
            part.clear();
        } else {
            part += c;
        }
    }
    parts.push_back(part);
    return parts;
}

// `relative` under `base`, each component taken as written when it exists, else the one entry
// of the folder that matches it ignoring case. Never leaves `base` through "..": a project's
// "..\textures" means the folder above the project, which the caller passes as part of base.
std::optional<fs::path> find_ignoring_case(const fs::path& base, const std::string& relative) {
    fs::path at = base;
    for (const auto& part : split(relative)) {
        if (part.empty() || part == ".") continue;
        if (part == "..") {
            at = at.parent_path();
            continue;
        }
        std::error_code error;
        if (fs::exists(at / part, error)) {
            at /= part;
            continue;
        }
        std::optional<fs::path> match;
        for (const auto& entry : fs::directory_iterator(at, error)) {
            if (lower(entry.path().filename().string()) == lower(part)) {
                match = entry.path();
                break;
            }
        }
        if (!match) return std::nullopt;
        at = *match;
    }
    std::error_code error;
    if (!fs::is_regular_file(at, error)) return std::nullopt;
    return fs::weakly_canonical(at, error);
}

}  // namespace

std::string normalise_windows_path(const std::string& written) {
    std::string path = written;
    std::replace(path.begin(), path.end(), '\\', '/');
    bool absolute = false;
    if (path.size() >= 2 && std::isalpha(static_cast<unsigned char>(path[0])) && path[1] == ':') {
        path.erase(0, 2);
        absolute = true;
    }
    if (!path.empty() && path[0] == '/') absolute = true;
    std::vector<std::string> kept;
    for (const auto& part : split(path)) {
        if (part.empty() || part == ".") continue;
        if (part == ".." && !kept.empty() && kept.back() != "..") {
            kept.pop_back();
        } else if (part == ".." && absolute) {
            continue;  // above the root is the root
        } else {
            kept.push_back(part);
        }
    }
    std::string out = absolute ? "/" : "";
    for (std::size_t i = 0; i < kept.size(); ++i) out += (i ? "/" : "") + kept[i];
    return out;
}

std::string render_monkey_media_part(const std::string& normalised) {
    auto parts = split(normalised);
    for (std::size_t i = parts.size(); i-- > 0;) {
        if (lower(parts[i]) != "media") continue;
        std::string rest;
        for (std::size_t j = i + 1; j < parts.size(); ++j) rest += (rest.empty() ? "" : "/") + parts[j];
        return rest;
    }
    return {};
}

namespace {

bool inside_roots(const fs::path& file, const AssetSearch& search) {
    std::vector<fs::path> roots = search.roots;
    if (roots.empty()) {
        roots.push_back(search.project_folder);
        if (search.media) roots.push_back(*search.media);
    }
    std::error_code error;
    for (const auto& root : roots)
        if (is_within(file, fs::weakly_canonical(root, error))) return true;
    return false;
}

FoundAsset find_unconfined(const std::string& written, const AssetSearch& search);

}  // namespace

FoundAsset find_asset(const std::string& written, const AssetSearch& search) {
    FoundAsset found = find_unconfined(written, search);
    if (found.file && !inside_roots(*found.file, search)) {
        found.outside = found.file;
        found.file.reset();
    }
    return found;
}

namespace {

FoundAsset find_unconfined(const std::string& written, const AssetSearch& search) {
    FoundAsset found;
    found.written = written;
    found.normalised = normalise_windows_path(written);
    if (found.normalised.empty()) return found;

    bool absolute = found.normalised.front() == '/';
    if (!absolute) {
        found.tried.push_back(search.project_folder / found.normalised);
        if (auto file = find_ignoring_case(search.project_folder, found.normalised)) {
            found.file = file;
            return found;
        }
        // Shader Designer projects often name textures by their file name only.
        auto name = fs::path(found.normalised).filename().string();
        if (name != found.normalised) {
            found.tried.push_back(search.project_folder / name);
            if (auto file = find_ignoring_case(search.project_folder, name)) {
                found.file = file;
                return found;
            }
        }
    }
    if (!search.media) return found;
    auto look_in_media = [&](const std::string& relative) {
        found.tried.push_back(*search.media / relative);
        if (auto file = find_ignoring_case(*search.media, relative)) found.file = file;
        return found.file.has_value();
    };
    auto media_part = render_monkey_media_part(found.normalised);
    if (!media_part.empty() && look_in_media(media_part)) return found;
    // Any other path ("..\Textures\Earth.jpg", "C:\Work\Models\Teapot.3ds") was written for
    // a folder layout that is gone: its trailing components are looked up under the media
    // folder, longest first ("Textures/Earth.jpg", then "Earth.jpg").
    auto parts = split(found.normalised);
    for (std::size_t first = 0; first < parts.size(); ++first) {
        if (parts[first].empty() || parts[first] == "..") continue;
        std::string suffix;
        for (std::size_t j = first; j < parts.size(); ++j) suffix += (suffix.empty() ? "" : "/") + parts[j];
        if (suffix == media_part) continue;
        if (look_in_media(suffix)) return found;
    }
    return found;
}

}  // namespace

std::string plain(std::string name) {
    for (char& c : name)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) c = '_';
    return name;
}

std::string copyable(const fs::path& file, bool model) {
    static const std::set<std::string> images{".png", ".jpg", ".jpeg", ".tga", ".bmp", ".dds", ".hdr", ".exr",
                                              ".tif", ".tiff", ".gif", ".psd", ".ppm", ".pgm", ".pnm", ".pic"};
    static const std::set<std::string> models{".3ds", ".obj", ".x", ".fbx", ".off", ".ply", ".gltf", ".glb", ".dae",
                                              ".stl", ".lwo", ".ms3d", ".md2", ".md3", ".ase", ".ac", ".nff", ".raw"};
    std::string extension = file.extension().string();
    for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!(model ? models : images).contains(extension))
        return "'" + file.extension().string() + "' is not " + (model ? "a model" : "an image") + " type Tamarin reads";
    const std::uint64_t limit = model ? k_max_model_file_bytes : ImageLimits{}.max_file_bytes;
    auto readable = check_readable_file(file, FileLimits{limit, {}});
    if (!readable) return readable.error().message;
    return "";
}

}  // namespace tamarin::import
