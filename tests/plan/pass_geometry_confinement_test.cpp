// A pass's own model (geometry = "x.obj") is read as the scene's [scene.mesh] file is: found in
// the workspace or its asset folders, refused when `..` or a symlink leads outside them, and
// checked again when it is read, so a file swapped for a symlink out after the manifest was
// loaded is refused too. No GL context: the plan reads the model.
#include <gtest/gtest.h>

#include <filesystem>

#include "temp_folder.h"
#include "plan/technique_plan.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

constexpr const char* k_triangle_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\n";

class PassGeometryConfinement : public ::testing::Test {
protected:
    // The workspace in ws/, beside the folders outside/ and media/ (an asset folder when asked).
    Expected<Workspace> load(const std::string& geometry, bool with_assets = false) {
        m_top.write("ws/a.vert", "#version 450 core\nin vec3 a_position;\nvoid main() { gl_Position = vec4(a_position, 1.0); }\n");
        m_top.write("ws/a.frag", "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
        m_top.write("ws/workspace.toml", std::string(with_assets ? "[workspace]\nassets = [\"../media\"]\n" : "") +
                                             "[[technique]]\nname = \"t\"\n[[technique.pass]]\nvertex = \"a.vert\"\n"
                                             "fragment = \"a.frag\"\ngeometry = \"" + geometry + "\"\n");
        return load_workspace(ws());
    }
    Expected<TechniquePlan> plan(const Workspace& workspace) {
        return plan_technique(workspace.techniques.at(0), workspace, m_plugins, ShaderLibrary::default_library());
    }
    fs::path ws() const { return m_top.path() / "ws"; }
    testing::TempFolder m_top{"tamarin_pass_geometry_"};
    PluginRegistry m_plugins{{}, nullptr};
};

TEST_F(PassGeometryConfinement, AModelInsideTheWorkspaceIsDrawn) {
    m_top.write("ws/tri.obj", k_triangle_obj);
    auto workspace = load("tri.obj");
    ASSERT_TRUE(workspace.ok()) << format_diagnostic(workspace.error());
    auto p = plan(*workspace);
    ASSERT_TRUE(p.ok()) << format_diagnostic(p.error());
    ASSERT_NE(p->passes.at(0).mesh, nullptr);
    EXPECT_EQ(p->passes[0].mesh->indices.size(), 3u);
}

TEST_F(PassGeometryConfinement, DotDotOutOfTheWorkspaceIsRefusedAtItsLine) {
    m_top.write("outside/tri.obj", k_triangle_obj);
    const auto workspace = load("../outside/tri.obj");
    ASSERT_FALSE(workspace.ok());
    EXPECT_EQ(workspace.error().line, 6);
    EXPECT_EQ(workspace.error().column, 12);
    EXPECT_NE(workspace.error().message.find("'../outside/tri.obj' leaves the workspace folder"), std::string::npos)
        << workspace.error().message;
}

TEST_F(PassGeometryConfinement, ASymlinkOutOfTheWorkspaceIsRefusedAtItsLine) {
    m_top.write("outside/tri.obj", k_triangle_obj);
    fs::create_directories(ws());
    fs::create_symlink(m_top.path() / "outside/tri.obj", ws() / "tri.obj");
    const auto workspace = load("tri.obj");
    ASSERT_FALSE(workspace.ok());
    EXPECT_EQ(workspace.error().line, 6);
    EXPECT_NE(workspace.error().message.find("leads outside the workspace folder"), std::string::npos)
        << workspace.error().message;
}

TEST_F(PassGeometryConfinement, AFileSwappedForASymlinkOutAfterLoadingIsRefusedWhenRead) {
    m_top.write("outside/tri.obj", k_triangle_obj);
    m_top.write("ws/tri.obj", k_triangle_obj);
    auto workspace = load("tri.obj");
    ASSERT_TRUE(workspace.ok()) << format_diagnostic(workspace.error());
    fs::remove(ws() / "tri.obj");
    fs::create_symlink(m_top.path() / "outside/tri.obj", ws() / "tri.obj");
    const auto p = plan(*workspace);
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error().message.find("cannot import the model"), std::string::npos) << p.error().message;
    EXPECT_NE(p.error().message.find("outside"), std::string::npos) << p.error().message;
}

TEST_F(PassGeometryConfinement, AModelMayComeFromAnAssetFolderAsTheScenesMayDo) {
    m_top.write("media/models/tri.obj", k_triangle_obj);
    auto workspace = load("models/tri.obj", true);
    ASSERT_TRUE(workspace.ok()) << format_diagnostic(workspace.error());
    const PassGeometry& g = workspace->techniques.at(0).passes.at(0).geometry->value;
    EXPECT_EQ(g.model, fs::canonical(m_top.path() / "media/models/tri.obj"));
    EXPECT_EQ(g.read_roots, (std::vector<fs::path>{fs::canonical(ws()), fs::canonical(m_top.path() / "media")}));
    auto p = plan(*workspace);
    ASSERT_TRUE(p.ok()) << format_diagnostic(p.error());
}

}  // namespace
}  // namespace tamarin
