// The shader preprocessor: any bytes as a shader's text through preprocess_shader_text (the
// code load_shader_source runs on a file's contents), with #include resolved against a folder
// of real files: a plain include, one found through the include path, a file that includes
// itself and a chain deeper than k_max_include_depth. The first byte picks the assumed
// #version and profile, as a technique's assume_version and assume_compatibility would.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "plan/shader_source.h"
#include "scratch_folder.h"

namespace {

namespace fs = std::filesystem;

const fs::path& shader_folder() {
    static const fs::path folder = [] {
        using tamarin::fuzz::write_file;
        const fs::path root = tamarin::fuzz::scratch_folder() / "preprocessor";
        write_file(root / "common.glsl", "#include \"lib.glsl\"\nfloat common_value() { return 1.0; }\n");
        write_file(root / "lib" / "lib.glsl", "#line 7 1\nfloat lib_value() { return 2.0; }\n");
        write_file(root / "self.glsl", "// a cycle\n#include \"self.glsl\"\n");
        const std::size_t chain = tamarin::gl::k_max_include_depth + 4;
        for (std::size_t i = 0; i < chain; ++i)
            write_file(root / ("chain" + std::to_string(i) + ".glsl"),
                       i + 1 < chain ? "#include \"chain" + std::to_string(i + 1) + ".glsl\"\n" : "// end\n");
        return root;
    }();
    return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    static constexpr std::array<int, 8> k_assumed_versions{0, 0, 110, 120, 150, 330, 450, 460};
    const int assumed_version = k_assumed_versions[data[0] & 7u];
    const bool assumed_compatibility = (data[0] & 8u) != 0;
    const std::string text(tamarin::fuzz::as_text(data + 1, size - 1));
    const fs::path& folder = shader_folder();
    auto source = tamarin::gl::preprocess_shader_text(text, "shader.frag", folder, {folder / "lib"},
                                                      assumed_version, {folder}, assumed_compatibility);
    if (source) {
        // Every source-string number the text can name has a display path (info_log.h maps by it).
        if (source->files.empty() || source->files.front() != "shader.frag") std::abort();
    } else {
        const tamarin::Diagnostic& d = source.error();
        if (d.file.empty() || d.line < 0 || d.column < 0 || d.message.empty()) std::abort();
    }
    return 0;
}
