#include "scene/mesh.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace tamarin {
namespace {

struct Case {
    std::string name;
    MeshDesc desc;
};

MeshDesc desc_of(MeshKind kind, int segments, int rings, double radius = 1.0,
                 double minor_radius = 0.35) {
    MeshDesc d;
    d.kind = kind;
    d.segments = segments;
    d.rings = rings;
    d.radius = radius;
    d.minor_radius = minor_radius;
    return d;
}

// Coarse and fine versions of every mesh, with non-unit radii so scale bugs show.
std::vector<Case> all_cases() {
    return {
        {"plane_3", desc_of(MeshKind::plane, 3, 0, 2.0)},
        {"plane_16", desc_of(MeshKind::plane, 16, 0, 0.5)},
        {"cube", desc_of(MeshKind::cube, 8, 8, 1.5)},
        {"sphere_3x2", desc_of(MeshKind::uv_sphere, 3, 2, 2.0)},
        {"sphere_8x5", desc_of(MeshKind::uv_sphere, 8, 5, 1.0)},
        {"sphere_64x32", desc_of(MeshKind::uv_sphere, 64, 32, 3.0)},
        {"torus_3x3", desc_of(MeshKind::torus, 3, 3, 1.0, 0.35)},
        {"torus_6x5", desc_of(MeshKind::torus, 6, 5, 1.0, 0.35)},
        {"torus_48x24", desc_of(MeshKind::torus, 48, 24, 2.0, 0.5)},
    };
}

glm::dvec3 d3(const glm::vec3& v) { return glm::dvec3(v); }

// dP/du and dP/dv of a triangle from its positions and texcoords; false when degenerate in uv.
bool triangle_gradients(const Vertex& a, const Vertex& b, const Vertex& c, glm::dvec3& dp_du,
                        glm::dvec3& dp_dv, double& uv_area2) {
    const glm::dvec3 e1 = d3(b.position) - d3(a.position);
    const glm::dvec3 e2 = d3(c.position) - d3(a.position);
    const glm::dvec2 t1 = glm::dvec2(b.texcoord) - glm::dvec2(a.texcoord);
    const glm::dvec2 t2 = glm::dvec2(c.texcoord) - glm::dvec2(a.texcoord);
    uv_area2 = t1.x * t2.y - t2.x * t1.y;
    if (std::abs(uv_area2) < 1e-12) return false;
    dp_du = (e1 * t2.y - e2 * t1.y) / uv_area2;
    dp_dv = (e2 * t1.x - e1 * t2.x) / uv_area2;
    return true;
}

TEST(SceneMesh, CountsPerKind) {
    const Mesh plane = build_mesh(desc_of(MeshKind::plane, 4, 0));
    EXPECT_EQ(plane.vertices.size(), 25u);
    EXPECT_EQ(plane.indices.size(), 3u * 32u);

    const Mesh cube = build_mesh(desc_of(MeshKind::cube, 64, 32));
    EXPECT_EQ(cube.vertices.size(), 24u);
    EXPECT_EQ(cube.indices.size(), 3u * 12u);

    // (rings − 1) rings of segments + 1 vertices, plus one pole vertex per segment at each end.
    const Mesh sphere = build_mesh(desc_of(MeshKind::uv_sphere, 8, 5));
    EXPECT_EQ(sphere.vertices.size(), 4u * 9u + 2u * 8u);
    EXPECT_EQ(sphere.indices.size(), 3u * 2u * 8u * 4u);

    const Mesh torus = build_mesh(desc_of(MeshKind::torus, 8, 6));
    EXPECT_EQ(torus.vertices.size(), 9u * 7u);
    EXPECT_EQ(torus.indices.size(), 3u * 2u * 8u * 6u);
}

TEST(SceneMesh, IndicesAndAttributesAreValid) {
    for (const Case& c : all_cases()) {
        SCOPED_TRACE(c.name);
        const Mesh m = build_mesh(c.desc);
        ASSERT_FALSE(m.vertices.empty());
        ASSERT_EQ(m.indices.size() % 3, 0u);
        for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
        for (const Vertex& v : m.vertices) {
            for (int k = 0; k < 3; ++k) {
                ASSERT_TRUE(std::isfinite(v.position[k]));
                ASSERT_TRUE(std::isfinite(v.normal[k]));
                ASSERT_TRUE(std::isfinite(v.tangent[k]));
            }
            EXPECT_NEAR(glm::length(d3(v.normal)), 1.0, 1e-6);
            EXPECT_NEAR(glm::length(d3(glm::vec3(v.tangent))), 1.0, 1e-6);
            EXPECT_NEAR(glm::dot(d3(v.normal), d3(glm::vec3(v.tangent))), 0.0, 1e-6);
            EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f) << v.tangent.w;
            EXPECT_GE(v.texcoord.x, 0.0f);
            EXPECT_LE(v.texcoord.x, 1.0f);
            EXPECT_GE(v.texcoord.y, 0.0f);
            EXPECT_LE(v.texcoord.y, 1.0f);
        }
    }
}

// Counter-clockwise seen from outside: the geometric normal agrees with the vertex normals.
TEST(SceneMesh, WindingMatchesNormals) {
    for (const Case& c : all_cases()) {
        SCOPED_TRACE(c.name);
        const Mesh m = build_mesh(c.desc);
        int checked = 0;
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const Vertex& a = m.vertices[m.indices[t]];
            const Vertex& b = m.vertices[m.indices[t + 1]];
            const Vertex& v = m.vertices[m.indices[t + 2]];
            const glm::dvec3 g =
                glm::cross(d3(b.position) - d3(a.position), d3(v.position) - d3(a.position));
            if (glm::length(g) < 1e-12) continue;  // zero-area triangles have no facing
            ++checked;
            const glm::dvec3 gn = glm::normalize(g);
            for (const Vertex* p : {&a, &b, &v}) EXPECT_GT(glm::dot(gn, d3(p->normal)), 0.0);
        }
        EXPECT_EQ(checked * 3, static_cast<int>(m.indices.size()));  // none is degenerate
    }
}

// t follows +u and w · cross(n, t) follows +v, triangle by triangle; texcoords are CCW too.
TEST(SceneMesh, TangentFrameFollowsTexcoords) {
    for (const Case& c : all_cases()) {
        SCOPED_TRACE(c.name);
        // A tube of three flat facets is too coarse for a triangle's uv gradient to approximate
        // the surface derivative at its corners (they differ by up to 120°).
        if (c.name == "torus_3x3") continue;
        const Mesh m = build_mesh(c.desc);
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const Vertex* tri[3] = {&m.vertices[m.indices[t]], &m.vertices[m.indices[t + 1]],
                                    &m.vertices[m.indices[t + 2]]};
            glm::dvec3 dp_du, dp_dv;
            double area2 = 0.0;
            ASSERT_TRUE(triangle_gradients(*tri[0], *tri[1], *tri[2], dp_du, dp_dv, area2));
            EXPECT_GT(area2, 0.0) << "triangle " << t / 3 << " is clockwise in uv";
            for (const Vertex* p : tri) {
                const glm::dvec3 n = d3(p->normal);
                const glm::dvec3 tangent = d3(glm::vec3(p->tangent));
                const glm::dvec3 bitangent = static_cast<double>(p->tangent.w) *
                                             glm::cross(n, tangent);
                EXPECT_GT(glm::dot(tangent, glm::normalize(dp_du)), 0.3);
                EXPECT_GT(glm::dot(bitangent, glm::normalize(dp_dv)), 0.3);
            }
        }
    }
}

TEST(SceneMesh, PlaneOrientation) {
    const double r = 2.0;
    const Mesh m = build_mesh(desc_of(MeshKind::plane, 5, 0, r));
    for (const Vertex& v : m.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
        EXPECT_EQ(v.tangent, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
        EXPECT_EQ(v.position.y, 0.0f);
        EXPECT_NEAR(v.texcoord.x, (v.position.x + r) / (2.0 * r), 1e-6);
        EXPECT_NEAR(v.texcoord.y, (r - v.position.z) / (2.0 * r), 1e-6);
        EXPECT_LE(std::abs(v.position.x), r + 1e-6);
        EXPECT_LE(std::abs(v.position.z), r + 1e-6);
    }
}

TEST(SceneMesh, CubeFacesAreUprightFromOutside) {
    const double r = 1.5;
    const Mesh m = build_mesh(desc_of(MeshKind::cube, 1, 1, r));
    ASSERT_EQ(m.indices.size(), 36u);
    int faces_seen[6] = {};
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const Vertex& a = m.vertices[m.indices[t]];
        const glm::dvec3 n = d3(a.normal);
        // Face normals are the six axes; every vertex lies on its face's plane.
        const int axis = std::abs(n.x) > 0.5 ? 0 : std::abs(n.y) > 0.5 ? 1 : 2;
        EXPECT_NEAR(std::abs(n[axis]), 1.0, 0.0);
        faces_seen[2 * axis + (n[axis] < 0 ? 1 : 0)]++;
        for (std::size_t k = 0; k < 3; ++k) {
            const Vertex& v = m.vertices[m.indices[t + k]];
            EXPECT_EQ(d3(v.normal), n);
            EXPECT_NEAR(glm::dot(d3(v.position), n), r, 1e-6);
            for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(v.position[i]), r + 1e-6);
        }
        glm::dvec3 dp_du, dp_dv;
        double area2 = 0.0;
        ASSERT_TRUE(triangle_gradients(a, m.vertices[m.indices[t + 1]],
                                       m.vertices[m.indices[t + 2]], dp_du, dp_dv, area2));
        // Texcoords span the face: [0,1] over side 2r.
        EXPECT_NEAR(glm::length(dp_du), 2.0 * r, 1e-5);
        EXPECT_NEAR(glm::length(dp_dv), 2.0 * r, 1e-5);
        const glm::dvec3 u_dir = glm::normalize(dp_du), v_dir = glm::normalize(dp_dv);
        if (axis != 1) {
            EXPECT_NEAR(v_dir.y, 1.0, 1e-6);  // side faces: v up
        } else {
            EXPECT_NEAR(u_dir.x, 1.0, 1e-6);  // top and bottom: u along +X
            EXPECT_NEAR(v_dir.z, n.y > 0 ? -1.0 : 1.0, 1e-6);
        }
        // Upright from outside: right × up points at the viewer.
        EXPECT_NEAR(glm::dot(glm::cross(u_dir, v_dir), n), 1.0, 1e-6);
    }
    for (int f : faces_seen) EXPECT_EQ(f, 2);
}

TEST(SceneMesh, SphereMatchesAnalyticSurface) {
    const double r = 3.0;
    const int segments = 16, rings = 9;
    const Mesh m = build_mesh(desc_of(MeshKind::uv_sphere, segments, rings, r));
    const double pi = std::numbers::pi;
    for (const Vertex& v : m.vertices) {
        const glm::dvec3 p = d3(v.position), n = d3(v.normal);
        EXPECT_NEAR(glm::length(n - p / r), 0.0, 1e-6);
        // v = 1 − θ / π, θ from +Y.
        EXPECT_NEAR(v.texcoord.y, 1.0 - std::acos(std::clamp(p.y / r, -1.0, 1.0)) / pi, 1e-6);
        // The tangent is horizontal, along +φ: (cos φ, 0, −sin φ) for φ = 2π u.
        const double phi = 2.0 * pi * v.texcoord.x;
        EXPECT_NEAR(glm::length(d3(glm::vec3(v.tangent)) -
                                glm::dvec3(std::cos(phi), 0.0, -std::sin(phi))),
                    0.0, 1e-6);
        if (std::abs(p.y) < r - 1e-6) {
            // φ from +Z towards +X: the point's longitude is u.
            const glm::dvec3 expected =
                glm::dvec3(std::sin(phi), 0.0, std::cos(phi)) * std::sqrt(r * r - p.y * p.y);
            EXPECT_NEAR(glm::length(glm::dvec3(p.x, 0.0, p.z) - expected), 0.0, 1e-5);
        }
    }
}

TEST(SceneMesh, SpherePoles) {
    const int segments = 7;
    const Mesh m = build_mesh(desc_of(MeshKind::uv_sphere, segments, 4, 2.0));
    std::vector<float> north_u, south_u;
    for (const Vertex& v : m.vertices) {
        if (v.texcoord.y == 1.0f) {
            EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
            EXPECT_EQ(v.position, glm::vec3(0.0f, 2.0f, 0.0f));
            north_u.push_back(v.texcoord.x);
        } else if (v.texcoord.y == 0.0f) {
            EXPECT_EQ(v.normal, glm::vec3(0.0f, -1.0f, 0.0f));
            EXPECT_EQ(v.position, glm::vec3(0.0f, -2.0f, 0.0f));
            south_u.push_back(v.texcoord.x);
        }
        EXPECT_NEAR(glm::length(d3(glm::vec3(v.tangent))), 1.0, 1e-6);
    }
    ASSERT_EQ(north_u.size(), static_cast<std::size_t>(segments));
    ASSERT_EQ(south_u.size(), static_cast<std::size_t>(segments));
    for (int i = 0; i < segments; ++i) {
        EXPECT_NEAR(north_u[static_cast<std::size_t>(i)], (i + 0.5) / segments, 1e-7);
        EXPECT_NEAR(south_u[static_cast<std::size_t>(i)], (i + 0.5) / segments, 1e-7);
    }
}

// Vertices with u = 0 and u = 1 (and v = 0 / 1 on the torus) must coincide exactly so the
// seam has no crack.
TEST(SceneMesh, SeamsCoincide) {
    const Mesh sphere = build_mesh(desc_of(MeshKind::uv_sphere, 12, 6, 1.7));
    int sphere_pairs = 0;
    for (const Vertex& a : sphere.vertices) {
        if (a.texcoord.x != 0.0f) continue;
        for (const Vertex& b : sphere.vertices) {
            if (b.texcoord.x == 1.0f && b.texcoord.y == a.texcoord.y) {
                EXPECT_EQ(a.position, b.position);
                EXPECT_EQ(a.normal, b.normal);
                EXPECT_EQ(a.tangent, b.tangent);
                ++sphere_pairs;
            }
        }
    }
    EXPECT_EQ(sphere_pairs, 5);

    const int segments = 10, rings = 6;
    const Mesh torus = build_mesh(desc_of(MeshKind::torus, segments, rings, 2.0, 0.5));
    const auto at = [&](int i, int j) -> const Vertex& {
        return torus.vertices[static_cast<std::size_t>(j * (segments + 1) + i)];
    };
    for (int j = 0; j <= rings; ++j) {
        EXPECT_EQ(at(0, j).texcoord.x, 0.0f);
        EXPECT_EQ(at(segments, j).texcoord.x, 1.0f);
        EXPECT_EQ(at(0, j).position, at(segments, j).position);
        EXPECT_EQ(at(0, j).normal, at(segments, j).normal);
    }
    for (int i = 0; i <= segments; ++i) {
        EXPECT_EQ(at(i, 0).texcoord.y, 0.0f);
        EXPECT_EQ(at(i, rings).texcoord.y, 1.0f);
        EXPECT_EQ(at(i, 0).position, at(i, rings).position);
        EXPECT_EQ(at(i, 0).normal, at(i, rings).normal);
    }
}

TEST(SceneMesh, TorusMatchesAnalyticSurface) {
    const double major = 2.0, minor = 0.5;
    const Mesh m = build_mesh(desc_of(MeshKind::torus, 24, 12, major, minor));
    const double pi = std::numbers::pi;
    for (const Vertex& v : m.vertices) {
        const glm::dvec3 p = d3(v.position);
        const glm::dvec3 centre = major * glm::normalize(glm::dvec3(p.x, 0.0, p.z));
        EXPECT_NEAR(glm::length(p - centre), minor, 1e-6);
        EXPECT_NEAR(glm::length(d3(v.normal) - (p - centre) / minor), 0.0, 1e-6);
        // v = ψ / 2π with ψ = 0 on the outer equator, rising over the top.
        const double psi = 2.0 * pi * v.texcoord.y;
        EXPECT_NEAR(v.normal.y, std::sin(psi), 1e-6);
        EXPECT_NEAR(glm::length(glm::dvec3(p.x, 0.0, p.z)), major + minor * std::cos(psi), 1e-6);
    }
}

TEST(SceneMesh, ClampsDegenerateDescriptions) {
    const Mesh sphere = build_mesh(desc_of(MeshKind::uv_sphere, 0, 0, -1.0));
    const Mesh sphere_min = build_mesh(desc_of(MeshKind::uv_sphere, 3, 2, 1.0));
    EXPECT_EQ(sphere.vertices.size(), sphere_min.vertices.size());
    EXPECT_EQ(sphere.indices, sphere_min.indices);
    EXPECT_EQ(sphere.vertices.size(), 1u * 4u + 2u * 3u);
    for (const Vertex& v : sphere.vertices) EXPECT_NEAR(glm::length(d3(v.position)), 1.0, 1e-6);

    const Mesh torus = build_mesh(desc_of(MeshKind::torus, 2, 1, 0.0, 0.0));
    EXPECT_EQ(torus.vertices.size(), 4u * 4u);  // 3 × 3 cells
    EXPECT_EQ(torus.indices.size(), 3u * 2u * 9u);
    for (const Vertex& v : torus.vertices) {
        const glm::dvec3 p = d3(v.position);
        const glm::dvec3 centre = glm::normalize(glm::dvec3(p.x, 0.0, p.z));  // major radius 1
        EXPECT_NEAR(glm::length(p - centre), 0.25, 1e-6);                    // minor = 1 / 4
    }

    const Mesh plane = build_mesh(desc_of(MeshKind::plane, -5, 0, std::nan("")));
    EXPECT_EQ(plane.vertices.size(), 16u);
    for (const Vertex& v : plane.vertices) EXPECT_LE(std::abs(v.position.x), 1.0f);

    const Mesh cube = build_mesh(desc_of(MeshKind::cube, 0, 0, 0.0));
    EXPECT_EQ(cube.vertices.size(), 24u);
    for (const Vertex& v : cube.vertices) EXPECT_NEAR(glm::dot(v.position, v.normal), 1.0, 1e-6);
}

}  // namespace
}  // namespace tamarin
