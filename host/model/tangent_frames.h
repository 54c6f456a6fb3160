// Per-vertex tangent frames from texture coordinates, in the manner of MikkTSpace: each
// triangle's dP/du is projected into the tangent plane of each of its corners' normals and
// accumulated weighted by the corner's angle, so the result does not depend on how a surface
// was cut into triangles; the bitangent sum gives the handedness. No Assimp here, so that the
// generation is testable on its own.
#pragma once

#include "scene/mesh.h"

namespace tamarin {

// Fills every vertex's tangent: xyz unit and perpendicular to the normal, w = +1 where
// (t, b, n) with b = dP/dv is right-handed and −1 where the texture is mirrored. A vertex whose
// triangles have no usable texture-coordinate gradient (all degenerate in uv) gets some unit
// vector perpendicular to its normal and w = +1. Normals must be unit length already.
void generate_tangents(Mesh& mesh);

// Area- and angle-weighted smooth normals: corners that share a position share a normal, so
// texture seams do not show as creases. Degenerate triangles contribute nothing; a vertex
// that gets nothing is given +Y.
void generate_normals(Mesh& mesh);

}  // namespace tamarin
