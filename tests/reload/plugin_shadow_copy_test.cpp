// Plugins are loaded from unique copies, and only once the linker has finished writing them.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <random>

#include "reload/plugin_shadow_copy.h"
#include "reload/shadow_dir.h"
#include "reload_temp_folder.h"
#include "tamarin/plugin.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::TempFolder;
using testing::write_file;

// This test binary: an ELF that certainly exists, with sections and segments.
const fs::path self = fs::read_symlink("/proc/self/exe");

struct ReloadShadowCopyFixture : ::testing::Test {
    TempFolder folder;
    std::string elf = read_file(self);

    fs::path write(const std::string& name, std::string_view bytes) {
        const fs::path file = folder.path() / name;
        write_file(file, bytes);
        return file;
    }
};

using ReloadElf = ReloadShadowCopyFixture;
using ReloadShadowCopy = ReloadShadowCopyFixture;

TEST_F(ReloadElf, RealBinariesAreComplete) {
    ASSERT_GT(elf.size(), 4096u);
    EXPECT_TRUE(is_complete_elf(self));
    EXPECT_TRUE(is_complete_elf(write("copy.so", elf)));
    const fs::path libm = "/usr/lib/x86_64-linux-gnu/libm.so.6";
    if (fs::exists(libm)) {
        EXPECT_TRUE(is_complete_elf(libm));
    }
}

TEST_F(ReloadElf, TruncatedCopiesAreNotComplete) {
    EXPECT_FALSE(is_complete_elf(write("half.so", std::string_view(elf).substr(0, elf.size() / 2))));
    EXPECT_FALSE(is_complete_elf(write("header.so", std::string_view(elf).substr(0, 64))));
    EXPECT_FALSE(is_complete_elf(write("short.so", std::string_view(elf).substr(0, elf.size() - 1))));
    EXPECT_FALSE(is_complete_elf(write("magic.so", "\x7f" "ELF")));
}

TEST_F(ReloadElf, OtherFilesAreNotComplete) {
    std::mt19937 random(1234);
    std::string noise(8192, '\0');
    for (char& c : noise) c = static_cast<char>(random() & 0xff);
    EXPECT_FALSE(is_complete_elf(write("random.so", noise)));
    EXPECT_FALSE(is_complete_elf(write("empty.so", "")));
    EXPECT_FALSE(is_complete_elf(write("text.so", "void main() {}\n")));
    EXPECT_FALSE(is_complete_elf(folder.path() / "missing.so"));
    EXPECT_FALSE(is_complete_elf(folder.path()));
}

TEST_F(ReloadShadowCopy, CopiesHaveUniquePathsAndTheSameBytes) {
    const fs::path library = write("technique.so", elf);
    auto shadow = ShadowDir::create(folder.path());
    ASSERT_TRUE(shadow.ok()) << format_diagnostic(shadow.error());
    auto first = make_shadow_copy(library, shadow->path());
    auto second = shadow->copy(library);
    ASSERT_TRUE(first.ok()) << format_diagnostic(first.error());
    ASSERT_TRUE(second.ok()) << format_diagnostic(second.error());
    EXPECT_NE(*first, *second);
    for (const fs::path& copy : {*first, *second}) {
        EXPECT_EQ(copy.parent_path(), shadow->path());
        EXPECT_TRUE(copy.filename().string().starts_with("technique.")) << copy;
        EXPECT_EQ(copy.extension(), ".so");
        EXPECT_EQ(read_file(copy), elf);
    }
    EXPECT_EQ(read_file(library), elf);  // the original is untouched
}

TEST_F(ReloadShadowCopy, ShadowDirRemovesItsCopies) {
    const fs::path library = write("technique.so", elf);
    fs::path dir;
    fs::path copy;
    {
        auto shadow = ShadowDir::create(folder.path());
        ASSERT_TRUE(shadow.ok()) << format_diagnostic(shadow.error());
        dir = shadow->path();
        EXPECT_EQ(fs::status(dir).permissions() & fs::perms::all, fs::perms::owner_all);
        auto made = shadow->copy(library);
        ASSERT_TRUE(made.ok()) << format_diagnostic(made.error());
        copy = *made;
        EXPECT_TRUE(fs::exists(copy));
    }
    EXPECT_FALSE(fs::exists(copy));
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_TRUE(fs::exists(library));
}

TEST_F(ReloadShadowCopy, MovedShadowDirIsRemovedOnce) {
    auto shadow = ShadowDir::create(folder.path());
    ASSERT_TRUE(shadow.ok()) << format_diagnostic(shadow.error());
    const fs::path dir = shadow->path();
    {
        ShadowDir moved = std::move(*shadow);
        EXPECT_TRUE(shadow->path().empty());
        EXPECT_EQ(moved.path(), dir);
        EXPECT_TRUE(fs::is_directory(dir));
    }
    EXPECT_FALSE(fs::exists(dir));
}

TEST_F(ReloadShadowCopy, HalfWrittenLibraryIsRefusedAndLeavesNothing) {
    const fs::path library = write("technique.so", std::string_view(elf).substr(0, elf.size() / 2));
    auto shadow = ShadowDir::create(folder.path());
    ASSERT_TRUE(shadow.ok()) << format_diagnostic(shadow.error());
    auto copy = shadow->copy(library);
    ASSERT_FALSE(copy.ok());
    EXPECT_EQ(copy.error().file, library.string());
    EXPECT_NE(copy.error().message.find("not a complete ELF"), std::string::npos)
        << copy.error().message;
    EXPECT_TRUE(fs::is_empty(shadow->path()));
}

TEST_F(ReloadShadowCopy, MissingLibraryNamesIt) {
    auto shadow = ShadowDir::create(folder.path());
    ASSERT_TRUE(shadow.ok()) << format_diagnostic(shadow.error());
    const fs::path missing = folder.path() / "missing.so";
    auto copy = shadow->copy(missing);
    ASSERT_FALSE(copy.ok());
    EXPECT_EQ(copy.error().file, missing.string());
}

TEST_F(ReloadShadowCopy, CopiesOfARealPluginLoadAsSeparateLibraries) {
    const fs::path plugin = fs::path(TAMARIN_PLUGIN_DIR) / "basic_texture.so";
    ASSERT_TRUE(fs::exists(plugin)) << plugin;
    // In the build folder: /tmp may be mounted noexec, which dlopen cannot map.
    auto shadow = ShadowDir::create(fs::path(TAMARIN_PLUGIN_DIR).parent_path());
    ASSERT_TRUE(shadow.ok()) << format_diagnostic(shadow.error());
    auto first = shadow->copy(plugin);
    auto second = shadow->copy(plugin);
    ASSERT_TRUE(first.ok() && second.ok());
    void* a = dlopen(first->c_str(), RTLD_NOW | RTLD_LOCAL);
    void* b = dlopen(second->c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(a, nullptr) << dlerror();
    ASSERT_NE(b, nullptr) << dlerror();
    EXPECT_NE(a, b);  // the same path twice would have returned the cached handle
    EXPECT_NE(dlsym(a, TAM_ENTRY_POINT_NAME), nullptr);
    EXPECT_NE(dlsym(a, TAM_ENTRY_POINT_NAME), dlsym(b, TAM_ENTRY_POINT_NAME));
    dlclose(b);
    dlclose(a);
}

}  // namespace
}  // namespace tamarin
