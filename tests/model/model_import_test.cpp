// Models from files: the same sphere written by the test in OBJ, PLY, glTF 2.0 and 3DS comes
// back with its positions, and with tangents generated that match the analytic ones; what was
// generated is said; hostile or broken files are errors that name the file.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model_files.h"
#include "temp_folder.h"
#include "model/model_import.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

Mesh analytic_sphere(double radius = 1.0) {
    MeshDesc d;
    d.kind = MeshKind::uv_sphere;
    d.segments = 24;
    d.rings = 12;
    d.radius = radius;
    return build_mesh(d);
}

MeshDesc model(const fs::path& file) {
    MeshDesc d;
    d.file = file;
    return d;
}

std::string messages(const Diagnostics& notes) {
    std::string all;
    for (const auto& d : notes) all += format_diagnostic(d) + "\n";
    return all;
}

// The built-in sphere's tangent at a vertex: d/dφ of (sin φ, ·, cos φ) with φ = 2π u (also at
// the poles, where each vertex sits at its segment's middle u).
glm::dvec3 sphere_tangent(const Vertex& v) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(v.texcoord.x);
    return {std::cos(phi), 0.0, -std::sin(phi)};
}

class ModelImport : public ::testing::TestWithParam<const char*> {
protected:
    testing::TempFolder m_dir{"tamarin_model_"};
};

// Writes the sphere without tangents (no format here stores them) and imports it.
fs::path write_sphere(const fs::path& dir, const std::string& format, const Mesh& mesh) {
    const fs::path file = dir / ("sphere." + format);
    if (format == "obj") testing::write_obj(file, mesh);
    else if (format == "ply") testing::write_ply(file, mesh);
    else if (format == "gltf") testing::write_gltf(file, mesh);
    else testing::write_3ds(file, mesh);
    return file;
}

TEST_P(ModelImport, SphereComesBackWithAnalyticTangents) {
    const Mesh source = analytic_sphere();
    const fs::path file = write_sphere(m_dir.path(), GetParam(), source);
    auto imported = import_model(model(file));
    ASSERT_TRUE(imported.ok()) << format_diagnostic(imported.error());
    const Mesh& mesh = imported->mesh;
    EXPECT_EQ(mesh.indices.size(), source.indices.size());
    // Every vertex on the sphere, every texture coordinate as written (the glTF one flipped back).
    for (const auto& v : mesh.vertices) ASSERT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
    double worst = 0.0, worst_normal = 0.0;
    for (const auto& v : mesh.vertices) {
        EXPECT_EQ(v.tangent.w, 1.0f);
        // The tangent is generated in the tangent plane of the vertex's normal, so the analytic
        // one is compared there (3DS's normals are the importer's smooth ones, not analytic).
        const glm::dvec3 t(v.tangent);
        const glm::dvec3 n = glm::normalize(glm::dvec3(v.normal)), radial = glm::normalize(glm::dvec3(v.position));
        const glm::dvec3 expected = glm::normalize(sphere_tangent(v) - n * glm::dot(sphere_tangent(v), n));
        worst = std::max(worst, std::atan2(glm::length(glm::cross(t, expected)), glm::dot(t, expected)));
        worst_normal = std::max(worst_normal, std::atan2(glm::length(glm::cross(n, radial)), glm::dot(n, radial)));
    }
    // As in the generator's own test: exact up to float rounding where the normals are the
    // analytic ones. Under 3DS's smooth normals (tilted up to 0.046 rad) the neighbours'
    // chords project unevenly into the tangent plane: 1.1e-4 rad measured. A seam copy that
    // saw one side only would be off by half the 15° step (0.13 rad).
    const bool analytic_normals = std::string(GetParam()) != "3ds";
    EXPECT_LT(worst, analytic_normals ? 1e-5 : 1e-3) << "worst tangent angle " << worst << " rad";
    // 3DS stores no normals: the importer's smooth ones (its smoothing group) are within a
    // fraction of the 15° step of the radial direction (0.046 rad measured); the other
    // formats store the analytic ones.
    EXPECT_LT(worst_normal, 0.05) << "worst normal angle " << worst_normal << " rad";
    EXPECT_NE(messages(imported->notes).find("generated what the model lacks: "), std::string::npos);
    EXPECT_NE(messages(imported->notes).find("tangents"), std::string::npos) << messages(imported->notes);
    EXPECT_NEAR(imported->radius, 1.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(EachFormat, ModelImport, ::testing::Values("obj", "ply", "gltf", "3ds"),
                         [](const auto& p) { return std::string(p.param); });

TEST(ModelImportEdits, NormalizeCentresAndScalesToTheUnitSphere) {
    testing::TempFolder dir{"tamarin_model_"};
    Mesh mesh = analytic_sphere(55.0);
    for (auto& v : mesh.vertices) v.position += glm::vec3(100.0f, -20.0f, 3.0f);
    const fs::path file = dir.path() / "big.obj";
    testing::write_obj(file, mesh);
    MeshDesc desc = model(file);
    desc.normalize = true;
    auto imported = import_model(desc);
    ASSERT_TRUE(imported.ok()) << format_diagnostic(imported.error());
    float farthest = 0.0f;
    for (const auto& v : imported->mesh.vertices) farthest = std::max(farthest, glm::length(v.position));
    EXPECT_NEAR(farthest, 1.0f, 1e-5f);
    const BoundingSphere bounds = bounding_sphere(imported->mesh);
    EXPECT_LT(glm::length(bounds.centre), 1e-5);
}

// RenderMonkey's ScreenAlignedQuad.3ds is the square x, y in [-1, 1] at z = 0, stored Y-up,
// and RenderMonkey drew it as stored: a fullscreen pass. Turned Z-up it would have no height.
TEST(ModelImportEdits, A3dsFileIsDrawnAsStoredWithoutTheZUpTurn) {
    testing::TempFolder dir{"tamarin_model_"};
    Mesh quad;
    for (auto [x, y] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
        Vertex v;
        v.position = {x, y, 0.f};
        v.texcoord = {(x + 1) / 2, (y + 1) / 2};
        quad.vertices.push_back(v);
    }
    quad.indices = {0, 1, 2, 0, 2, 3};
    const fs::path file = dir.path() / "ScreenAlignedQuad.3ds";
    testing::write_3ds(file, quad);
    auto imported = import_model(model(file));
    ASSERT_TRUE(imported.ok()) << format_diagnostic(imported.error());
    ASSERT_EQ(imported->mesh.vertices.size(), 4u);
    for (const auto& v : imported->mesh.vertices) {
        EXPECT_EQ(std::abs(v.position.x), 1.f);
        EXPECT_EQ(std::abs(v.position.y), 1.f);
        EXPECT_EQ(v.position.z, 0.f);
    }
}

TEST(ModelImportEdits, MissingNormalsAndTexcoordsAreGeneratedAndSaid) {
    testing::TempFolder dir{"tamarin_model_"};
    const Mesh source = analytic_sphere();
    const fs::path file = dir.path() / "bare.obj";
    testing::write_obj(file, source, {.normals = false, .texcoords = false});
    auto imported = import_model(model(file));
    ASSERT_TRUE(imported.ok()) << format_diagnostic(imported.error());
    const std::string said = messages(imported->notes);
    EXPECT_NE(said.find("bare.obj"), std::string::npos) << said;
    EXPECT_NE(said.find("normals"), std::string::npos) << said;
    EXPECT_NE(said.find("texture coordinates"), std::string::npos) << said;
    for (const auto& v : imported->mesh.vertices) {
        // Smooth normals of a closed sphere point outwards.
        EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.99f);
        EXPECT_GE(v.texcoord.x, 0.0f);
        EXPECT_LE(v.texcoord.x, 1.0f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-4f);
    }
}

TEST(ModelImportEdits, VertexColoursBecomeAStream) {
    testing::TempFolder dir{"tamarin_model_"};
    Mesh source = analytic_sphere();
    for (const auto& v : source.vertices) source.colors.push_back(glm::vec4(v.position.y > 0 ? 1.0f : 0.0f, 0.0f, 1.0f, 1.0f));
    const fs::path file = dir.path() / "coloured.ply";
    testing::write_ply(file, source, {.colors = true});
    auto imported = import_model(model(file));
    ASSERT_TRUE(imported.ok()) << format_diagnostic(imported.error());
    ASSERT_EQ(imported->mesh.colors.size(), imported->mesh.vertices.size());
    for (std::size_t i = 0; i < imported->mesh.vertices.size(); ++i) {
        EXPECT_EQ(imported->mesh.colors[i].r, imported->mesh.vertices[i].position.y > 0 ? 1.0f : 0.0f);
        EXPECT_EQ(imported->mesh.colors[i].b, 1.0f);
    }
}

const char* k_two_objects = R"(o Left
v -2 0 0
v -1 0 0
v -2 1 0
f 1 2 3
o Right
v 1 0 0
v 2 0 0
v 1 1 0
v 2 1 0
f 4 5 6
f 5 7 6
)";

TEST(ModelImportEdits, MeshesAreMergedOrChosenByName) {
    testing::TempFolder dir{"tamarin_model_"};
    const fs::path file = dir.write("two.obj", k_two_objects);
    auto both = import_model(model(file));
    ASSERT_TRUE(both.ok()) << format_diagnostic(both.error());
    EXPECT_EQ(both->mesh.indices.size(), 9u);
    MeshDesc desc = model(file);
    desc.select = "Right";
    auto right = import_model(desc);
    ASSERT_TRUE(right.ok()) << format_diagnostic(right.error());
    EXPECT_EQ(right->mesh.indices.size(), 6u);
    for (const auto& v : right->mesh.vertices) EXPECT_GE(v.position.x, 1.0f);
    desc.select = "Rihgt";
    auto typo = import_model(desc);
    ASSERT_FALSE(typo.ok());
    EXPECT_NE(typo.error().message.find("no mesh or node named 'Rihgt'"), std::string::npos) << typo.error().message;
    EXPECT_NE(typo.error().message.find("did you mean 'Right'?"), std::string::npos) << typo.error().message;
}

struct BadModel {
    const char* name;
    const char* file;
    std::string text;
    const char* expected;
};

class BadModels : public ::testing::TestWithParam<BadModel> {};

TEST_P(BadModels, AreErrorsThatNameTheFile) {
    testing::TempFolder dir{"tamarin_model_"};
    const BadModel& bad = GetParam();
    const fs::path file = dir.write(bad.file, bad.text);
    auto imported = import_model(model(file));
    ASSERT_FALSE(imported.ok()) << bad.name;
    const std::string text = format_diagnostic(imported.error());
    EXPECT_NE(text.find(file.string() + ": error: cannot import the model: "), std::string::npos) << text;
    EXPECT_NE(text.find(bad.expected), std::string::npos) << text;
}

std::string ply_header(const std::string& vertices, const std::string& faces) {
    return "ply\nformat binary_little_endian 1.0\nelement vertex " + vertices +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " + faces +
           "\nproperty list uchar int vertex_indices\nend_header\n";
}

INSTANTIATE_TEST_SUITE_P(
    Each, BadModels,
    ::testing::Values(
        BadModel{"empty", "empty.obj", "", "the file is empty"},
        BadModel{"no_faces", "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "it has no faces"},
        BadModel{"nan", "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "non-finite position"},
        BadModel{"garbage", "noise.3ds", std::string("MM\x10\x00\x00\x00garbage", 13), "corrupt"},
        // 50 M triangles declared in a 200-byte file: refused before anything is allocated.
        BadModel{"huge", "huge.ply", ply_header("3", "50000000"), "declares 50000000 face elements; the limit is"},
        BadModel{"truncated", "cut.ply", ply_header("1000", "1000") + "\x01\x02", "the file is truncated"},
        BadModel{"one_point", "point.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n", "all its vertices are at one point"},
        BadModel{"bad_index", "index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "index out of range"},
        BadModel{"truncated_obj", "cut.obj", "v 0 0 0\nv 1 0 0\nv 0 1", "it has no faces"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(ModelImportEdits, AFileOverTheSizeLimitIsRefusedUnread) {
    testing::TempFolder dir{"tamarin_model_"};
    const fs::path file = dir.path() / "sparse.obj";
    { std::ofstream(file, std::ios::binary) << "v 0 0 0\n"; }
    fs::resize_file(file, k_max_model_file_bytes + 1);  // sparse: no disk used
    auto imported = import_model(model(file));
    ASSERT_FALSE(imported.ok());
    EXPECT_NE(imported.error().message.find("the limit is 512.0 MiB"), std::string::npos) << imported.error().message;
}

}  // namespace
}  // namespace tamarin
