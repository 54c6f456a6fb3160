// Loading plugins through the C ABI: each deliberately broken plugin is refused with a message
// that names the file and what was expected; good plugins load and describe themselves.
#include <gtest/gtest.h>

#include <cstdlib>

#include "plugin/plugin_instance.h"
#include "plugin/plugin_registry.h"
#include "temp_folder.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

struct PluginFixture : ::testing::Test {
    std::vector<Diagnostic> logged;
    PluginRegistry registry{{fs::path(TAMARIN_TEST_PLUGIN_DIR), fs::path(TAMARIN_PLUGIN_DIR)},
                            [this](const Diagnostic& d) { logged.push_back(d); }};

    std::string load_error(const std::string& name) {
        auto library = registry.load(name);
        EXPECT_FALSE(library.ok()) << name << " should have been refused";
        return library.ok() ? "" : format_diagnostic(library.error());
    }
};

using PluginLoad = PluginFixture;

TEST_F(PluginLoad, WrongAbiVersionNamesBothVersions) {
    const std::string error = load_error("wrong_abi");
    EXPECT_NE(error.find("wrong_abi.so"), std::string::npos) << error;
    EXPECT_NE(error.find("plugin ABI version 99 does not match host ABI version 1"),
              std::string::npos) << error;
}

TEST_F(PluginLoad, TooSmallTableIsRefused) {
    const std::string error = load_error("small_struct");
    EXPECT_NE(error.find("struct_size 8 is smaller than the " + std::to_string(TAM_PLUGIN_V1_BASE_SIZE)),
              std::string::npos) << error;
}

TEST_F(PluginLoad, MissingEntryPointIsRefused) {
    const std::string error = load_error("no_entry");
    EXPECT_NE(error.find("does not export 'tam_get_plugin'"), std::string::npos) << error;
}

TEST_F(PluginLoad, PluginRefusingTheHostIsRefused) {
    const std::string error = load_error("refuses_host");
    EXPECT_NE(error.find("refused host ABI version 1"), std::string::npos) << error;
}

TEST_F(PluginLoad, TableNameMustMatchFileName) {
    const std::string error = load_error("name_mismatch");
    EXPECT_NE(error.find("named 'name_mismatch' but its table says 'someone_else'"),
              std::string::npos) << error;
}

TEST_F(PluginLoad, NotFoundListsSearchedFoldersAndAvailablePlugins) {
    const std::string error = load_error("basic_textur");
    EXPECT_NE(error.find("plugin 'basic_textur' not found"), std::string::npos) << error;
    EXPECT_NE(error.find(TAMARIN_TEST_PLUGIN_DIR), std::string::npos) << error;
    EXPECT_NE(error.find("basic_texture"), std::string::npos) << error;
}

TEST_F(PluginLoad, CorruptLibraryIsAnErrorNotACrash) {
    const testing::TempFolder folder("tamarin_corrupt_");
    const fs::path& dir = folder.path();
    {
        std::FILE* f = std::fopen((dir / "garbage.so").c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::fputs("this is not an ELF file", f);
        std::fclose(f);
    }
    PluginRegistry local({dir}, nullptr);
    auto library = local.load("garbage");
    ASSERT_FALSE(library.ok());
    EXPECT_NE(library.error().message.find("cannot load plugin"), std::string::npos);
    EXPECT_EQ(library.error().file, (dir / "garbage.so").string());
}

TEST_F(PluginLoad, InvalidDescriptorNamesPluginAndField) {
    auto library = registry.load("bad_descriptor");
    ASSERT_TRUE(library.ok()) << format_diagnostic(library.error());
    auto description = (*library)->describe();
    ASSERT_FALSE(description.ok());
    EXPECT_EQ(description.error().message,
              "plugin 'bad_descriptor': passes[0].fragment_shader: expected a shader path, got NULL");
}

TEST_F(PluginLoad, FailingDescribeIsReportedAndItsLogReachesTheHost) {
    auto library = registry.load("failing_describe");
    ASSERT_TRUE(library.ok());
    auto description = (*library)->describe();
    ASSERT_FALSE(description.ok());
    EXPECT_NE(description.error().message.find("describe failed"), std::string::npos);
    ASSERT_EQ(logged.size(), 1u);
    EXPECT_EQ(logged[0].severity, Severity::error);
    EXPECT_EQ(logged[0].message, "plugin 'failing_describe': no GPU feature X");
}

TEST_F(PluginLoad, BasicTextureDescribesItself) {
    auto library = registry.load("basic_texture");
    ASSERT_TRUE(library.ok()) << format_diagnostic(library.error());
    auto description = (*library)->describe();
    ASSERT_TRUE(description.ok()) << format_diagnostic(description.error());
    ASSERT_EQ(description->passes.size(), 1u);
    EXPECT_EQ(description->passes[0].clear, TAM_CLEAR_COLOR_DEPTH);  // zero became the default
    ASSERT_NE(description->find_texture("tex"), nullptr);
    EXPECT_EQ(description->find_texture("tex")->filter, TAM_FILTER_TRILINEAR);
}

TEST_F(PluginLoad, TableFromBeforeAnAppendedFieldStillLoads) {
    auto library = registry.load("before_reference");
    ASSERT_TRUE(library.ok()) << format_diagnostic(library.error());
    EXPECT_EQ((*library)->shade_reference(), nullptr);  // beyond its struct_size: never read
    EXPECT_TRUE((*library)->describe().ok());
}

TEST_F(PluginLoad, PluginBuiltAgainstTheV1HeaderLoadsDescribesAndUpdates) {
    auto library = registry.load("v1_header");
    ASSERT_TRUE(library.ok()) << format_diagnostic(library.error());
    auto description = (*library)->describe();
    ASSERT_TRUE(description.ok()) << format_diagnostic(description.error());
    ASSERT_EQ(description->passes.size(), 2u);
    EXPECT_EQ(description->passes[1].name, "second");
    EXPECT_EQ(description->passes[1].blend, blend_state_of(TAM_BLEND_ADDITIVE));  // its zero-filled GL factors keep it
    ASSERT_EQ(description->uniforms.size(), 3u);
    EXPECT_EQ(description->uniforms[2].name, "u_gain");
    EXPECT_EQ(description->uniforms[2].default_value[0], 2.0f);
    EXPECT_EQ(description->uniforms[2].max_value, 4.0f);
    ASSERT_EQ(description->textures.size(), 2u);
    EXPECT_EQ(description->textures[0].default_image, "generate:checker");  // the string spelling
    EXPECT_EQ(description->textures[1].default_image, "generate:environment");
    EXPECT_EQ(description->textures[1].filter, TAM_FILTER_NEAREST);

    const TechniqueDescription described = *description;
    auto instance = PluginInstance::create(*library, described);
    ASSERT_TRUE(instance.ok()) << format_diagnostic(instance.error());
    tam_frame frame{sizeof(tam_frame), 3, 0.05, 0.0166, 64, 64};
    ASSERT_TRUE((*instance)->update(frame).ok());
    const auto gain = (*instance)->values().find("u_gain");
    ASSERT_NE(gain, (*instance)->values().end());
    EXPECT_EQ(gain->second.at(0), 3.0f);  // frame 3 % 4, through the v1 sink table
}

TEST_F(PluginLoad, PluginWithLargerElementsIsStridedByItsOwnSizes) {
    auto library = registry.load("future_header");
    ASSERT_TRUE(library.ok()) << format_diagnostic(library.error());
    auto description = (*library)->describe();
    ASSERT_TRUE(description.ok()) << format_diagnostic(description.error());
    ASSERT_EQ(description->passes.size(), 2u);
    EXPECT_EQ(description->passes[0].target, "side");
    EXPECT_EQ(description->passes[1].name, "main");
    EXPECT_EQ(description->passes[1].cull, TAM_CULL_NONE);
    ASSERT_EQ(description->uniforms.size(), 3u);
    EXPECT_EQ(description->uniforms[1].default_value[2], 0.75f);
    EXPECT_EQ(description->uniforms[2].name, "u_gain");
    EXPECT_EQ(description->uniforms[2].min_value, 1.0f);
    ASSERT_EQ(description->textures.size(), 2u);
    EXPECT_EQ(description->textures[0].default_image, "generate:gradient");
    EXPECT_EQ(description->textures[1].render_target, "side");
    EXPECT_EQ(description->textures[1].wrap, TAM_WRAP_CLAMP);
    ASSERT_EQ(description->render_targets.size(), 1u);
    EXPECT_EQ(description->render_targets[0].width, 64u);
    EXPECT_EQ(description->render_targets[0].height, 32u);
    EXPECT_EQ(description->render_targets[0].format, TAM_FORMAT_RGBA8_SRGB);
}

TEST_F(PluginLoad, SeedPluginsProvideReferenceShading) {
    for (const char* name : {"basic_texture", "multitexture", "sphere_map", "sphere_map_fragment",
                             "sphere_map_phong", "cube_map", "cube_map_phong"}) {
        auto library = registry.load(name);
        ASSERT_TRUE(library.ok()) << name;
        EXPECT_NE((*library)->shade_reference(), nullptr) << name;
    }
}

TEST_F(PluginLoad, RegistryCachesLoadedLibraries) {
    auto first = registry.load("pulse");
    auto second = registry.load("pulse");
    ASSERT_TRUE(first.ok() && second.ok());
    EXPECT_EQ(first->get(), second->get());
}

TEST(PluginPath, EnvironmentFoldersFollowTheBuildFolder) {
    ::setenv("TAMARIN_PLUGIN_PATH", "/opt/a:/opt/b::", 1);
    const auto path = PluginRegistry::default_search_path();
    ::unsetenv("TAMARIN_PLUGIN_PATH");
    ASSERT_EQ(path.size(), 3u);
    EXPECT_EQ(path[0], fs::path(TAMARIN_PLUGIN_DIR));
    EXPECT_EQ(path[1], fs::path("/opt/a"));
    EXPECT_EQ(path[2], fs::path("/opt/b"));
}

using PluginUpdate = PluginFixture;

TEST_F(PluginUpdate, UpdateSetsDeclaredValueUniforms) {
    auto library = registry.load("pulse");
    ASSERT_TRUE(library.ok());
    auto description = (*library)->describe();
    ASSERT_TRUE(description.ok()) << format_diagnostic(description.error());
    auto instance = PluginInstance::create(*library, *description);
    ASSERT_TRUE(instance.ok());
    tam_frame frame{sizeof(tam_frame), 0, 0.0, 0.0, 64, 64};
    ASSERT_TRUE((*instance)->update(frame).ok());
    ASSERT_EQ((*instance)->values().count("u_tint"), 1u);
    EXPECT_DOUBLE_EQ((*instance)->values().at("u_tint")[0], 1.0);  // 0.5 + 0.5·cos 0
    frame.time = 3.14159265358979;
    ASSERT_TRUE((*instance)->update(frame).ok());
    EXPECT_NEAR((*instance)->values().at("u_tint")[0], 0.0, 1e-6);
}

TEST_F(PluginUpdate, UndeclaredUniformIsRefusedByTheSink) {
    auto library = registry.load("bad_update");
    ASSERT_TRUE(library.ok());
    auto description = (*library)->describe();
    ASSERT_TRUE(description.ok());
    auto instance = PluginInstance::create(*library, *description);
    ASSERT_TRUE(instance.ok());
    tam_frame frame{sizeof(tam_frame), 0, 0.0, 0.0, 64, 64};
    auto status = (*instance)->update(frame);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("update failed"), std::string::npos);
    ASSERT_FALSE(logged.empty());
    EXPECT_NE(logged[0].message.find("u_never_declared"), std::string::npos);
}

}  // namespace
}  // namespace tamarin
