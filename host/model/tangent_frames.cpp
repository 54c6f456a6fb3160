#include "model/tangent_frames.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace tamarin {
namespace {

// The angle at corner `a` of triangle (a, b, c); 0 for a degenerate corner.
double corner_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const double l1 = glm::length(e1), l2 = glm::length(e2);
    if (!(l1 > 0.0) || !(l2 > 0.0)) return 0.0;
    return std::acos(glm::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0));
}

// Some unit vector perpendicular to unit `n`.
glm::dvec3 any_perpendicular(const glm::dvec3& n) {
    const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(axis - n * glm::dot(axis, n));
}

struct PositionKey {
    std::array<std::uint32_t, 3> bits;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        return (std::size_t{k.bits[0]} * 73856093u) ^ (std::size_t{k.bits[1]} * 19349663u) ^
               (std::size_t{k.bits[2]} * 83492791u);
    }
};
PositionKey key_of(const glm::vec3& p) {
    PositionKey k;
    const glm::vec3 q = p + glm::vec3(0.0f);  // −0 and +0 are the same point
    std::memcpy(k.bits.data(), &q.x, sizeof k.bits);
    return k;
}

}  // namespace

void generate_normals(Mesh& mesh) {
    // One accumulator per distinct position.
    std::unordered_map<PositionKey, std::size_t, PositionHash> slot_of;
    std::vector<std::size_t> slot(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        slot[i] = slot_of.try_emplace(key_of(mesh.vertices[i].position), slot_of.size()).first->second;
    std::vector<glm::dvec3> sum(slot_of.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const glm::dvec3 p[3] = {glm::dvec3(mesh.vertices[idx[0]].position),
                                 glm::dvec3(mesh.vertices[idx[1]].position),
                                 glm::dvec3(mesh.vertices[idx[2]].position)};
        const glm::dvec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double length = glm::length(face);
        if (!(length > 0.0)) continue;
        for (int c = 0; c < 3; ++c)
            sum[slot[idx[c]]] += (face / length) * corner_angle(p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::dvec3 n = sum[slot[i]];
        const double length = glm::length(n);
        mesh.vertices[i].normal = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

void generate_tangents(Mesh& mesh) {
    std::vector<glm::dvec3> tangent(mesh.vertices.size(), glm::dvec3(0.0));
    std::vector<glm::dvec3> bitangent(mesh.vertices.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const Vertex* v[3] = {&mesh.vertices[idx[0]], &mesh.vertices[idx[1]], &mesh.vertices[idx[2]]};
        const glm::dvec3 p0(v[0]->position), p1(v[1]->position), p2(v[2]->position);
        const glm::dvec2 w0(v[0]->texcoord), w1(v[1]->texcoord), w2(v[2]->texcoord);
        const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
        const glm::dvec2 d1 = w1 - w0, d2 = w2 - w0;
        const double det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 0.0) || !std::isfinite(det)) continue;
        // dP/du and dP/dv of the triangle's affine map from (u, v) to space.
        const glm::dvec3 pu = (e1 * d2.y - e2 * d1.y) / det;
        const glm::dvec3 pv = (e2 * d1.x - e1 * d2.x) / det;
        const glm::dvec3 p[3] = {p0, p1, p2};
        for (int c = 0; c < 3; ++c) {
            const double angle = corner_angle(p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
            const glm::dvec3 n(v[c]->normal);
            const glm::dvec3 tu = pu - n * glm::dot(pu, n);
            const glm::dvec3 tv = pv - n * glm::dot(pv, n);
            const double lu = glm::length(tu), lv = glm::length(tv);
            // Directions, not magnitudes: a stretched triangle does not outvote its neighbours.
            if (lu > 0.0) tangent[idx[c]] += tu / lu * angle;
            if (lv > 0.0) bitangent[idx[c]] += tv / lv * angle;
        }
    }
    // A texture seam where the parameterisation continues (a sphere's u = 0 and u = 1 columns)
    // splits vertices that are one point of the surface; each copy sees the triangles of one
    // side only. Copies with the same position and normal whose texture coordinates differ by
    // whole repeats (a wrap, not a cut: the pole vertices of a sphere differ by fractions of u)
    // pool their sums, so the tangent is as continuous across the seam as it is elsewhere.
    std::unordered_map<PositionKey, std::vector<std::size_t>, PositionHash> copies;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) copies[key_of(mesh.vertices[i].position)].push_back(i);
    std::vector<glm::dvec3> pooled_t = tangent, pooled_b = bitangent;
    for (const auto& [position, group] : copies) {
        if (group.size() < 2) continue;
        for (const std::size_t i : group)
            for (const std::size_t j : group) {
                if (i == j || mesh.vertices[i].normal != mesh.vertices[j].normal) continue;
                const glm::dvec2 d = glm::dvec2(mesh.vertices[i].texcoord) - glm::dvec2(mesh.vertices[j].texcoord);
                if (std::abs(d.x - std::round(d.x)) > 1e-6 || std::abs(d.y - std::round(d.y)) > 1e-6) continue;
                pooled_t[i] += tangent[j];
                pooled_b[i] += bitangent[j];
            }
    }
    tangent = std::move(pooled_t);
    bitangent = std::move(pooled_b);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& vertex = mesh.vertices[i];
        const glm::dvec3 n(vertex.normal);
        glm::dvec3 t = tangent[i] - n * glm::dot(tangent[i], n);
        const double length = glm::length(t);
        t = length > 1e-12 ? t / length : any_perpendicular(n);
        const double w = glm::dot(glm::cross(n, t), bitangent[i]) < 0.0 ? -1.0 : 1.0;
        vertex.tangent = glm::vec4(glm::vec3(t), static_cast<float>(w));
    }
}

}  // namespace tamarin
