#include "manifest/cube_face_names.h"

#include <algorithm>
#include <cctype>

namespace tamarin {
namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

const char* k_face_labels[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

bool names_face(const std::string& file, const std::string& face, const std::string& prefix,
                const std::string& suffix, bool patterned) {
    if (patterned) return file == prefix + face + suffix;
    const std::size_t dot = file.rfind('.');
    const std::string stem = dot == std::string::npos || dot == 0 ? file : file.substr(0, dot);
    if (stem == face) return true;
    if (stem.size() <= face.size() || stem.compare(stem.size() - face.size(), face.size(), face) != 0)
        return false;
    const char before = stem[stem.size() - face.size() - 1];
    return before == '_' || before == '-' || before == '.' || before == ' ';
}

}  // namespace

const std::vector<CubeFaceNaming>& cube_face_namings() {
    static const std::vector<CubeFaceNaming> namings = {
        {"posx/negx/posy/negy/posz/negz", {"posx", "negx", "posy", "negy", "posz", "negz"}},
        {"px/nx/py/ny/pz/nz", {"px", "nx", "py", "ny", "pz", "nz"}},
        {"+x/-x/+y/-y/+z/-z", {"+x", "-x", "+y", "-y", "+z", "-z"}},
        {"right/left/top/bottom/front/back", {"right", "left", "top", "bottom", "front", "back"}},
        {"rt/lf/up/dn/ft/bk", {"rt", "lf", "up", "dn", "ft", "bk"}},
    };
    return namings;
}

Expected<std::array<std::string, 6>> match_cube_faces(const std::vector<std::string>& files,
                                                      const std::string& pattern,
                                                      const std::string& where) {
    const std::size_t star = pattern.find('*');
    const bool patterned = star != std::string::npos;
    const std::string prefix = patterned ? lower(pattern.substr(0, star)) : "";
    const std::string suffix = patterned ? lower(pattern.substr(star + 1)) : "";
    std::vector<std::string> sorted = files;
    std::sort(sorted.begin(), sorted.end());  // messages and choices independent of listing order

    struct Match {
        const CubeFaceNaming* naming;
        std::array<std::vector<std::string>, 6> found;
        int faces = 0;
    };
    std::vector<Match> matches;
    for (const auto& naming : cube_face_namings()) {
        Match m{&naming, {}, 0};
        for (int f = 0; f < 6; ++f) {
            for (const auto& file : sorted)
                if (names_face(lower(file), naming.names[f], prefix, suffix, patterned)) m.found[f].push_back(file);
            if (!m.found[f].empty()) ++m.faces;
        }
        if (m.faces > 0) matches.push_back(std::move(m));
    }
    std::string all;
    for (const auto& naming : cube_face_namings()) all += (all.empty() ? "" : ", ") + std::string(naming.label);
    if (matches.empty())
        return Diagnostic::error("no cube-map faces in " + where + ": expected six files named by one of " + all +
                                 (patterned ? " in place of '*'" : " (e.g. 'sky_posx.png')"));
    const auto complete = std::find_if(matches.begin(), matches.end(), [](const Match& m) { return m.faces == 6; });
    const Match& best = complete != matches.end()
                            ? *complete
                            : *std::max_element(matches.begin(), matches.end(),
                                                [](const Match& a, const Match& b) { return a.faces < b.faces; });
    std::array<std::string, 6> faces;
    std::string missing;
    for (int f = 0; f < 6; ++f) {
        const auto& found = best.found[f];
        if (found.size() > 1)
            return Diagnostic::error("two files for cube face " + std::string(k_face_labels[f]) + " in " + where + ": '" +
                                     found[0] + "' and '" + found[1] + "'; keep one");
        if (found.empty())
            missing += std::string(missing.empty() ? "" : ", ") + k_face_labels[f] + " (" + best.naming->names[f] + ")";
        else
            faces[f] = found[0];
    }
    if (!missing.empty())
        return Diagnostic::error(where + " has cube faces named " + best.naming->label + " but no face " + missing);
    return faces;
}

}  // namespace tamarin
