#include "import/shader_file_import.h"

#include <system_error>

#include "core/atomic_file.h"
#include "core/file_access.h"
#include "manifest/manifest_writer.h"
#include "manifest/shader_file_workspace.h"

namespace tamarin::import {

namespace fs = std::filesystem;

std::string shader_workspace_toml(const Workspace& workspace, const std::string& fragment, const std::string& vertex) {
    const TechniqueDesc& technique = workspace.techniques.at(0);
    const PassEntry& pass = technique.passes.at(0);
    std::string text = "# What `tamarin replay " + fragment + "` draws, as a workspace.\n";
    text += "[[technique]]\nname = " + toml_string(technique.name) + "\n";
    text += "color = \"legacy\"  # the byte the shader writes is the byte stored, as in a browser's canvas\n";
    text += "\n[[technique.pass]]\nname = " + toml_string(pass.name.value_or("image")) + "\n";
    if (!vertex.empty()) text += "vertex = " + toml_string(vertex) + "\n";
    text += "fragment = " + toml_string(fragment) + "\n";
    if (pass.shadertoy) text += "shadertoy = true  # mainImage, wrapped with Shadertoy's inputs\n";
    else text += "geometry = \"fullscreen\"\n";
    if (!technique.semantics.empty()) {
        text += "\n[technique.semantics]\n";
        for (const auto& binding : technique.semantics)
            text += toml_key(binding.uniform) + " = " + toml_string(binding.semantic) + "\n";
    }
    return text;
}

Expected<ImportSummary> import_shader_file(const ImportOptions& options) {
    auto workspace = shader_file_workspace(options.project);
    if (!workspace) return workspace.error();
    std::error_code error;
    const fs::path out = fs::absolute(options.out, error);
    if (fs::exists(out, error) && !options.replace && !fs::is_empty(out, error))
        return Diagnostic::error(options.out.string(), 0, 0,
                                 "the folder exists and is not empty; choose another --out or pass --replace");
    const fs::path staging = staging_folder(out);
    fs::remove_all(staging, error);
    fs::create_directories(staging, error);
    if (error) return Diagnostic::error(staging.string(), 0, 0, "cannot create the workspace folder: " + error.message());
    const auto fail = [&](Diagnostic diagnostic) -> Expected<ImportSummary> {
        fs::remove_all(staging, error);
        return diagnostic;
    };

    const PassEntry& pass = workspace->techniques.at(0).passes.at(0);
    const std::string fragment = options.project.filename().string();
    std::string vertex;
    const auto copy = [&](const fs::path& from, const std::string& name) -> Status {
        auto bytes = read_file_contents(from, FileLimits{});
        if (!bytes) return bytes.error();
        return write_file_atomically(staging / name, *bytes);
    };
    if (auto s = copy(pass.fragment->value, fragment); !s) return fail(s.error());
    if (pass.vertex) {
        // The library's vertex stage, copied so that the workspace stands on its own.
        vertex = pass.vertex->value.filename().string() == fragment ? "fullscreen_stage.vert"
                                                                    : pass.vertex->value.filename().string();
        if (auto s = copy(pass.vertex->value, vertex); !s) return fail(s.error());
    }
    if (auto s = write_file_atomically(staging / "workspace.toml", shader_workspace_toml(*workspace, fragment, vertex)); !s)
        return fail(s.error());
    if (auto s = write_file_atomically(staging / "import-report.txt", "nothing was lost\n"); !s) return fail(s.error());
    if (auto published = publish_staged_folder(staging, out, options.out.string()); !published)
        return fail(published.error());
    ImportSummary summary;
    summary.workspace = out;
    summary.techniques = 1;
    return summary;
}

}  // namespace tamarin::import
