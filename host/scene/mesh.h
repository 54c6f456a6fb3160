// Built-in meshes. Positions, normals, tangents and texture coordinates come from the analytic
// surface (never from averaging face normals), so the reference renderer can match them.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "workspace/workspace.h"

namespace tamarin {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;     // unit length
    glm::vec4 tangent;    // xyz unit, along +u; w = ±1 handedness (bitangent = w · cross(n, t))
    glm::vec2 texcoord;   // u right, v up, in [0, 1]
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // triangle list, counter-clockwise front faces
};

// plane: XZ plane facing +Y, side 2·radius, segments × segments cells.
// cube: side 2·radius, four vertices per face (sharp normals).
// uv_sphere: segments around Y, rings pole to pole; a seam column is duplicated at u = 0 and 1
//            and each pole has one vertex per segment (u at the segment's middle).
// torus: major radius around Y, minor_radius tube; segments × rings.
// Counts below 3 (rings below 2) or non-positive radii are clamped to the smallest valid mesh.
Mesh build_mesh(const MeshDesc& desc);

}  // namespace tamarin
