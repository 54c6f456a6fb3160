// Finding a cube map's six face files by the names people give them: a folder (`cube =
// "sky/"`) or a pattern (`cube = "sky/env_*.png"`, `*` standing for the face's name). Pure: it
// matches names, the caller lists the folder and resolves the files.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/expected.h"

namespace tamarin {

// Each naming, as +X −X +Y −Y +Z −Z (GL's face order). right/left/top/bottom/front/back is the
// order LearnOpenGL and most skybox packs use for +X … −Z; rt/lf/up/dn/ft/bk is Irrlicht's.
struct CubeFaceNaming {
    const char* label;                // "posx/negx/…", for messages
    std::array<const char*, 6> names; // lower case
};
const std::vector<CubeFaceNaming>& cube_face_namings();

// Which of `files` (names in one folder, without the folder) are the six faces, in GL order.
// Without a pattern a file is a face when its stem (the name before the last '.') is the face's
// name or ends in it after '_', '-', '.' or ' ' ("sky_posx.png", "Skybox-Right.jpg"); with one
// (prefix + '*' + suffix) when the whole name is prefix + face name + suffix. Letter case is
// ignored. The naming with all six faces is used; the error names what is missing ("no -Z face
// (negz)") or doubled, with `where` (the folder or pattern as written) in the message.
Expected<std::array<std::string, 6>> match_cube_faces(const std::vector<std::string>& files,
                                                      const std::string& pattern,
                                                      const std::string& where);

}  // namespace tamarin
