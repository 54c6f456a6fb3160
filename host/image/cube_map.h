// Environment-map conventions (cube map, equirectangular, sphere map), loading cube maps from
// face files, crosses and equirectangular images, and generating all three from one radiance
// function so the techniques can be compared fairly. Directions are double precision.
//
// Every image is stored top row first (as Image is) and uploaded to GL without flipping.
// Texel centres: column i ↔ (i + 0.5) / width, row j ↔ (j + 0.5) / height, turned into each
// map's coordinates as described below. A zero or non-finite direction counts as +Y throughout.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "image/image.h"

namespace tamarin {

// ---- Cube maps ---------------------------------------------------------------------------

// GL's face order (GL_TEXTURE_CUBE_MAP_POSITIVE_X + index).
enum class CubeFace { pos_x, neg_x, pos_y, neg_y, pos_z, neg_z };

// "+X", "-X", "+Y", "-Y", "+Z", "-Z" (ASCII), as used in messages; "?" outside 0 … 5.
const char* cube_face_name(int face);

struct CubeCoord {
    CubeFace face = CubeFace::pos_x;
    double s = 0.5;
    double t = 0.5;
};

// The OpenGL specification's cube-map table (OpenGL 4.6 §8.13, Cube Map Texture Selection):
//   major axis  face  sc    tc    ma
//   +rx         +X    −rz   −ry   rx
//   −rx         −X    +rz   −ry   rx
//   +ry         +Y    +rx   +rz   ry
//   −ry         −Y    +rx   −rz   ry
//   +rz         +Z    +rx   −ry   rz
//   −rz         −Z    −rx   −ry   rz
// s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2. Face images are stored top row first and
// uploaded unflipped, so image row j ↔ t = (j + 0.5) / N and column i ↔ s = (i + 0.5) / N:
// t grows downwards in the stored image.
//
// The unit direction for face coordinates (s, t) (not clamped to [0, 1]; a face index outside
// 0 … 5 is clamped into it).
glm::dvec3 cube_face_direction(int face, double s, double t);
inline glm::dvec3 cube_face_direction(CubeFace face, double s, double t) {
    return cube_face_direction(static_cast<int>(face), s, t);
}

// The face and (s, t) in [0, 1] GL samples for a direction (any length). The major axis is
// the coordinate of largest magnitude; the spec leaves ties to the implementation, and here
// x wins over y and y over z (the order Mesa's softpipe tests them in), with a zero coordinate
// counting as positive. At a tie the point lies on the shared edge of both faces, so only
// which face's edge texel is fetched depends on the rule.
CubeCoord direction_to_cube(glm::dvec3 dir);

// ---- Equirectangular (latitude-longitude) ---------------------------------------------------

// u = 0.5 + atan2(x, −z) / 2π (−Z in the middle, +X at u = 0.75, the seam at +Z), and
// v = acos(y) / π, v = 0 at the top row (+Y). For a direction straight up or down u is 0.5.
glm::dvec2 direction_to_equirect(glm::dvec3 dir);
glm::dvec3 equirect_direction(double u, double v);  // the inverse, a unit vector

// ---- Sphere map (classic OpenGL GL_SPHERE_MAP) ---------------------------------------------

// For an eye-space reflection vector R (normalised first): m = 2·sqrt(Rx² + Ry² + (Rz + 1)²),
// s = Rx / m + 0.5, t = Ry / m + 0.5, t = 0 at the BOTTOM of the image (GL), so stored row j
// ↔ t = 1 − (j + 0.5) / H. The centre is R = (0, 0, 1) (back towards the viewer); the whole rim
// is R = (0, 0, −1), which itself maps to (s, t) = (1, 0.5).
glm::dvec2 direction_to_sphere_map(glm::dvec3 eye_dir);
// The inverse: x = 2s − 1, y = 2t − 1, N = (x, y, sqrt(1 − x² − y²)),
// R = 2·N.z·N − (0, 0, 1).
// Points outside the unit disc are clamped to the rim, i.e. R = (0, 0, −1).
glm::dvec3 sphere_map_direction(double s, double t);

// ---- Cube images -------------------------------------------------------------------------

// Six square faces of one size, pixel type, encoding and channel count, in CubeFace order.
struct CubeImage {
    std::array<Image, 6> faces;
    int size() const { return faces[0].width; }
};

// Loads six face files (CubeFace order) with load_image. Faces must be square and of one
// size, pixel type and encoding; differing channel counts are widened to a common layout
// (grey → RGB, opaque alpha added). Errors name the face and file: the diagnostic's file is
// the offending face's path, and the message quotes file names, e.g.
// "face -Y 'ny.png' is 32x32 but face +X 'px.png' is 64x64".
Expected<CubeImage> load_cube_faces(const std::array<std::filesystem::path, 6>& files,
                                    const ImageLimits& limits = {});

// The faces of a single-file cube map (load_image's cube_strip: six N × N faces stacked, GL's
// order). An image that is not one is an error naming it: "'x.png' is not a cube map …".
Expected<CubeImage> cube_from_strip(const Image& strip, const std::string& display_name);

// Cross layouts, in blocks of N × N (all faces keep their stored orientation unless noted):
//   horizontal (4N × 3N):   . +Y .  .         vertical (3N × 4N):   . +Y .
//                          −X +Z +X −Z                             −X +Z +X
//                           . −Y .  .                               . −Y .
//                                                                   . −Z .   (rotated 180°)
// With the GL face directions above these are seamless: every pair of neighbouring blocks
// (and −Z's right edge with −X's left edge) shows continuous directions across the edge.
enum class CrossLayout { horizontal, vertical };

// Splits a cross into faces (the layout is told by the aspect ratio), keeping the image's
// pixel type, encoding and channels. display_name names the image in errors, e.g.
// "'x.png' is 500x300; a cube cross must be 4:3 (horizontal) or 3:4 (vertical)".
Expected<CubeImage> cube_from_cross(const Image& cross, const std::string& display_name);
// The inverse; blocks outside the cross are zero (transparent black).
Image make_cross(const CubeImage& cube, CrossLayout layout);

// Resamples a 2:1 equirectangular image into faces of face_size (1 … 8192) texels, with
// bilinear filtering (wrapping in u, clamped in v) at each face texel's centre, averaging
// ceil(width / 4·face_size)² evenly spread taps per texel when the source is finer than the
// faces. Faces keep the source's pixel type and encoding; u8 sRGB is filtered in linear space
// and re-encoded. Errors: "'x.exr' is 300x200; an equirectangular image must be 2:1".
Expected<CubeImage> cube_from_equirect(const Image& equirect, int face_size,
                                       const std::string& display_name);

// ---- Generators (RGBA f32, linear, alpha 1) ----------------------------------------------

using RadianceFn = std::function<glm::dvec3(const glm::dvec3&)>;

// Each texel is the mean of samples_per_axis² radiance samples on a regular grid over the
// texel (1 = the texel centre); samples_per_axis is clamped to 1 … 16, and a size ≤ 0 gives
// empty images.
CubeImage generate_cube(const RadianceFn& radiance, int size, int samples_per_axis = 2);

// width × width/2, point-sampled at texel centres unless samples_per_axis > 1.
Image generate_equirect(const RadianceFn& radiance, int width, int samples_per_axis = 1);

// The sphere map seen by a camera whose view rotation is eye_to_world (world direction =
// eye_to_world · R_eye). Samples outside the unit disc take the rim direction R = (0, 0, −1)
// (world: eye_to_world · (0, 0, −1)), so bilinear filtering at the rim pulls in no black.
Image generate_sphere_map(const RadianceFn& radiance, const glm::dmat3& eye_to_world, int size,
                          int samples_per_axis = 2);

}  // namespace tamarin
