// Generated tangent frames against analytic ones: the built-in meshes know their exact
// tangents, so generating them again from positions, normals and texture coordinates alone
// must give the same directions and handedness.
#include <gtest/gtest.h>

#include <cmath>

#include "model/tangent_frames.h"
#include "scene/mesh.h"

namespace tamarin {
namespace {

MeshDesc sphere(int segments, int rings) {
    MeshDesc d;
    d.kind = MeshKind::uv_sphere;
    d.segments = segments;
    d.rings = rings;
    return d;
}

// In double and through atan2: acos of a float dot product near 1 cannot see below 3e-4 rad.
double angle_between(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 x(a), y(b);
    return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
}

TEST(TangentFrames, GeneratedSphereTangentsMatchTheAnalyticOnes) {
    const Mesh analytic = build_mesh(sphere(48, 24));
    Mesh generated = analytic;
    for (auto& v : generated.vertices) v.tangent = glm::vec4(0.0f);
    generate_tangents(generated);
    double worst = 0.0;
    for (std::size_t i = 0; i < analytic.vertices.size(); ++i) {
        const auto& a = analytic.vertices[i];
        const auto& g = generated.vertices[i];
        worst = std::max(worst, angle_between(glm::vec3(a.tangent), glm::vec3(g.tangent)));
        EXPECT_EQ(g.tangent.w, 1.0f) << "vertex " << i;
        EXPECT_NEAR(glm::dot(glm::vec3(g.tangent), g.normal), 0.0f, 1e-5f) << "vertex " << i;
    }
    // Left and right neighbours' chords straddle the true tangent symmetrically, with equal
    // corner-angle weights, so the sum is exact up to float rounding (measured 3.7e-7 rad); at
    // the poles each vertex has one triangle whose chord is the tangent at the segment's
    // middle, as built; across the u = 0 / u = 1 seam the two copies pool their sums. A seam
    // copy that saw one side only would be half a step (0.065 rad) off.
    EXPECT_LT(worst, 1e-5) << "worst angle " << worst << " rad";
}

TEST(TangentFrames, MirroredTextureGivesNegativeHandedness) {
    MeshDesc d;
    d.kind = MeshKind::plane;
    d.segments = 4;
    Mesh plane = build_mesh(d);
    for (auto& v : plane.vertices) v.texcoord.x = 1.0f - v.texcoord.x;  // u now runs along −X
    generate_tangents(plane);
    for (const auto& v : plane.vertices) {
        EXPECT_NEAR(v.tangent.x, -1.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, -1.0f);
    }
}

TEST(TangentFrames, SmoothNormalsIgnoreTextureSeams) {
    const Mesh analytic = build_mesh(sphere(32, 16));
    Mesh generated = analytic;
    for (auto& v : generated.vertices) v.normal = glm::vec3(0.0f);
    generate_normals(generated);
    double worst = 0.0;
    for (std::size_t i = 0; i < analytic.vertices.size(); ++i)
        worst = std::max(worst, angle_between(analytic.vertices[i].normal, generated.vertices[i].normal));
    // A tessellated sphere's averaged normal leans towards the bigger neighbouring faces by a
    // fraction of the 11.25° step; the seam's duplicated vertices get the same normal as a
    // non-seam column would (a seam crease would be off by half a step or more).
    EXPECT_LT(worst, 0.02) << "worst angle " << worst << " rad";
}

}  // namespace
}  // namespace tamarin
