// Where a texture's pixels come from, as the manifest names them: a cube map's faces found by
// the names people give them (a folder, a pattern, one DDS file), the sampler state of an entry
// (per-axis wrap, LOD bias, anisotropy, flip_y), and asset folders outside the workspace that
// textures and models may come from, still confined.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "temp_folder.h"
#include "texture_origin_access.h"
#include "manifest/cube_face_names.h"
#include "manifest/numbered_files.h"
#include "workspace/workspace.h"
#include "manifest/load_workspace.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;
using testing::faces_of;
using testing::file_of;

Expected<Workspace> load(const testing::TempFolder& folder, std::string_view manifest) {
    folder.write("workspace.toml", manifest);
    return load_workspace(folder.path());
}

std::string message_of(const Expected<Workspace>& result) {
    return result.ok() ? std::string("(loaded)") : format_diagnostic(result.error());
}

const TextureBinding& texture(const Workspace& w) { return w.techniques.at(0).textures.at(0); }

// ---- Face names ----

TEST(CubeFaceNames, EachConventionIsFoundInGlOrderWhateverTheListingOrder) {
    const auto faces = [](std::vector<std::string> files) { return match_cube_faces(files, "", "'sky/'"); };
    auto pos = faces({"negz.png", "posy.png", "posx.png", "negx.png", "negy.png", "posz.png", "readme.txt"});
    ASSERT_TRUE(pos.ok()) << pos.error().message;
    EXPECT_EQ(*pos, (std::array<std::string, 6>{"posx.png", "negx.png", "posy.png", "negy.png", "posz.png", "negz.png"}));
    auto short_names = faces({"env_nz.jpg", "env_px.jpg", "env_nx.jpg", "env_py.jpg", "env_ny.jpg", "env_pz.jpg"});
    ASSERT_TRUE(short_names.ok()) << short_names.error().message;
    EXPECT_EQ((*short_names)[5], "env_nz.jpg");
    // Letter case ignored; right/left/top/bottom/front/back is +X −X +Y −Y +Z −Z.
    auto words = faces({"Skybox-Back.png", "Skybox-Front.png", "Skybox-Top.png", "Skybox-Bottom.png",
                        "Skybox-Left.png", "Skybox-Right.png"});
    ASSERT_TRUE(words.ok()) << words.error().message;
    EXPECT_EQ(*words, (std::array<std::string, 6>{"Skybox-Right.png", "Skybox-Left.png", "Skybox-Top.png",
                                                  "Skybox-Bottom.png", "Skybox-Front.png", "Skybox-Back.png"}));
    auto irrlicht = faces({"irr_up.jpg", "irr_dn.jpg", "irr_lf.jpg", "irr_rt.jpg", "irr_ft.jpg", "irr_bk.jpg"});
    ASSERT_TRUE(irrlicht.ok()) << irrlicht.error().message;
    EXPECT_EQ((*irrlicht)[0], "irr_rt.jpg");
    EXPECT_EQ((*irrlicht)[2], "irr_up.jpg");
    auto signs = faces({"+X.hdr", "-X.hdr", "+Y.hdr", "-Y.hdr", "+Z.hdr", "-Z.hdr"});
    ASSERT_TRUE(signs.ok()) << signs.error().message;
    EXPECT_EQ((*signs)[3], "-Y.hdr");
}

TEST(CubeFaceNames, AWordInsideANameIsNotAFace) {
    // "feedback" ends in "back" but not after a separator; "topaz" is not "top".
    auto r = match_cube_faces({"feedback.png", "topaz.png", "right.png", "left.png", "top.png", "bottom.png",
                               "front.png", "back.png"},
                              "", "'sky/'");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ((*r)[5], "back.png");
    EXPECT_EQ((*r)[2], "top.png");
}

TEST(CubeFaceNames, APatternNamesTheWholeFile) {
    auto r = match_cube_faces({"a_posx.png", "a_negx.png", "a_posy.png", "a_negy.png", "a_posz.png", "a_negz.png",
                               "b_posx.png", "b_negx.png", "b_posy.png", "b_negy.png", "b_posz.png", "b_negz.png"},
                              "b_*.png", "'sky/b_*.png'");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ((*r)[0], "b_posx.png");
    EXPECT_EQ((*r)[5], "b_negz.png");
}

TEST(CubeFaceNames, TheMissingFaceIsNamed) {
    auto r = match_cube_faces({"posx.png", "negx.png", "posy.png", "negy.png", "posz.png"}, "", "'sky/'");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "'sky/' has cube faces named posx/negx/posy/negy/posz/negz but no face -Z (negz)");
    auto none = match_cube_faces({"wood.png"}, "", "'sky/'");
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("no cube-map faces in 'sky/'"), std::string::npos) << none.error().message;
    auto doubled = match_cube_faces({"posx.png", "posx.jpg", "negx.png", "posy.png", "negy.png", "posz.png", "negz.png"},
                                    "", "'sky/'");
    ASSERT_FALSE(doubled.ok());
    EXPECT_EQ(doubled.error().message, "two files for cube face +X in 'sky/': 'posx.jpg' and 'posx.png'; keep one");
}

TEST(TextureSources, ACubeFolderOrPatternGivesTheSixFacesInGlOrder) {
    testing::TempFolder folder;
    for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"}) folder.write(std::string("sky/env_") + face + ".png", "png");
    for (const char* face : {"posx", "negx", "posy", "negy", "posz", "negz"}) folder.write(std::string("alt/") + face + ".jpg", "jpg");
    auto by_folder = load(folder, "[[technique]]\nplugin = \"cube_map\"\n[technique.textures]\nenv = { cube = \"sky/\" }\n");
    ASSERT_TRUE(by_folder.ok()) << message_of(by_folder);
    ASSERT_EQ(faces_of(texture(*by_folder)).size(), 6u);
    EXPECT_EQ(faces_of(texture(*by_folder))[0], folder.path() / "sky/env_px.png");
    EXPECT_EQ(faces_of(texture(*by_folder))[5], folder.path() / "sky/env_nz.png");
    EXPECT_TRUE(texture(*by_folder).is_cube());
    auto by_pattern = load(folder, "[[technique]]\nplugin = \"cube_map\"\n[technique.textures]\nenv = { cube = \"alt/*.jpg\" }\n");
    ASSERT_TRUE(by_pattern.ok()) << message_of(by_pattern);
    EXPECT_EQ(faces_of(texture(*by_pattern))[3], folder.path() / "alt/negy.jpg");
}

TEST(TextureSources, AFolderWithoutAFaceIsAnErrorAtTheCubeKey) {
    testing::TempFolder folder;
    for (const char* face : {"posx", "negx", "posy", "posz", "negz"}) folder.write(std::string("sky/") + face + ".png", "png");
    auto result = load(folder, "[[technique]]\nplugin = \"cube_map\"\n[technique.textures]\nenv = { cube = \"sky/\" }\n");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(format_diagnostic(result.error()),
              (folder.path() / "workspace.toml").string() +
                  ":4:16: error: 'sky/' has cube faces named posx/negx/posy/negy/posz/negz but no face -Y (negy)");
}

TEST(TextureSources, OneFileIsASingleFileCubeMap) {
    testing::TempFolder folder;
    folder.write("textures/uffiziCubeMap.dds", "dds");
    auto result = load(folder, "[[technique]]\nplugin = \"cube_map\"\n[technique.textures]\n"
                               "env = { cube = \"textures/uffiziCubeMap.dds\" }\n");
    ASSERT_TRUE(result.ok()) << message_of(result);
    const auto* dds = std::get_if<texture_origin::CubeFile>(&texture(*result).origin);
    ASSERT_NE(dds, nullptr);
    EXPECT_EQ(dds->file, folder.path() / "textures/uffiziCubeMap.dds");
    EXPECT_TRUE(texture(*result).is_cube());
}

TEST(TextureSources, AFaceLinkedOutOfTheWorkspaceIsRefused) {
    testing::TempFolder folder, outside;
    outside.write("negz.png", "png");
    for (const char* face : {"posx", "negx", "posy", "negy", "posz"}) folder.write(std::string("sky/") + face + ".png", "png");
    fs::create_symlink(outside.path() / "negz.png", folder.path() / "sky/negz.png");
    auto result = load(folder, "[[technique]]\nplugin = \"cube_map\"\n[technique.textures]\nenv = { cube = \"sky/\" }\n");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("leads outside the workspace folder"), std::string::npos) << message_of(result);
}

// ---- Sampler state ----

TEST(TextureSources, SamplerStatePerEntry) {
    testing::TempFolder folder;
    folder.write("wood.png", "png");
    auto result = load(folder, "[[technique]]\nplugin = \"basic\"\n[technique.textures]\n"
                               "tex = { file = \"wood.png\", wrap = [\"clamp\", \"mirror\"], lod_bias = -0.5, "
                               "anisotropy = 4, flip_y = true }\n");
    ASSERT_TRUE(result.ok()) << message_of(result);
    const TextureBinding& t = texture(*result);
    EXPECT_EQ(t.wrap, TextureWrap::clamp);
    EXPECT_EQ(t.wrap_t, TextureWrap::mirror);
    EXPECT_FALSE(t.wrap_r.has_value());
    EXPECT_EQ(t.lod_bias, -0.5);
    EXPECT_EQ(t.anisotropy, 4);
    EXPECT_TRUE(t.flip_y);
    auto one = load(folder, "[[technique]]\nplugin = \"basic\"\n[technique.textures]\ntex = { file = \"wood.png\", wrap = \"mirror\" }\n");
    ASSERT_TRUE(one.ok()) << message_of(one);
    EXPECT_EQ(texture(*one).wrap, TextureWrap::mirror);
    EXPECT_FALSE(texture(*one).wrap_t.has_value());
}

TEST(TextureSources, SamplerStateErrorsPointAtTheKey) {
    testing::TempFolder folder;
    folder.write("wood.png", "png");
    const std::string head = "[[technique]]\nplugin = \"basic\"\n[technique.textures]\n";
    const std::string manifest = (folder.path() / "workspace.toml").string() + ":4:";
    const auto error_of = [&](const std::string& entry) { return message_of(load(folder, head + entry + "\n")); };
    EXPECT_EQ(error_of("tex = { file = \"wood.png\", anisotropy = 32 }"),
              manifest + "41: error: 'anisotropy' must be in 1..16, got 32");
    EXPECT_EQ(error_of("tex = { file = \"wood.png\", filter = \"bilinear\", anisotropy = 4 }"),
              manifest + "62: error: 'anisotropy' needs mipmaps: filter \"trilinear\" or \"anisotropic\" (or leave "
                         "'filter' out)");
    EXPECT_EQ(error_of("tex = { file = \"wood.png\", wrap = [\"clamp\"] }"),
              manifest + "35: error: 'wrap' must be one mode or an array of 2 or 3 ([s, t] or [s, t, r]), got 1");
    EXPECT_EQ(error_of("tex = { file = \"wood.png\", wrap = [\"clamp\", \"repaet\"] }"),
              manifest + "45: error: 'wrap' must be one of repeat, clamp, mirror, border; got 'repaet'; did you mean 'repeat'?");
    EXPECT_EQ(error_of("tex = { file = \"wood.png\", lod_bias = 20 }"),
              manifest + "39: error: 'lod_bias' must be in -16..16, got 20");
    EXPECT_EQ(error_of("tex = { cube = [\"wood.png\", \"wood.png\", \"wood.png\", \"wood.png\", \"wood.png\", "
                       "\"wood.png\"], flip_y = true }"),
              manifest + "99: error: 'flip_y' applies to 2D textures ('file', 'levels' or 'generate'), not to cube maps or volumes");
}

// ---- Numbered files: a texture's levels and a volume's slices ----

TEST(NumberedFiles, APatternOrdersByTheNumberAndAGapOrATwiceGivenNumberIsNamed) {
    const auto match = [](std::vector<std::string> files, int first) {
        return match_numbered_files(files, "s_*.png", first, 16, "'slices' pattern 's_*.png'");
    };
    const auto ordered = match({"s_10.png", "s_9.png", "s_8.png", "other.png", "s_x.png", "s_9.jpg"}, -1);
    ASSERT_TRUE(ordered.ok()) << ordered.error().message;
    EXPECT_EQ(*ordered, (std::vector<std::string>{"s_8.png", "s_9.png", "s_10.png"}));  // by number, not by name
    EXPECT_EQ(match({"s_1.png", "s_2.png"}, 0).error().message,
              "'slices' pattern 's_*.png' has no number 0 (s_0.png), but has 's_1.png'");
    EXPECT_EQ(match({"s_0.png", "s_2.png"}, -1).error().message,
              "'slices' pattern 's_*.png' has no number 1 (s_1.png), but has 's_2.png'");
    EXPECT_EQ(match({"s_7.png", "s_07.png"}, -1).error().message,
              "'slices' pattern 's_*.png': 's_07.png' and 's_7.png' are both number 7");
    EXPECT_EQ(match({"a.png"}, 0).error().message, "'slices' pattern 's_*.png' matches no file");
}

TEST(TextureSources, LevelsAndSlicesAreListsOrPatternsInTheirNumbersOrder) {
    testing::TempFolder folder;
    for (const char* name : {"mip/wood_0.png", "mip/wood_1.png", "mip/wood_2.png", "ct/z_01.png", "ct/z_02.png", "a.dds"})
        folder.write(name, "x");
    const std::string head = "[[technique]]\nplugin = \"basic\"\n[technique.textures]\n";
    auto levels = load(folder, head + "t = { levels = \"mip/wood_*.png\" }\n");
    ASSERT_TRUE(levels.ok()) << message_of(levels);
    const auto* own = std::get_if<texture_origin::Levels>(&texture(*levels).origin);
    ASSERT_NE(own, nullptr);
    ASSERT_EQ(own->levels.size(), 3u);
    EXPECT_EQ(own->levels[2].filename(), "wood_2.png");

    auto slices = load(folder, head + "t = { slices = [\"ct/z_02.png\", \"ct/z_01.png\"] }\n");
    ASSERT_TRUE(slices.ok()) << message_of(slices);
    const auto* stack = std::get_if<texture_origin::Slices>(&texture(*slices).origin);
    ASSERT_NE(stack, nullptr);
    EXPECT_EQ(stack->slices[0].filename(), "z_02.png") << "a list is the order as written";
    EXPECT_TRUE(texture(*slices).is_volume());

    auto volume = load(folder, head + "t = { volume = \"a.dds\" }\n");
    ASSERT_TRUE(volume.ok()) << message_of(volume);
    EXPECT_TRUE(texture(*volume).is_volume());

    const std::string manifest = (folder.path() / "workspace.toml").string() + ":4:";
    EXPECT_EQ(message_of(load(folder, head + "t = { levels = \"mip/wood.png\" }\n")),
              manifest + "16: error: 'levels' must be an array of image paths or a pattern with one '*' in the file "
                         "name (\"wood_*.png\"), got 'mip/wood.png'");
    EXPECT_EQ(message_of(load(folder, head + "t = { levels = \"ct/z_*.png\" }\n")),
              manifest + "16: error: 'levels' pattern 'ct/z_*.png' has no number 0 (z_0.png), but has 'z_01.png'");
    EXPECT_EQ(message_of(load(folder, head + "t = { levels = [] }\n")),
              manifest + "16: error: 'levels' must list 1 to 16 image paths, got 0");
    EXPECT_EQ(message_of(load(folder, head + "t = { slices = [\"ct/z_01.png\", \"ct/z_03.png\"] }\n")),
              manifest + "32: error: file 'ct/z_03.png' does not exist");
}

// ---- Asset folders ----

TEST(TextureSources, AssetFoldersOutsideTheWorkspaceAreReadRoots) {
    testing::TempFolder parent;
    const testing::TempFolder& p = parent;
    p.write("shared-media/wood.png", "png");
    p.write("shared-media/models/teapot.obj", "v 0 0 0\n");
    p.write("ws/local.png", "png");
    const fs::path ws = p.path() / "ws";
    std::ofstream(ws / "workspace.toml") << "[workspace]\nassets = [\"../shared-media\"]\n"
                                            "[scene.mesh]\nfile = \"models/teapot.obj\"\n"
                                            "[[technique]]\nplugin = \"basic\"\n[technique.textures]\n"
                                            "a = \"wood.png\"\nb = \"../shared-media/wood.png\"\nc = \"local.png\"\n";
    auto result = load_workspace(ws);
    ASSERT_TRUE(result.ok()) << message_of(result);
    ASSERT_EQ(result->asset_roots.size(), 1u);
    EXPECT_EQ(result->asset_roots[0], p.path() / "shared-media");
    const auto& textures = result->techniques[0].textures;
    EXPECT_EQ(*file_of(textures[0]), p.path() / "shared-media/wood.png");  // found in the asset folder
    EXPECT_EQ(*file_of(textures[1]), p.path() / "shared-media/wood.png");  // written as the way there
    EXPECT_EQ(*file_of(textures[2]), ws / "local.png");                    // the workspace first
    EXPECT_EQ(*result->scene.mesh.file, p.path() / "shared-media/models/teapot.obj");
    EXPECT_EQ(result->scene.mesh.read_roots, (std::vector<fs::path>{ws, p.path() / "shared-media"}));
}

TEST(TextureSources, AnEscapeFromTheAssetFoldersIsRefusedAtItsLine) {
    testing::TempFolder parent;
    const testing::TempFolder& p = parent;
    p.write("shared-media/wood.png", "png");
    p.write("private/secret.png", "png");
    p.write("ws/x", "");
    const fs::path ws = p.path() / "ws";
    std::ofstream(ws / "workspace.toml") << "[workspace]\nassets = [\"../shared-media\"]\n"
                                            "[[technique]]\nplugin = \"basic\"\n[technique.textures]\n"
                                            "a = \"../private/secret.png\"\n";
    auto escape = load_workspace(ws);
    ASSERT_FALSE(escape.ok());
    EXPECT_EQ(escape.error().line, 6);
    EXPECT_NE(escape.error().message.find("'../private/secret.png' leads outside the workspace folder and its asset "
                                          "folders ('" + (p.path() / "shared-media").string() + "')"),
              std::string::npos)
        << message_of(escape);
    // Shaders stay inside the workspace: asset folders are for textures and models.
    std::ofstream(ws / "workspace.toml") << "[workspace]\nassets = [\"../shared-media\"]\n"
                                            "[[technique]]\nplugin = \"basic\"\nfragment = \"../shared-media/wood.png\"\n";
    auto shader = load_workspace(ws);
    ASSERT_FALSE(shader.ok());
    EXPECT_NE(shader.error().message.find("leaves the workspace folder"), std::string::npos) << message_of(shader);
    std::ofstream(ws / "workspace.toml") << "[workspace]\nassets = [\"../shared-media\", \"../no-such\"]\n"
                                            "[[technique]]\nplugin = \"basic\"\n";
    auto missing = load_workspace(ws);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().line, 2);
    EXPECT_EQ(missing.error().column, 30);
    EXPECT_NE(missing.error().message.find("asset folder '../no-such' does not exist"), std::string::npos)
        << message_of(missing);
}

TEST(TextureSources, AnAssetFolderFromHome) {
    testing::TempFolder home, ws;
    home.write("RenderMonkey/Examples/Media/Textures/Fieldstone.tga", "tga");
    const char* saved = std::getenv("HOME");
    const std::string saved_home = saved ? saved : "";
    setenv("HOME", home.path().c_str(), 1);
    auto result = load(ws, "[workspace]\nassets = [\"~/RenderMonkey/Examples/Media\"]\n[[technique]]\nplugin = \"basic\"\n"
                           "[technique.textures]\ntex = \"Textures/Fieldstone.tga\"\n");
    if (saved) setenv("HOME", saved_home.c_str(), 1);
    else unsetenv("HOME");
    ASSERT_TRUE(result.ok()) << message_of(result);
    EXPECT_EQ(*file_of(texture(*result)), home.path() / "RenderMonkey/Examples/Media/Textures/Fieldstone.tga");
}


// An asset folder that opens the whole machine is refused at its line: `/`, `/proc/self/root`
// (the root again), the home folder and a folder above it; a folder inside home is fine (above).
TEST(TextureSources, AnAssetFolderMayNotBeTheRootOrTheHomeFolder) {
    testing::TempFolder home, ws;
    const char* saved = std::getenv("HOME");
    const std::string saved_home = saved ? saved : "";
    setenv("HOME", (home.path() / "me").c_str(), 1);
    fs::create_directories(home.path() / "me");
    std::vector<std::pair<std::string, std::string>> refused;
    for (const std::string& root : std::vector<std::string>{"/", "/proc/self/root", "~", (home.path() / "me").string(), home.path().string(), "/etc"}) {
        auto result = load(ws, "[workspace]\nassets = [\"" + root + "\"]\n[[technique]]\nplugin = \"basic\"\n");
        refused.emplace_back(root, result.ok() ? std::string("(accepted)") : format_diagnostic(result.error()));
    }
    if (saved) setenv("HOME", saved_home.c_str(), 1);
    else unsetenv("HOME");
    for (const auto& [root, message] : refused) {
        EXPECT_NE(message.find(":2:"), std::string::npos) << root << ": " << message;
        EXPECT_NE(message.find("not the whole machine"), std::string::npos) << root << ": " << message;
    }
}

}  // namespace
}  // namespace tamarin
