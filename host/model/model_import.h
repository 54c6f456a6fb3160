// Models from files (OBJ, 3DS, PLY, glTF 2.0, X, DAE, STL … whatever Assimp reads) as a scene
// Mesh. The only Assimp user. Every problem is an error naming the file; nothing the file
// says is trusted before it has been checked (counts are capped before anything is allocated
// for them, positions must be finite).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/diagnostic.h"
#include "core/expected.h"
#include "scene/mesh.h"
#include "workspace/workspace.h"

namespace tamarin {

// Caps that keep a hostile or mistaken file (a header claiming 50 M triangles) from taking the
// machine's memory: checked on the file size first, then on every count the file declares.
inline constexpr std::uintmax_t k_max_model_file_bytes = 512ull << 20;
inline constexpr std::size_t k_max_model_vertices = 16u << 20;
inline constexpr std::size_t k_max_model_triangles = 16u << 20;

struct ImportedModel {
    Mesh mesh;
    Diagnostics notes;       // warnings: what was generated because the file lacked it
    glm::dvec3 centre{0.0};  // bounding sphere of the mesh as returned (after `normalize`)
    double radius = 1.0;
};

// Reads `desc.file` (which must be set): every mesh of the file merged with its node
// transforms, or the one mesh or node named `desc.select`. Triangles only (points and lines
// are dropped with a warning). Missing normals are generated smooth, missing texture
// coordinates by a spherical projection about the centre, missing tangents from the texture
// coordinates (tangent_frames.h). Vertex colours (the first set) become Mesh::colors, a second
// texture-coordinate set Mesh::texcoords1. Positions are as the file stores them: a 3DS file is
// not turned from Z-up (RenderMonkey's .3ds models are Y-up, and it drew them as stored).
Expected<ImportedModel> import_model(const MeshDesc& desc);

}  // namespace tamarin
