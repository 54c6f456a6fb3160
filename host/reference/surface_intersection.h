// Rays against the analytic surfaces the built-in meshes are tessellated from (scene/mesh.h),
// in double precision: the exact position, normal, tangent and texture coordinates a pixel
// SHOULD see, for the reference renderer.
//
// Conventions (the same as GL's rasteriser with the host's default state):
// - A camera ray starts on the near plane and ends on the far plane (max_distance), so depth
//   clipping matches GL's at both planes.
// - Facing is GL's: a crossing is front-facing when its triangle would wind counter-clockwise
//   on screen, i.e. when dot(ray, outward normal) < 0 for a model matrix with det > 0 and > 0
//   for a mirroring one (det < 0 reverses the winding). Edge-on crossings (dot = 0, a tangent
//   ray) are neither: zero-area triangles draw nothing. With FaceCull::back (the host's
//   default) the first front-facing crossing along the ray is the hit.
// - The normal is the analytic OUTWARD normal whatever the facing (the vertex normals are
//   outward and shaders see them so): normalize(inverse-transpose(model) · object normal).
#pragma once

#include <limits>
#include <optional>

#include <glm/glm.hpp>

#include "workspace/workspace.h"

namespace tamarin {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};  // world space; normalised by intersect_surface
    // Crossings farther than this (along the normalised direction) are clipped away.
    double max_distance = std::numeric_limits<double>::infinity();
};

struct SurfaceHit {
    double distance = 0.0;            // along the ray's normalised direction, from its origin
    glm::dvec3 position{0.0};         // world
    glm::dvec3 normal{0.0, 1.0, 0.0}; // world, unit, analytic and outward
    glm::dvec3 object_position{0.0};  // on the analytic surface (projected onto it exactly)
    glm::dvec3 object_normal{0.0, 1.0, 0.0};
    // World xyz = normalize(mat3(model) · object tangent); w is the mesh's handedness (+1
    // everywhere), left as the vertex attribute carries it even under a mirroring model.
    glm::dvec4 tangent{1.0, 0.0, 0.0, 1.0};
    // The mesh's parameterisation (scene/mesh.h). Periodic coordinates (sphere and torus u,
    // torus v) are reported in [0, 1): the mesh's duplicated seam vertex with u = 1 is u = 0
    // here. At the sphere's poles u is that of φ = atan2(x, z), which is 0 exactly on the axis.
    glm::dvec2 texcoord{0.0};
    bool front_facing = true;         // GL's gl_FrontFacing for this crossing
};

enum class FaceCull { back, front, none };

// The primary ray through the continuous pixel position `pixel` of a width × height image
// ((0, 0) is the top-left corner of the top-left pixel, row 0 is the TOP): the near- and
// far-plane points are unprojected with inverse(projection · view).
Ray camera_ray_at(const glm::dmat4& view, const glm::dmat4& projection, glm::dvec2 pixel,
                  int width, int height);

// Through the centre (x + 0.5, y + 0.5) of pixel (x, y).
Ray camera_ray(const glm::dmat4& view, const glm::dmat4& projection, int x, int y, int width,
               int height);

// The first crossing of the mesh's analytic surface (radii clamped as build_mesh does) along
// the ray, in (0, max_distance], that `cull` keeps; std::nullopt when there is none, when the
// ray is degenerate, or when the model matrix is singular (a flattened mesh draws nothing).
// Surfaces: uv_sphere |p| = r; plane y = 0 within [−r, r]² (one-sided, outward +Y); cube
// [−r, r]³ (slab method; on an edge or corner the face whose slab is entered last wins, and
// among ties x before y before z); torus (ρ − R)² + y² = r² with ρ = sqrt(x² + z²): the
// quartic is solved on the ray's stretch inside the bounding sphere, its real roots isolated
// exactly by recursing on the derivatives (each monotone piece holds at most one root) and
// refined by safeguarded Newton-bisection to machine precision, so close root pairs near a
// grazing ray are neither missed nor produced as NaN.
std::optional<SurfaceHit> intersect_surface(const MeshDesc& mesh, const glm::dmat4& model,
                                            const Ray& ray, FaceCull cull = FaceCull::back);

}  // namespace tamarin
